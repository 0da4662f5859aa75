#include "sql_record_store.h"

#include <iterator>
#include <map>

namespace rcvsim::records {

namespace {

// the schema, one migration per version: a database at version N runs N+1 onwards. Every
// statement is plain SQL both databases read the same way.
const std::vector<std::vector<const char*>>& migrations() {
  static const std::vector<std::vector<const char*>> steps = {
      // 1: the roster, the attempts, their sub-scores, criteria and files
      {"CREATE TABLE trainees (name TEXT PRIMARY KEY, added_at TEXT NOT NULL)",
       "CREATE TABLE attempts (id TEXT PRIMARY KEY, "
       "trainee TEXT NOT NULL REFERENCES trainees(name) ON DELETE CASCADE, "
       "course TEXT NOT NULL, exercise TEXT NOT NULL, scenario_file TEXT NOT NULL, "
       "scenario_name TEXT NOT NULL, scenario_hash TEXT NOT NULL, vehicle_hash TEXT NOT NULL, "
       "station TEXT NOT NULL, started_at TEXT NOT NULL, ended_at TEXT NOT NULL, "
       "duration_s DOUBLE PRECISION NOT NULL, result TEXT NOT NULL, "
       "score DOUBLE PRECISION NOT NULL, passed INTEGER NOT NULL)",
       "CREATE INDEX attempts_by_trainee ON attempts (trainee, started_at)",
       "CREATE TABLE attempt_skills (attempt TEXT NOT NULL REFERENCES attempts(id) ON DELETE "
       "CASCADE, skill TEXT NOT NULL, score DOUBLE PRECISION NOT NULL, PRIMARY KEY (attempt, "
       "skill))",
       "CREATE TABLE attempt_criteria (attempt TEXT NOT NULL REFERENCES attempts(id) ON DELETE "
       "CASCADE, position INTEGER NOT NULL, metric TEXT NOT NULL, skill TEXT NOT NULL, "
       "actual DOUBLE PRECISION NOT NULL, score DOUBLE PRECISION NOT NULL, "
       "PRIMARY KEY (attempt, position))",
       "CREATE TABLE attempt_files (attempt TEXT PRIMARY KEY REFERENCES attempts(id) ON DELETE "
       "CASCADE, report_json TEXT NOT NULL, recording TEXT NOT NULL)"},
      // 2: the instructor's notes travel with the attempt
      {"ALTER TABLE attempts ADD COLUMN notes TEXT NOT NULL DEFAULT ''"},
  };
  return steps;
}

constexpr const char* kAttemptColumns =
    "id, trainee, course, exercise, scenario_file, scenario_name, scenario_hash, vehicle_hash, "
    "station, started_at, ended_at, duration_s, result, score, passed, notes";

// the filter's conditions on the attempts table `a`
constexpr const char* kFilter =
    " WHERE ($1 = '' OR a.trainee = $1) AND ($2 = '' OR a.course = $2) AND ($3 = '' OR a.id = $3)";

std::vector<SqlValue> filterParams(const AttemptFilter& f) {
  return {f.trainee, f.course, f.id};
}

AttemptRecord attemptOf(const SqlRow& r) {
  AttemptRecord a;
  std::string* texts[] = {&a.id,
                          &a.trainee,
                          &a.course,
                          &a.exercise,
                          &a.scenario_file,
                          &a.scenario_name,
                          &a.scenario_hash,
                          &a.vehicle_hash,
                          &a.station,
                          &a.started_at,
                          &a.ended_at};
  for (size_t i = 0; i < std::size(texts); ++i) *texts[i] = textOf(r[i]);
  a.duration_s = numberOf(r[11]);
  a.result = textOf(r[12]);
  a.score = numberOf(r[13]);
  a.passed = numberOf(r[14]) != 0;
  a.notes = textOf(r[15]);
  return a;
}

}  // namespace

int currentSchemaVersion() {
  return int(migrations().size());
}

Result<std::unique_ptr<SqlRecordStore>> SqlRecordStore::open(std::unique_ptr<SqlConnection> db) {
  std::unique_ptr<SqlRecordStore> store(new SqlRecordStore(std::move(db)));
  if (Status migrated = store->migrate(); !migrated) return migrated.errors();
  return store;
}

// SQLite takes its write lock at once, so a second station waits (busy time-out) instead of
// failing on the upgrade from a read lock
const char* SqlRecordStore::begin() const {
  return db_->dialect() == SqlDialect::Sqlite ? "BEGIN IMMEDIATE" : "BEGIN";
}

Status SqlRecordStore::migrate() {
  return inTransaction(*db_, begin(), [&]() -> Status {
    // stations that open a new server at once migrate it one after another
    if (db_->dialect() == SqlDialect::Postgres)
      if (Status s = db_->exec("SELECT pg_advisory_xact_lock(7240424)"); !s) return s;
    if (Status s =
            db_->exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)");
        !s)
      return s;
    Result<std::vector<SqlRow>> rows = db_->query("SELECT version FROM schema_version");
    if (!rows) return rows.errors();
    const int version = rows->empty() ? 0 : int(numberOf(rows->front()[0]));
    const int current = currentSchemaVersion();
    if (version > current)
      return Error{db_->where(), 0, 0, "records",
                   "the records are of schema " + std::to_string(version) +
                       ", newer than this "
                       "rcvsim's " +
                       std::to_string(current) + ": use a newer rcvsim"};
    for (int v = version; v < current; ++v)
      for (const char* statement : migrations()[size_t(v)])
        if (Status s = db_->exec(statement); !s) return s;
    if (version == current) return Ok{};
    if (rows->empty())
      return db_->exec("INSERT INTO schema_version VALUES ($1)", {int64_t(current)});
    return db_->exec("UPDATE schema_version SET version = $1", {int64_t(current)});
  });
}

