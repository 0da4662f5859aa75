// The records in SQLite as a station keeps them: an attempt is stored once with every part of it
// and read back equal; the roster; notes; deleting a trainee takes every part of theirs (foreign
// keys); the schema migrates from its first version keeping what was there and refuses a newer
// one; a bad place is an error that names it.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

#include "app_process.h"
#include "records_support.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<RecordStore> openOrFail(const std::string& where) {
  Result<std::unique_ptr<RecordStore>> store = openRecords(where, "");
  EXPECT_TRUE(store.ok()) << store.describeErrors();
  return store ? std::move(store).value() : nullptr;
}

// a count of rows, straight from the file
int countRows(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* statement = nullptr;
  int n = -1;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK &&
      sqlite3_step(statement) == SQLITE_ROW)
    n = sqlite3_column_int(statement, 0);
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return n;
}

void execute(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
  char* message = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message), SQLITE_OK)
      << (message ? message : "");
  sqlite3_free(message);
  sqlite3_close(db);
}

TEST(Records, AnAttemptIsStoredOnceWithEveryPartAndReadBackEqual) {
  const fs::path dir = test::scratchFolder("records_once");
  const std::string db = (dir / "sub" / "records.db").string();  // its folder is made
  std::unique_ptr<RecordStore> store = openOrFail(db);
  ASSERT_TRUE(store);
  const AttemptRecord a = test::sampleAttempt("Ana Kovač", 4, 5000);
  ASSERT_TRUE(store->addAttempt(a).ok());
  ASSERT_TRUE(store->addAttempt(a).ok());  // sent again: changes nothing
  Result<std::vector<AttemptRecord>> back = store->attempts({"", "", "", true});
  ASSERT_TRUE(back.ok()) << back.describeErrors();
  ASSERT_EQ(back->size(), 1u);
  AttemptRecord expected = a;
  std::sort(expected.skills.begin(), expected.skills.end());
  EXPECT_EQ(back->front(), expected);
  // without files the numbers only
  Result<std::vector<AttemptRecord>> listed = store->attempts({});
  ASSERT_TRUE(listed.ok());
  EXPECT_TRUE(listed->front().report_json.empty());
  EXPECT_EQ(listed->front().criteria, a.criteria);
  // the trainee joined the roster with it
  Result<std::vector<TraineeRecord>> roster = store->trainees();
  ASSERT_TRUE(roster.ok());
  ASSERT_EQ(roster->size(), 1u);
  EXPECT_EQ(roster->front().name, "Ana Kovač");
}

TEST(Records, TheFileIsInWalModeWithForeignKeys) {
  const fs::path dir = test::scratchFolder("records_wal");
  const std::string db = (dir / "records.db").string();
  ASSERT_TRUE(openOrFail(db));
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(handle, "PRAGMA journal_mode", -1, &statement, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(statement), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)), "wal");
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  EXPECT_EQ(countRows(db, "SELECT version FROM schema_version"), recordsSchemaVersion());
}

TEST(Records, DeletingATraineeTakesEveryPartOfTheirsAndNoOneElses) {
  const fs::path dir = test::scratchFolder("records_delete");
  const std::string db = (dir / "records.db").string();
  std::unique_ptr<RecordStore> store = openOrFail(db);
  ASSERT_TRUE(store);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(store->addAttempt(test::sampleAttempt("Ana", i)).ok());
  ASSERT_TRUE(store->addAttempt(test::sampleAttempt("Bo", 7)).ok());
  ASSERT_TRUE(store->deleteTrainee("Ana").ok());
  Result<std::vector<AttemptRecord>> left = store->attempts({});
  ASSERT_TRUE(left.ok());
  ASSERT_EQ(left->size(), 1u);
  EXPECT_EQ(left->front().trainee, "Bo");
  for (const char* table : {"attempt_skills", "attempt_criteria", "attempt_files"})
    EXPECT_EQ(countRows(db, std::string("SELECT count(*) FROM ") + table +
                                " WHERE attempt NOT IN (SELECT id FROM attempts)"),
              0)
        << table;
  EXPECT_EQ(countRows(db, "SELECT count(*) FROM attempt_criteria"), 2);
}

TEST(Records, NotesAreKeptWithTheAttemptAndFilteredListsAreTheirs) {
  const fs::path dir = test::scratchFolder("records_notes");
  std::unique_ptr<RecordStore> store = openOrFail((dir / "records.db").string());
  ASSERT_TRUE(store);
  const AttemptRecord a = test::sampleAttempt("Ana", 1), b = test::sampleAttempt("Bo", 2);
  ASSERT_TRUE(store->addAttempt(a).ok());
  ASSERT_TRUE(store->addAttempt(b).ok());
  ASSERT_TRUE(store->setNotes(a.id, "Looked at the rear camera only once; 'good' stop.").ok());
  Result<std::vector<AttemptRecord>> ana = store->attempts({"Ana", "", "", false});
  ASSERT_TRUE(ana.ok());
  ASSERT_EQ(ana->size(), 1u);
  EXPECT_EQ(ana->front().notes, "Looked at the rear camera only once; 'good' stop.");
  Result<std::vector<AttemptRecord>> one = store->attempts({"", "", b.id, false});
  ASSERT_TRUE(one.ok());
  ASSERT_EQ(one->size(), 1u);
  EXPECT_EQ(one->front().trainee, "Bo");
  EXPECT_TRUE(one->front().notes.empty());
}

