// A school's records on a real PostgreSQL server (Debian's postgresql: initdb and pg_ctl in a
// temporary folder, on a local socket only): four stations writing at once store every attempt
// exactly once; a station started while the server is down keeps its attempts and sends them
// once it is up; one attempt sent by two stations is stored once.
#include <gtest/gtest.h>
#include <pwd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "app_process.h"
#include "records_support.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

// the newest PostgreSQL Debian installed
std::string postgresBin() {
  std::string best;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator("/usr/lib/postgresql", ec))
    if (fs::exists(e.path() / "bin" / "pg_ctl") && e.path().string() > best)
      best = e.path().string();
  return best.empty() ? "" : best + "/bin";
}

// A server of its own in `dir`, started as the postgres user when the tests run as root (the
// server refuses root), listening on a socket in `dir` only.
class TestServer {
 public:
  explicit TestServer(const fs::path& dir) : dir_(dir), bin_(postgresBin()) {
    port_ = 20000 + int(getpid() % 20000);
    // a Unix socket's path has at most 107 bytes: the socket goes in a short folder of its own
    char socket_dir[] = "/tmp/rcvsim-pg-XXXXXX";
    if (mkdtemp(socket_dir)) socket_dir_ = socket_dir;
  }
  ~TestServer() {
    stop();
    std::error_code ec;
    if (!socket_dir_.empty()) fs::remove_all(socket_dir_, ec);
  }

