// Internal to src/records: the records over one SQL connection, in the same schema on SQLite
// and PostgreSQL, migrated forward when opened.
#pragma once

#include <memory>

#include "rcvsim/records/records.h"
#include "sql.h"

namespace rcvsim::records {

/// The schema version this rcvsim writes.
int currentSchemaVersion();

/// The records in one database.
class SqlRecordStore final : public RecordStore {
 public:
  /// Opens the records on `db`, creating the schema or migrating it to the current version; a
  /// database from a newer rcvsim is refused.
  static Result<std::unique_ptr<SqlRecordStore>> open(std::unique_ptr<SqlConnection> db);

  std::string where() const override { return db_->where(); }
  Status addTrainee(const std::string& name) override;
  Result<std::vector<TraineeRecord>> trainees() override;
  Status addAttempt(const AttemptRecord& attempt) override;
  Result<std::vector<AttemptRecord>> attempts(const AttemptFilter& filter) override;
  Status setNotes(const std::string& attempt_id, const std::string& notes) override;
  Status deleteTrainee(const std::string& name) override;
  /// Removes one attempt and everything of it (an outbox's, once the server has it).
  Status deleteAttempt(const std::string& attempt_id);

 private:
  explicit SqlRecordStore(std::unique_ptr<SqlConnection> db) : db_(std::move(db)) {}
  Status migrate();
  const char* begin() const;
  Status insertAttempt(const AttemptRecord& a);
  Status readDetails(const AttemptFilter& filter, std::vector<AttemptRecord>& attempts);

  std::unique_ptr<SqlConnection> db_;
};

}  // namespace rcvsim::records
