// The SQLite connection: sqlite3's C API, each statement prepared, bound and finalised here.
#include <sqlite3.h>

#include <cstring>

#include "sql.h"

namespace rcvsim::records {

namespace {

// how long a writer waits for another station's transaction on the same file (ms)
constexpr int kBusyTimeoutMs = 10000;

// "$1" as SQLite's numbered "?1"; a '$' inside a quoted literal stays
std::string sqliteText(const std::string& sql) {
  std::string out = sql;
  bool quoted = false;
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i] == '\'') quoted = !quoted;
    if (!quoted && out[i] == '$' && i + 1 < out.size() && out[i + 1] >= '0' && out[i + 1] <= '9')
      out[i] = '?';
  }
  return out;
}

class SqliteConnection final : public SqlConnection {
 public:
  SqliteConnection(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  ~SqliteConnection() override { sqlite3_close_v2(db_); }

  Result<std::vector<SqlRow>> query(const std::string& sql,
                                    const std::vector<SqlValue>& params) override {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_, sqliteText(sql).c_str(), -1, &statement, nullptr) != SQLITE_OK)
      return failure("cannot prepare a statement");
    std::vector<SqlRow> rows;
    Status bound = bind(statement, params);
    int step = bound ? sqlite3_step(statement) : SQLITE_ERROR;
    for (; step == SQLITE_ROW; step = sqlite3_step(statement)) rows.push_back(row(statement));
    sqlite3_finalize(statement);
    if (!bound) return bound.errors();
    if (step != SQLITE_DONE) return failure("a statement failed");
    return rows;
  }

  SqlDialect dialect() const override { return SqlDialect::Sqlite; }
  const std::string& where() const override { return path_; }

 private:
  Error failure(const char* what) const {
    return Error{path_, 0, 0, "records", std::string(what) + ": " + sqlite3_errmsg(db_)};
  }

  Status bind(sqlite3_stmt* statement, const std::vector<SqlValue>& params) const {
    for (size_t i = 0; i < params.size(); ++i) {
      const int at = int(i) + 1;
      const SqlValue& v = params[i];
      int rc = SQLITE_OK;
      if (const auto* n = std::get_if<int64_t>(&v)) rc = sqlite3_bind_int64(statement, at, *n);
      if (const auto* d = std::get_if<double>(&v)) rc = sqlite3_bind_double(statement, at, *d);
      if (const auto* s = std::get_if<std::string>(&v))
        rc =
            sqlite3_bind_text64(statement, at, s->data(), s->size(), SQLITE_TRANSIENT, SQLITE_UTF8);
      if (std::holds_alternative<std::monostate>(v)) rc = sqlite3_bind_null(statement, at);
      if (rc != SQLITE_OK) return failure("cannot bind a value");
    }
    return Ok{};
  }

  static SqlRow row(sqlite3_stmt* statement) {
    SqlRow out;
    for (int c = 0; c < sqlite3_column_count(statement); ++c) {
      switch (sqlite3_column_type(statement, c)) {
        case SQLITE_INTEGER:
          out.emplace_back(int64_t(sqlite3_column_int64(statement, c)));
          break;
        case SQLITE_FLOAT:
          out.emplace_back(sqlite3_column_double(statement, c));
          break;
        case SQLITE_NULL:
          out.emplace_back(std::monostate{});
          break;
        default: {
          const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(statement, c));
          out.emplace_back(std::string(text, size_t(sqlite3_column_bytes(statement, c))));
        }
      }
    }
    return out;
  }

  sqlite3* db_;
  std::string path_;
};

}  // namespace

Result<std::unique_ptr<SqlConnection>> openSqlite(const std::string& path) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(
      path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close_v2(db);
    return Error{path, 0, 0, "records", "cannot open the records database: " + why};
  }
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  auto connection = std::make_unique<SqliteConnection>(db, path);
  for (const char* pragma :
       {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=FULL", "PRAGMA foreign_keys=ON"})
    if (Status s = connection->exec(pragma, {}); !s) return s.errors();
  return std::unique_ptr<SqlConnection>(std::move(connection));
}

}  // namespace rcvsim::records