  bool init() {
    if (bin_.empty()) return false;
    fs::create_directories(dir_);
    if (socket_dir_.empty()) return false;
    if (geteuid() == 0) {
      const passwd* pg = getpwnam("postgres");
      if (!pg || chown(dir_.c_str(), pg->pw_uid, pg->pw_gid) != 0 ||
          chown(socket_dir_.c_str(), pg->pw_uid, pg->pw_gid) != 0)
        return false;
    }
    return run({bin_ + "/initdb", "-D", (dir_ / "data").string(), "-A", "trust", "-U", "postgres",
                "--no-sync"}) == 0;
  }
  bool start() {
    const std::string options = "-k " + socket_dir_ + " -c listen_addresses='' -p " +
                                std::to_string(port_) + " -c fsync=off";
    return run({bin_ + "/pg_ctl", "-D", (dir_ / "data").string(), "-o", options, "-l",
                (dir_ / "server.log").string(), "-w", "-t", "60", "start"}) == 0 &&
           (running_ = true);
  }
  void stop() {
    if (running_)
      run({bin_ + "/pg_ctl", "-D", (dir_ / "data").string(), "-m", "fast", "-w", "stop"});
    running_ = false;
  }
  std::string url() const {
    return "postgresql:///postgres?host=" + socket_dir_ + "&port=" + std::to_string(port_) +
           "&user=postgres";
  }
  std::string log() const {
    std::FILE* f = std::fopen((dir_ / "server.log").c_str(), "r");
    std::string text;
    char buffer[4096];
    for (size_t n; f && (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
    if (f) std::fclose(f);
    return text;
  }

 private:
  int run(std::vector<std::string> args) {
    if (geteuid() == 0) args.insert(args.begin(), {"/usr/sbin/runuser", "-u", "postgres", "--"});
    const test::AppRun r =
        test::runApp(args.front(), {args.begin() + 1, args.end()}, dir_.string(), {}, 120);
    if (r.exit != 0) output_ += r.output;
    return r.exit;
  }

  fs::path dir_;
  std::string socket_dir_;  ///< where the server's socket is
  std::string bin_;
  int port_ = 0;
  bool running_ = false;
  std::string output_;
};

class Postgres : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchFolder(
        "postgres_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    ASSERT_FALSE(postgresBin().empty())
        << "no PostgreSQL server under /usr/lib/postgresql: run tools/setup, which installs it";
    server_ = std::make_unique<TestServer>(dir_ / "server");
    ASSERT_TRUE(server_->init()) << "initdb failed";
  }
  std::unique_ptr<RecordStore> station(const std::string& name) {
    Result<std::unique_ptr<RecordStore>> store =
        openRecords(server_->url(), (dir_ / ("outbox-" + name)).string());
    EXPECT_TRUE(store.ok()) << store.describeErrors();
    return store ? std::move(store).value() : nullptr;
  }
  fs::path dir_;
  std::unique_ptr<TestServer> server_;
};

TEST_F(Postgres, FourStationsWritingAtOnceStoreEveryAttemptExactlyOnce) {
  ASSERT_TRUE(server_->start()) << server_->log();
  constexpr int kStations = 4, kEach = 12;
  std::vector<pid_t> children;
  for (int s = 0; s < kStations; ++s) {
    const pid_t child = fork();
    if (child == 0) {
      std::unique_ptr<RecordStore> store = station("s" + std::to_string(s));
      if (!store) _exit(3);
      for (int i = 0; i < kEach; ++i)
        if (!store->addAttempt(test::sampleAttempt("Trainee " + std::to_string(s % 2), i, 20000)))
          _exit(4);
      _exit(store->waiting() == 0 ? 0 : 5);  // every one of them reached the server
    }
    children.push_back(child);
  }
  for (pid_t child : children) {
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a station failed: " << status;
  }
  std::unique_ptr<RecordStore> reader = station("reader");
  ASSERT_TRUE(reader);
  Result<std::vector<AttemptRecord>> all = reader->attempts({"", "", "", true});
  ASSERT_TRUE(all.ok()) << all.describeErrors();
  EXPECT_EQ(all->size(), size_t(kStations * kEach));
  std::set<std::string> ids;
  for (const AttemptRecord& a : all.value()) {
    ids.insert(a.id);
    EXPECT_EQ(a.report_json.size(), 20000u);
    EXPECT_EQ(a.criteria.size(), 2u);
  }
  EXPECT_EQ(ids.size(), all->size());
  Result<std::vector<TraineeRecord>> roster = reader->trainees();
  ASSERT_TRUE(roster.ok());
  EXPECT_EQ(roster->size(), 2u);
}

TEST_F(Postgres, AStationStartedWhileTheServerIsDownSendsItsAttemptsOnceItIsUp) {
  // the server is not started yet: the station keeps what it makes
  std::vector<AttemptRecord> made;
  {
    std::unique_ptr<RecordStore> offline = station("offline");
    ASSERT_TRUE(offline);
    EXPECT_NE(offline->where().find("not reached"), std::string::npos) << offline->where();
    for (int i = 0; i < 3; ++i) {
      made.push_back(test::sampleAttempt("Ana", i));
      ASSERT_TRUE(offline->addAttempt(made.back()).ok());
    }
    EXPECT_EQ(offline->waiting(), 3u);
    Result<std::vector<AttemptRecord>> kept = offline->attempts({});
    ASSERT_TRUE(kept.ok());
    EXPECT_EQ(kept->size(), 3u);  // the trainee's history is there while it waits
  }
  ASSERT_TRUE(server_->start()) << server_->log();
  // the same station's next run sends them
  std::unique_ptr<RecordStore> online = station("offline");
  ASSERT_TRUE(online);
  EXPECT_EQ(online->waiting(), 0u);
  // another station sees them on the server, once each, and sending one again changes nothing
  std::unique_ptr<RecordStore> other = station("other");
  ASSERT_TRUE(other);
  ASSERT_TRUE(other->addAttempt(made[1]).ok());
  Result<std::vector<AttemptRecord>> all = other->attempts({"", "", "", true});
  ASSERT_TRUE(all.ok()) << all.describeErrors();
  ASSERT_EQ(all->size(), 3u);
  std::set<std::string> ids;
  for (const AttemptRecord& a : all.value()) ids.insert(a.id);
  for (const AttemptRecord& a : made) EXPECT_TRUE(ids.count(a.id)) << a.id;
  // the server going away mid-session: kept again, sent on the next attempt once it is back
  server_->stop();
  ASSERT_TRUE(online->addAttempt(test::sampleAttempt("Ana", 7)).ok());
  EXPECT_EQ(online->waiting(), 1u);
  ASSERT_TRUE(server_->start()) << server_->log();
  ASSERT_TRUE(online->addAttempt(test::sampleAttempt("Ana", 8)).ok());
  EXPECT_EQ(online->waiting(), 0u);
  Result<std::vector<AttemptRecord>> after = other->attempts({});
  ASSERT_TRUE(after.ok()) << after.describeErrors();
  EXPECT_EQ(after->size(), 5u);
}

}  // namespace
}  // namespace rcvsim
