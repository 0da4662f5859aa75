#include "outbox_store.h"

#include <algorithm>

namespace rcvsim::records {

namespace {

// a station does not hang on a server that is away: it keeps its attempts and goes on (s)
constexpr int kConnectTimeoutS = 2;

}  // namespace

Result<std::unique_ptr<OutboxStore>> OutboxStore::open(const std::string& url,
                                                       const std::string& outbox_path) {
  Result<std::unique_ptr<SqlConnection>> local = openSqlite(outbox_path);
  if (!local) return local.errors();
  Result<std::unique_ptr<SqlRecordStore>> outbox = SqlRecordStore::open(std::move(local).value());
  if (!outbox) return outbox.errors();
  std::unique_ptr<OutboxStore> store(new OutboxStore(url, std::move(outbox).value()));
  store->countWaiting();
  (void)store->send();  // what an earlier run left, if the server is there now
  return store;
}

std::string OutboxStore::where() const {
  return server_ ? server_->where()
                 : url_ + " (not reached; " + outbox_->where() +
                       " keeps "
                       "what waits)";
}

Status OutboxStore::connect() {
  if (server_) return Ok{};
  Result<std::unique_ptr<SqlConnection>> db = openPostgres(url_, kConnectTimeoutS);
  if (!db) return db.errors();
  Result<std::unique_ptr<SqlRecordStore>> server = SqlRecordStore::open(std::move(db).value());
  if (!server) return server.errors();
  server_ = std::move(server).value();
  return Ok{};
}

// a call on the server, on a new connection when the one held has gone (the server restarted):
// once again before it gives up
template <typename Call>
auto OutboxStore::onServer(Call call) -> decltype(call(std::declval<SqlRecordStore&>())) {
  for (int tries = 0;; ++tries) {
    if (Status connected = connect(); !connected) return connected.errors();
    auto done = call(*server_);
    if (done.ok() || tries == 1) return done;
    server_.reset();
  }
}

void OutboxStore::countWaiting() {
  Result<std::vector<AttemptRecord>> waiting = outbox_->attempts({});
  waiting_ = waiting ? waiting->size() : 0;
}

Status OutboxStore::send() {
  if (Status connected = connect(); !connected) return connected;
  Result<std::vector<AttemptRecord>> waiting = outbox_->attempts({"", "", "", true});
  if (!waiting) return waiting.errors();
  for (const AttemptRecord& a : waiting.value()) {
    if (Status sent = onServer([&](SqlRecordStore& s) { return s.addAttempt(a); }); !sent) {
      server_.reset();  // try a new connection next time
      countWaiting();
      return sent;
    }
    // only now, once the server has it: a crash in between sends it again, stored once
    if (Status done = outbox_->deleteAttempt(a.id); !done) return done;
  }
  countWaiting();
  return Ok{};
}

Status OutboxStore::addTrainee(const std::string& name) {
  if (Status s = outbox_->addTrainee(name); !s) return s;
  (void)onServer([&](SqlRecordStore& s) { return s.addTrainee(name); });  // else with an attempt
  return Ok{};
}

Result<std::vector<TraineeRecord>> OutboxStore::trainees() {
  Result<std::vector<TraineeRecord>> local = outbox_->trainees();
  if (!local) return local;
  Result<std::vector<TraineeRecord>> all = onServer([](SqlRecordStore& s) { return s.trainees(); });
  if (!all) return local;  // the server away: what this station knows
  for (const TraineeRecord& t : local.value())
    if (std::none_of(all->begin(), all->end(), [&](const auto& s) { return s.name == t.name; }))
      all->push_back(t);
  std::sort(all->begin(), all->end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return all;
}

Status OutboxStore::addAttempt(const AttemptRecord& attempt) {
  if (Status kept = outbox_->addAttempt(attempt); !kept) return kept;
  ++waiting_;
  (void)send();  // a server away now gets it later
  return Ok{};
}

// the server's, and what still waits here
Result<std::vector<AttemptRecord>> OutboxStore::attempts(const AttemptFilter& filter) {
  Result<std::vector<AttemptRecord>> local = outbox_->attempts(filter);
  if (!local) return local;
  Result<std::vector<AttemptRecord>> all =
      onServer([&](SqlRecordStore& s) { return s.attempts(filter); });
  if (!all) return local;  // the server away: what waits here
  all->insert(all->end(), local->begin(), local->end());
  std::stable_sort(all->begin(), all->end(),
                   [](const auto& a, const auto& b) { return a.started_at < b.started_at; });
  return all;
}

Status OutboxStore::setNotes(const std::string& attempt_id, const std::string& notes) {
  if (Status s = outbox_->setNotes(attempt_id, notes); !s) return s;
  return onServer([&](SqlRecordStore& s) { return s.setNotes(attempt_id, notes); });
}

Status OutboxStore::deleteTrainee(const std::string& name) {
  if (Status s = outbox_->deleteTrainee(name); !s) return s;
  return onServer([&](SqlRecordStore& s) { return s.deleteTrainee(name); });
}

}  // namespace rcvsim::records
