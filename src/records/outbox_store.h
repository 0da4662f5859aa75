// Internal to src/records: a school's records on a PostgreSQL server, seen through an outbox on
// this station. Every attempt is kept in the outbox (a SQLite file) before it is sent, and taken
// out of it only once the server has it, so an attempt made while the server cannot be reached
// waits and is sent later, and one sent twice (the station died after sending) is stored once.
#pragma once

#include <memory>
#include <string>

#include "sql_record_store.h"

namespace rcvsim::records {

class OutboxStore final : public RecordStore {
 public:
  /// The server at `url`, its outbox in `outbox_path`; the server may be down.
  static Result<std::unique_ptr<OutboxStore>> open(const std::string& url,
                                                   const std::string& outbox_path);

  std::string where() const override;
  Status addTrainee(const std::string& name) override;
  Result<std::vector<TraineeRecord>> trainees() override;
  Status addAttempt(const AttemptRecord& attempt) override;
  Result<std::vector<AttemptRecord>> attempts(const AttemptFilter& filter) override;
  Status setNotes(const std::string& attempt_id, const std::string& notes) override;
  Status deleteTrainee(const std::string& name) override;
  size_t waiting() const override { return waiting_; }

  /// Sends what waits in the outbox, connecting first when not connected; says why not when the
  /// server cannot be reached (the attempts keep waiting).
  Status send();

 private:
  OutboxStore(std::string url, std::unique_ptr<SqlRecordStore> outbox)
      : url_(std::move(url)), outbox_(std::move(outbox)) {}
  Status connect();
  template <typename Call>
  auto onServer(Call call) -> decltype(call(std::declval<SqlRecordStore&>()));
  void countWaiting();

  std::string url_;
  std::unique_ptr<SqlRecordStore> outbox_;
  std::unique_ptr<SqlRecordStore> server_;  ///< null while it cannot be reached
  size_t waiting_ = 0;
};

}  // namespace rcvsim::records
