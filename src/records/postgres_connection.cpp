// The PostgreSQL connection: libpq's C API, every value sent as a text parameter.
#include <libpq-fe.h>

#include <charconv>

#include "sql.h"

namespace rcvsim::records {

namespace {

// "postgresql://host/db" with the password, if it has one, left out of every message
std::string shownUrl(const std::string& url) {
  const size_t scheme = url.find("://");
  const size_t at = url.find('@');
  if (scheme == std::string::npos || at == std::string::npos) return url;
  return url.substr(0, scheme + 3) + "..." + url.substr(at);
}

class PostgresConnection final : public SqlConnection {
 public:
  PostgresConnection(PGconn* db, std::string url) : db_(db), where_(shownUrl(url)) {}
  ~PostgresConnection() override { PQfinish(db_); }

  Result<std::vector<SqlRow>> query(const std::string& sql,
                                    const std::vector<SqlValue>& params) override {
    std::vector<std::string> texts(params.size());
    std::vector<const char*> values(params.size(), nullptr);
    for (size_t i = 0; i < params.size(); ++i) {
      if (std::holds_alternative<std::monostate>(params[i])) continue;
      texts[i] = textOf(params[i]);
      values[i] = texts[i].c_str();
    }
    PGresult* result = PQexecParams(db_, sql.c_str(), int(params.size()), nullptr, values.data(),
                                    nullptr, nullptr, 0);
    const ExecStatusType status = PQresultStatus(result);
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
      const std::string why = PQresultErrorMessage(result);
      PQclear(result);
      return Error{where_, 0, 0, "records", "a statement failed: " + trimmed(why)};
    }
    std::vector<SqlRow> rows;
    for (int r = 0; r < PQntuples(result); ++r) {
      SqlRow row;
      for (int c = 0; c < PQnfields(result); ++c)
        row.push_back(PQgetisnull(result, r, c)
                          ? SqlValue{}
                          : value(PQgetvalue(result, r, c), PQftype(result, c)));
      rows.push_back(std::move(row));
    }
    PQclear(result);
    return rows;
  }

  SqlDialect dialect() const override { return SqlDialect::Postgres; }
  const std::string& where() const override { return where_; }

 private:
  static std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
  }

  // integers and floating-point numbers by their type's oid (int8 20, int4 23, float8 701)
  static SqlValue value(const char* text, Oid type) {
    const std::string_view s(text);
    if (type == 20 || type == 23) {
      int64_t n = 0;
      std::from_chars(s.data(), s.data() + s.size(), n);
      return n;
    }
    if (type == 701) return std::strtod(text, nullptr);
    return std::string(s);
  }

  PGconn* db_;
  std::string where_;
};

}  // namespace

Result<std::unique_ptr<SqlConnection>> openPostgres(const std::string& url, int timeout_s) {
  const char* keys[] = {"dbname", "connect_timeout", nullptr};
  const std::string timeout = std::to_string(timeout_s);
  const char* values[] = {url.c_str(), timeout.c_str(), nullptr};
  // expand_dbname: the URL's own parameters, with the time-out added
  PGconn* db = PQconnectdbParams(keys, values, 1);
  if (PQstatus(db) != CONNECTION_OK) {
    std::string why = PQerrorMessage(db);
    while (!why.empty() && why.back() == '\n') why.pop_back();
    PQfinish(db);
    return Error{shownUrl(url), 0, 0, "records", "cannot reach the records server: " + why};
  }
  PQsetNoticeProcessor(
      db, [](void*, const char*) {}, nullptr);  // "already exists" notices
  return std::unique_ptr<SqlConnection>(new PostgresConnection(db, url));
}

}  // namespace rcvsim::records
