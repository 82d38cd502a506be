#pragma once
// Thin RAII layer over libsqlite3 for the rosbag2 sqlite3 storage: a connection, prepared
// statements, and BagError messages that name the file and say what an SQLite result
// code means for a bag (not a database, corrupt, locked). Internal to lion_io.
#include <sqlite3.h>

#include <cstdint>
#include <set>
#include <string>

#include "lion/io/bag_reader.h"

namespace lion {
namespace detail {

/// A BagError from SQLite, with the (extended) result code that caused it.
class SqliteBagError : public BagError {
 public:
  SqliteBagError(const std::string& what, int code) : BagError(what), code_(code) {}
  int code() const { return code_; }  ///< primary code: code() & 0xff

 private:
  int code_;
};

/// "file is not an SQLite database", "corrupt SQLite database", "database is locked"...:
/// what an SQLite result code means for a bag file (extended codes included).
std::string sqliteProblem(int rc);

/// Throws SqliteBagError "sqlite3 bag '<path>': <what>: <problem> (<sqlite's message>)".
[[noreturn]] void throwSqlite(const std::string& path, const std::string& what, int rc, sqlite3* db);

/// A prepared statement; finalized on destruction. Errors throw BagError naming `path`.
class SqliteStatement {
 public:
  SqliteStatement() = default;
  SqliteStatement(sqlite3* db, const std::string& path, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(SqliteStatement&& o) noexcept;
  SqliteStatement& operator=(SqliteStatement&& o) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  bool valid() const { return stmt_ != nullptr; }
  /// Binds (1-based index).
  void bind(int index, std::int64_t value);
  void bind(int index, const std::string& text);
  void bindBlob(int index, const std::uint8_t* data, std::size_t size);
  /// Next row: true with a row, false when done. Throws on an error.
  bool step();
  /// Steps a statement that returns no rows, then resets it for reuse.
  void execute();
  void reset();

  std::int64_t columnInt(int col) const;
  std::string columnText(int col) const;
  const std::uint8_t* columnBlob(int col, std::size_t& size) const;
  std::string columnName(int col) const;
  int columnCount() const;

 private:
  [[noreturn]] void fail(const std::string& what, int rc) const;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  std::string path_;
};

/// Runs SQL without results (DDL, PRAGMA, BEGIN/COMMIT); throws BagError naming `path`.
void sqliteExec(sqlite3* db, const std::string& path, const std::string& sql);

/// The names of the tables in the database (a first query: it reads the schema page, so
/// "not a database", "corrupt" and "locked" show here).
std::set<std::string> sqliteTables(sqlite3* db, const std::string& path);

/// The column names of `table` (PRAGMA table_info).
std::set<std::string> sqliteColumns(sqlite3* db, const std::string& path, const std::string& table);

}  // namespace detail
}  // namespace lion
