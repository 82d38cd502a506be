// RAII prepared statements over libsqlite3 and bag-oriented error messages.
#include "sqlite_db.h"

#include <limits>
#include <utility>

namespace lion {
namespace detail {

std::string sqliteProblem(int rc) {
  switch (rc & 0xff) {
    case SQLITE_NOTADB:
      return "not an SQLite database (file is not a database)";
    case SQLITE_CORRUPT:
      return "corrupt SQLite database (truncated or damaged pages)";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return "database is locked by another connection (still locked after the busy timeout)";
    case SQLITE_CANTOPEN:
      return "cannot open the database file";
    case SQLITE_READONLY:
      return "read-only database or location";
    case SQLITE_IOERR:
      return "I/O error reading the file";
    case SQLITE_FULL:
      return "disk full";
    case SQLITE_TOOBIG:
      return "value too big for SQLite";
    case SQLITE_NOMEM:
      return "out of memory";
    default:
      return "SQLite error";
  }
}

void throwSqlite(const std::string& path, const std::string& what, int rc, sqlite3* db) {
  std::string detail = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  throw SqliteBagError("sqlite3 bag '" + path + "': " + what + ": " + sqliteProblem(rc) + " (" + detail +
                           ", code " + std::to_string(rc) + ")",
                       rc);
}

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& path, const std::string& sql) : db_(db), path_(path) {
  const int rc = sqlite3_prepare_v2(db, sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt_);
    stmt_ = nullptr;
    throwSqlite(path, "cannot prepare \"" + sql + "\"", rc, db);
  }
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement::SqliteStatement(SqliteStatement&& o) noexcept
    : db_(o.db_), stmt_(std::exchange(o.stmt_, nullptr)), path_(std::move(o.path_)) {}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& o) noexcept {
  if (this != &o) {
    sqlite3_finalize(stmt_);
    db_ = o.db_;
    stmt_ = std::exchange(o.stmt_, nullptr);
    path_ = std::move(o.path_);
  }
  return *this;
}

void SqliteStatement::fail(const std::string& what, int rc) const {
  const char* sql = stmt_ ? sqlite3_sql(stmt_) : nullptr;
  throwSqlite(path_, what + (sql ? " in \"" + std::string(sql) + "\"" : std::string()), rc, db_);
}

void SqliteStatement::bind(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, static_cast<sqlite3_int64>(value));
  if (rc != SQLITE_OK) fail("cannot bind parameter " + std::to_string(index), rc);
}

void SqliteStatement::bind(int index, const std::string& text) {
  const int rc = sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK) fail("cannot bind parameter " + std::to_string(index), rc);
}

void SqliteStatement::bindBlob(int index, const std::uint8_t* data, std::size_t size) {
  // A zero-length blob is bound as such (a null pointer would bind SQL NULL, which the
  // NOT NULL data column refuses).
  const int rc = size == 0 ? sqlite3_bind_zeroblob(stmt_, index, 0)
                           : sqlite3_bind_blob64(stmt_, index, data, size, SQLITE_STATIC);
  if (rc != SQLITE_OK) fail("cannot bind a blob of " + std::to_string(size) + " bytes", rc);
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail("query failed", rc);
}

void SqliteStatement::execute() {
  while (step()) {
  }
  reset();
}

void SqliteStatement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t SqliteStatement::columnInt(int col) const { return sqlite3_column_int64(stmt_, col); }

std::string SqliteStatement::columnText(int col) const {
  const unsigned char* text = sqlite3_column_text(stmt_, col);
  if (!text) return {};
  return std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)));
}

const std::uint8_t* SqliteStatement::columnBlob(int col, std::size_t& size) const {
  const void* blob = sqlite3_column_blob(stmt_, col);
  size = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col));
  return static_cast<const std::uint8_t*>(blob);
}

std::string SqliteStatement::columnName(int col) const {
  const char* name = sqlite3_column_name(stmt_, col);
  return name ? name : "";
}

int SqliteStatement::columnCount() const { return sqlite3_column_count(stmt_); }

void sqliteExec(sqlite3* db, const std::string& path, const std::string& sql) {
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) throwSqlite(path, "\"" + sql + "\" failed", rc, db);
}

std::set<std::string> sqliteTables(sqlite3* db, const std::string& path) {
  SqliteStatement st(db, path, "SELECT name FROM sqlite_master WHERE type = 'table'");
  std::set<std::string> names;
  while (st.step()) names.insert(st.columnText(0));
  return names;
}

std::set<std::string> sqliteColumns(sqlite3* db, const std::string& path, const std::string& table) {
  SqliteStatement st(db, path, "PRAGMA table_info(\"" + table + "\")");
  std::set<std::string> names;
  while (st.step()) names.insert(st.columnText(1));
  return names;
}

}  // namespace detail
}  // namespace lion