Status SqlRecordStore::addTrainee(const std::string& name) {
  return db_->exec(
      "INSERT INTO trainees (name, added_at) VALUES ($1, $2) ON CONFLICT (name) DO "
      "NOTHING",
      {name, utcNow()});
}

Result<std::vector<TraineeRecord>> SqlRecordStore::trainees() {
  Result<std::vector<SqlRow>> rows =
      db_->query("SELECT name, added_at FROM trainees ORDER BY name");
  if (!rows) return rows.errors();
  std::vector<TraineeRecord> out;
  for (const SqlRow& r : rows.value()) out.push_back({textOf(r[0]), textOf(r[1])});
  return out;
}

Status SqlRecordStore::insertAttempt(const AttemptRecord& a) {
  if (Status s = addTrainee(a.trainee); !s) return s;
  // an attempt sent again (its station could not tell it had arrived) changes nothing
  Result<std::vector<SqlRow>> inserted = db_->query(
      std::string("INSERT INTO attempts (") + kAttemptColumns +
          ") VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16) "
          "ON CONFLICT (id) DO NOTHING RETURNING id",
      {a.id, a.trainee, a.course, a.exercise, a.scenario_file, a.scenario_name, a.scenario_hash,
       a.vehicle_hash, a.station, a.started_at, a.ended_at, a.duration_s, a.result, a.score,
       int64_t(a.passed), a.notes});
  if (!inserted) return inserted.errors();
  if (inserted->empty()) return Ok{};
  for (const auto& [skill, score] : a.skills)
    if (Status s =
            db_->exec("INSERT INTO attempt_skills VALUES ($1, $2, $3)", {a.id, skill, score});
        !s)
      return s;
  for (size_t i = 0; i < a.criteria.size(); ++i) {
    const CriterionScore& c = a.criteria[i];
    if (Status s = db_->exec("INSERT INTO attempt_criteria VALUES ($1, $2, $3, $4, $5, $6)",
                             {a.id, int64_t(i), c.metric, c.skill, c.actual, c.score});
        !s)
      return s;
  }
  return db_->exec("INSERT INTO attempt_files VALUES ($1, $2, $3)",
                   {a.id, a.report_json, a.recording});
}

Status SqlRecordStore::addAttempt(const AttemptRecord& attempt) {
  return inTransaction(*db_, begin(), [&] { return insertAttempt(attempt); });
}

Status SqlRecordStore::readDetails(const AttemptFilter& filter,
                                   std::vector<AttemptRecord>& attempts) {
  std::map<std::string, AttemptRecord*> by_id;
  for (AttemptRecord& a : attempts) by_id[a.id] = &a;
  Result<std::vector<SqlRow>> skills = db_->query(
      std::string("SELECT s.attempt, s.skill, s.score FROM attempt_skills s JOIN attempts a ON "
                  "a.id = s.attempt") +
          kFilter + " ORDER BY s.attempt, s.skill",
      filterParams(filter));
  if (!skills) return skills.errors();
  for (const SqlRow& r : skills.value())
    by_id.at(textOf(r[0]))->skills.emplace_back(textOf(r[1]), numberOf(r[2]));
  Result<std::vector<SqlRow>> criteria = db_->query(
      std::string("SELECT c.attempt, c.metric, c.skill, c.actual, c.score FROM attempt_criteria "
                  "c JOIN attempts a ON a.id = c.attempt") +
          kFilter + " ORDER BY c.attempt, c.position",
      filterParams(filter));
  if (!criteria) return criteria.errors();
  for (const SqlRow& r : criteria.value())
    by_id.at(textOf(r[0]))
        ->criteria.push_back({textOf(r[1]), textOf(r[2]), numberOf(r[3]), numberOf(r[4])});
  if (!filter.with_files) return Ok{};
  Result<std::vector<SqlRow>> files = db_->query(
      std::string("SELECT f.attempt, f.report_json, f.recording FROM attempt_files f JOIN "
                  "attempts a ON a.id = f.attempt") +
          kFilter,
      filterParams(filter));
  if (!files) return files.errors();
  for (const SqlRow& r : files.value()) {
    AttemptRecord& a = *by_id.at(textOf(r[0]));
    a.report_json = textOf(r[1]);
    a.recording = textOf(r[2]);
  }
  return Ok{};
}

Result<std::vector<AttemptRecord>> SqlRecordStore::attempts(const AttemptFilter& filter) {
  std::vector<AttemptRecord> out;
  // one snapshot of the database for the attempts and their details
  Status read = inTransaction(*db_, "BEGIN", [&]() -> Status {
    Result<std::vector<SqlRow>> rows =
        db_->query(std::string("SELECT ") + kAttemptColumns + " FROM attempts a" + kFilter +
                       " ORDER BY a.started_at, a.id",
                   filterParams(filter));
    if (!rows) return rows.errors();
    for (const SqlRow& r : rows.value()) out.push_back(attemptOf(r));
    return readDetails(filter, out);
  });
  if (!read) return read.errors();
  return out;
}

Status SqlRecordStore::setNotes(const std::string& attempt_id, const std::string& notes) {
  return db_->exec("UPDATE attempts SET notes = $2 WHERE id = $1", {attempt_id, notes});
}

Status SqlRecordStore::deleteTrainee(const std::string& name) {
  return db_->exec("DELETE FROM trainees WHERE name = $1", {name});
}

Status SqlRecordStore::deleteAttempt(const std::string& attempt_id) {
  return db_->exec("DELETE FROM attempts WHERE id = $1", {attempt_id});
}

}  // namespace rcvsim::records
