// Internal to src/records: one SQL connection, to SQLite or to PostgreSQL, with its parameters
// bound, never spliced into the text. Statements are written with $1, $2 ... as PostgreSQL
// numbers its parameters; the SQLite connection reads them as ?1, ?2 ...
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "rcvsim/core/result.h"

namespace rcvsim::records {

/// A value bound to a parameter or read from a column.
using SqlValue = std::variant<std::monostate, int64_t, double, std::string>;
/// One row of a result.
using SqlRow = std::vector<SqlValue>;

/// The text of a value (empty for NULL).
std::string textOf(const SqlValue& value);
/// The number of a value (0 for NULL or text).
double numberOf(const SqlValue& value);

/// Which database a connection talks to: the statements they differ in.
enum class SqlDialect { Sqlite, Postgres };

/// A connection that runs statements.
class SqlConnection {
 public:
  virtual ~SqlConnection() = default;
  /// Runs a statement whose rows, if any, are not wanted.
  Status exec(const std::string& sql, const std::vector<SqlValue>& params = {}) {
    Result<std::vector<SqlRow>> rows = query(sql, params);
    if (!rows) return rows.errors();
    return Ok{};
  }
  /// Runs a query and returns its rows.
  virtual Result<std::vector<SqlRow>> query(const std::string& sql,
                                            const std::vector<SqlValue>& params = {}) = 0;
  /// Which database it is.
  virtual SqlDialect dialect() const = 0;
  /// Where it is, for messages.
  virtual const std::string& where() const = 0;
};

/// Opens (or creates) a SQLite file: WAL, full sync (a committed attempt survives a power cut),
/// foreign keys on, and a busy wait so that stations on one machine take turns.
Result<std::unique_ptr<SqlConnection>> openSqlite(const std::string& path);
/// Connects to a PostgreSQL server by its URL, waiting at most `timeout_s` for it.
Result<std::unique_ptr<SqlConnection>> openPostgres(const std::string& url, int timeout_s);

/// Runs `body` in a transaction: committed when it succeeds, rolled back when it fails.
template <typename Body>
Status inTransaction(SqlConnection& db, const char* begin, Body body) {
  if (Status s = db.exec(begin); !s) return s;
  Status done = body();
  if (!done) {
    (void)db.exec("ROLLBACK");
    return done;
  }
  return db.exec("COMMIT");
}

}  // namespace rcvsim::records
