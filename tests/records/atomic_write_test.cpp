// Nothing is lost when the machine dies mid-write: a station writing attempts with large files
// is killed (SIGKILL, as a power cut looks to the database) at a random moment, many seeds; the
// file then holds whole attempts only, every row with its files and its files with their row,
// and the database passes its integrity check.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "app_process.h"
#include "records_support.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

struct Counts {
  bool schema = false;  ///< the tables are there: the kill came after the schema's transaction
  int attempts = -1, files = -1, orphans = -1, bare = -1, criteria = -1;
  std::string integrity;
};

int scalar(sqlite3* db, const char* sql) {
  sqlite3_stmt* s = nullptr;
  int n = -1;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
    n = sqlite3_column_int(s, 0);
  sqlite3_finalize(s);
  return n;
}

Counts countsOf(const std::string& path) {
  Counts c;
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) return c;
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &s, nullptr) == SQLITE_OK &&
      sqlite3_step(s) == SQLITE_ROW)
    c.integrity = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  sqlite3_finalize(s);
  c.schema = scalar(db, "SELECT count(*) FROM sqlite_master WHERE name = 'attempt_files'") == 1;
  c.attempts = scalar(db, "SELECT count(*) FROM attempts");
  c.files = scalar(db, "SELECT count(*) FROM attempt_files");
  c.orphans = scalar(
      db, "SELECT count(*) FROM attempt_files WHERE attempt NOT IN (SELECT id FROM attempts)");
  c.bare = scalar(
      db, "SELECT count(*) FROM attempts WHERE id NOT IN (SELECT attempt FROM attempt_files)");
  c.criteria = scalar(db, "SELECT count(*) FROM attempt_criteria");
  sqlite3_close(db);
  return c;
}

TEST(AtomicWrite, AStationKilledAtRandomPointsLeavesWholeAttemptsOnly) {
  const fs::path dir = test::scratchFolder("records_killed");
  constexpr int kSeeds = 16;
  int with_attempts = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::string db = (dir / ("records-" + std::to_string(seed) + ".db")).string();
    std::mt19937 random{uint32_t(seed)};
    const pid_t child = fork();
    if (child == 0) {
      Result<std::unique_ptr<RecordStore>> store = openRecords(db, "");
      if (!store) _exit(3);
      // attempts with a megabyte of files each, written until killed
      for (int i = 0;; ++i)
        if (!store.value()->addAttempt(test::sampleAttempt("Ana", i, size_t(1) << 20))) _exit(4);
    }
    // a while after the start, when it has written a few attempts and is in the middle of one
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::uniform_int_distribution<int>(40, 600)(random)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer ended by itself: " << status;
    const Counts c = countsOf(db);
    with_attempts += c.attempts > 0;
    EXPECT_EQ(c.integrity, "ok");
    // killed before its schema was committed: no table at all, and the next open makes them
    if (c.schema) {
      EXPECT_EQ(c.orphans, 0);
      EXPECT_EQ(c.bare, 0);
      EXPECT_EQ(c.files, c.attempts);
      EXPECT_EQ(c.criteria, 2 * c.attempts);
    } else {
      EXPECT_EQ(c.attempts, -1);
    }
    // and what is there reads back whole: every file as long as it was written and its own
    Result<std::unique_ptr<RecordStore>> store = openRecords(db, "");
    ASSERT_TRUE(store.ok()) << store.describeErrors();
    Result<std::vector<AttemptRecord>> kept = store.value()->attempts({"", "", "", true});
    ASSERT_TRUE(kept.ok());
    for (const AttemptRecord& a : kept.value()) {
      EXPECT_EQ(a.report_json.size(), size_t(1) << 20);
      EXPECT_EQ(a.report_json.substr(0, a.id.size()), a.id);
      EXPECT_EQ(a.recording, a.report_json);
    }
    // a station that starts again goes on writing
    EXPECT_TRUE(store.value()->addAttempt(test::sampleAttempt("Ana", 99)).ok());
  }
  // most kills came after some attempts were whole, so they fell in the middle of a later one
  EXPECT_GT(with_attempts, kSeeds / 2);
}

}  // namespace
}  // namespace rcvsim