TEST(Records, AFirstVersionFileMigratesKeepingItsAttempts) {
  const fs::path dir = test::scratchFolder("records_migrate");
  const std::string db = (dir / "records.db").string();
  // the schema as version 1 made it, with one attempt in it
  execute(db,
          "CREATE TABLE schema_version (version INTEGER NOT NULL); INSERT INTO schema_version "
          "VALUES (1);"
          "CREATE TABLE trainees (name TEXT PRIMARY KEY, added_at TEXT NOT NULL);"
          "CREATE TABLE attempts (id TEXT PRIMARY KEY, trainee TEXT NOT NULL REFERENCES "
          "trainees(name) ON DELETE CASCADE, course TEXT NOT NULL, exercise TEXT NOT NULL, "
          "scenario_file TEXT NOT NULL, scenario_name TEXT NOT NULL, scenario_hash TEXT NOT NULL, "
          "vehicle_hash TEXT NOT NULL, station TEXT NOT NULL, started_at TEXT NOT NULL, ended_at "
          "TEXT NOT NULL, duration_s DOUBLE PRECISION NOT NULL, result TEXT NOT NULL, score "
          "DOUBLE PRECISION NOT NULL, passed INTEGER NOT NULL);"
          "CREATE INDEX attempts_by_trainee ON attempts (trainee, started_at);"
          "CREATE TABLE attempt_skills (attempt TEXT NOT NULL REFERENCES attempts(id) ON DELETE "
          "CASCADE, skill TEXT NOT NULL, score DOUBLE PRECISION NOT NULL, PRIMARY KEY (attempt, "
          "skill));"
          "CREATE TABLE attempt_criteria (attempt TEXT NOT NULL REFERENCES attempts(id) ON "
          "DELETE CASCADE, position INTEGER NOT NULL, metric TEXT NOT NULL, skill TEXT NOT NULL, "
          "actual DOUBLE PRECISION NOT NULL, score DOUBLE PRECISION NOT NULL, PRIMARY KEY "
          "(attempt, position));"
          "CREATE TABLE attempt_files (attempt TEXT PRIMARY KEY REFERENCES attempts(id) ON "
          "DELETE CASCADE, report_json TEXT NOT NULL, recording TEXT NOT NULL);"
          "INSERT INTO trainees VALUES ('Ana', '2026-01-01T00:00:00Z');"
          "INSERT INTO attempts VALUES ('old-1', 'Ana', '', '', 'yard.toml', 'Yard', 'h', 'v', "
          "'s', '2026-01-01T00:00:00Z', '2026-01-01T00:01:00Z', 60, 'success', 88.5, 1);"
          "INSERT INTO attempt_files VALUES ('old-1', '{}', 'rec');");
  std::unique_ptr<RecordStore> store = openOrFail(db);
  ASSERT_TRUE(store);
  EXPECT_EQ(countRows(db, "SELECT version FROM schema_version"), recordsSchemaVersion());
  Result<std::vector<AttemptRecord>> kept = store->attempts({"", "", "", true});
  ASSERT_TRUE(kept.ok()) << kept.describeErrors();
  ASSERT_EQ(kept->size(), 1u);
  EXPECT_EQ(kept->front().id, "old-1");
  EXPECT_DOUBLE_EQ(kept->front().score, 88.5);
  EXPECT_EQ(kept->front().recording, "rec");
  EXPECT_TRUE(kept->front().notes.empty());  // the column version 2 added
  ASSERT_TRUE(store->setNotes("old-1", "migrated").ok());
}

TEST(Records, ANewerSchemaOrABadPlaceIsRefusedNamingIt) {
  const fs::path dir = test::scratchFolder("records_refused");
  const std::string db = (dir / "records.db").string();
  ASSERT_TRUE(openOrFail(db));
  execute(db, "UPDATE schema_version SET version = 99");
  Result<std::unique_ptr<RecordStore>> newer = openRecords(db, "");
  ASSERT_FALSE(newer.ok());
  EXPECT_NE(newer.describeErrors().find("schema 99, newer than"), std::string::npos)
      << newer.describeErrors();
  EXPECT_NE(newer.describeErrors().find(db), std::string::npos);
  fs::create_directories(dir / "a_folder.db");
  Result<std::unique_ptr<RecordStore>> folder = openRecords((dir / "a_folder.db").string(), "");
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.describeErrors().find("a_folder.db"), std::string::npos);
  // a file that is not a database is not overwritten
  std::FILE* text = std::fopen((dir / "notes.txt").c_str(), "w");
  std::fputs("my notes, not a database\n", text);
  std::fclose(text);
  EXPECT_FALSE(openRecords((dir / "notes.txt").string(), "").ok());
  EXPECT_EQ(fs::file_size(dir / "notes.txt"), 25u);
}

TEST(Records, TraineeNamesAreCheckedAndIdsAreVersion4Uuids) {
  EXPECT_EQ(traineeNameProblem("Ana Kovač"), "");
  EXPECT_NE(traineeNameProblem(""), "");
  EXPECT_NE(traineeNameProblem(" Ana"), "");
  EXPECT_NE(traineeNameProblem("Ana\n"), "");
  EXPECT_NE(traineeNameProblem(std::string(65, 'a')), "");
  const std::string id = newUuid();
  ASSERT_EQ(id.size(), 36u);
  EXPECT_EQ(id[14], '4');
  EXPECT_NE(std::string("89ab").find(id[19]), std::string::npos);
  EXPECT_NE(newUuid(), id);
}

}  // namespace
}  // namespace rcvsim
