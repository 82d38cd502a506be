// Read-only opening of a rosbag2 .db3 (plain, or immutable=1 where locks and the -shm/-wal
// files cannot be used) and its catalogue: schema, topics, definitions, message counts.
#include "rosbag2_sqlite_open.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "sqlite_db.h"

namespace lion {
namespace detail {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void failBag(const std::string& path, const std::string& what) {
  throw BagError("sqlite3 bag '" + path + "': " + what);
}

bool writable(const std::string& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return false;
  // The mode bits as well as access(): root passes access(W_OK) on a r--r--r-- file.
  return (st.st_mode & 0222) != 0 && ::access(p.c_str(), W_OK) == 0;
}

/// "file:/abs/path?immutable=1" with the URI's reserved characters escaped.
std::string immutableUri(const std::string& abs_path) {
  std::string uri = "file:";
  for (const char c : abs_path) {
    if (c == '%' || c == '?' || c == '#') {
      static const char* hex = "0123456789ABCDEF";
      uri += '%';
      uri += hex[(static_cast<unsigned char>(c) >> 4) & 0xf];
      uri += hex[static_cast<unsigned char>(c) & 0xf];
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}

sqlite3* openDb(const std::string& path, const std::string& name, int busy_timeout_ms) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    throw SqliteBagError("sqlite3 bag '" + path + "': cannot open: " + sqliteProblem(rc) + " (" + msg + ")", rc);
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, busy_timeout_ms);
  return db;
}

/// Failures of a plain read-only open that come from the -wal/-shm files or the locks of
/// a location that cannot be written (not: missing, not a database, corrupt, locked).
bool isLocationFailure(int rc) {
  const int primary = rc & 0xff;
  return primary == SQLITE_CANTOPEN || primary == SQLITE_READONLY || primary == SQLITE_IOERR ||
         primary == SQLITE_PERM;
}

}  // namespace

SqliteReadConnection openSqliteReadOnly(const std::string& path, int busy_timeout_ms,
                                        std::set<std::string>& tables) {
  std::error_code ec;
  if (!fs::exists(path, ec)) failBag(path, "file not found");
  if (fs::is_directory(path, ec)) failBag(path, "is a directory, not a .db3 file");
  const fs::path abs = fs::absolute(path, ec);
  const std::string abs_path = ec ? path : abs.string();
  const std::string dir = abs.parent_path().empty() ? "." : abs.parent_path().string();

  SqliteReadConnection conn;
  if (!writable(abs_path) || !writable(dir)) {
    conn.immutable = true;
    conn.immutable_reason = "read-only location";
  } else {
    conn.db = openDb(path, abs_path, busy_timeout_ms);
    try {
      tables = sqliteTables(conn.db, path);
      return conn;
    } catch (const SqliteBagError& e) {
      sqlite3_close(conn.db);
      conn.db = nullptr;
      if (!isLocationFailure(e.code())) throw;
      conn.immutable = true;
      conn.immutable_reason = std::string("the read-only open failed: ") + e.what();
    }
  }
  conn.db = openDb(path, immutableUri(abs_path), busy_timeout_ms);
  try {
    tables = sqliteTables(conn.db, path);
  } catch (...) {
    sqlite3_close(conn.db);
    throw;
  }
  return conn;
}

namespace {

void readSchema(sqlite3* db, const std::string& path, Rosbag2SqliteCatalogue& cat) {
  const auto cols = sqliteColumns(db, path, "schema");
  if (!cols.count("schema_version")) return;
  const std::string distro = cols.count("ros_distro") ? "ros_distro" : "''";
  SqliteStatement st(db, path,
                     "SELECT schema_version, " + distro + " FROM schema ORDER BY schema_version DESC LIMIT 1");
  if (st.step()) {
    cat.schema_version = static_cast<int>(st.columnInt(0));
    cat.ros_distro = st.columnText(1);
  }
}

void readTopics(sqlite3* db, const std::string& path, Rosbag2SqliteCatalogue& cat) {
  const auto cols = sqliteColumns(db, path, "topics");
  for (const char* needed : {"id", "name", "type"}) {
    if (!cols.count(needed)) {
      failBag(path, std::string("not a rosbag2 sqlite3 bag: the topics table has no '") + needed + "' column");
    }
  }
  auto optional = [&](const char* c) { return cols.count(c) ? std::string(c) : std::string("''"); };
  SqliteStatement st(db, path,
                     "SELECT id, name, type, " + optional("serialization_format") + ", " +
                         optional("offered_qos_profiles") + ", " + optional("type_description_hash") +
                         " FROM topics ORDER BY id");
  while (st.step()) {
    RecordingTopic t;
    t.name = st.columnText(1);
    t.type = st.columnText(2);
    t.encoding = st.columnText(3);
    t.count_known = true;
    cat.topic_ids.push_back(st.columnInt(0));
    cat.qos_profiles.push_back(st.columnText(4));
    cat.type_hashes.push_back(st.columnText(5));
    cat.topics.push_back(std::move(t));
  }
}

void readDefinitions(sqlite3* db, const std::string& path, Rosbag2SqliteCatalogue& cat) {
  const auto cols = sqliteColumns(db, path, "message_definitions");
  if (!cols.count("topic_type") || !cols.count("encoded_message_definition")) return;
  const std::string encoding = cols.count("encoding") ? "encoding" : "''";
  SqliteStatement st(db, path,
                     "SELECT topic_type, " + encoding +
                         ", encoded_message_definition FROM message_definitions ORDER BY id");
  std::map<std::string, std::pair<std::string, std::string>> by_type;  // the first row of a type
  while (st.step()) by_type.emplace(st.columnText(0), std::make_pair(st.columnText(1), st.columnText(2)));
  for (auto& t : cat.topics) {
    const auto it = by_type.find(t.type);
    if (it == by_type.end()) continue;
    t.definition = it->second.second;
    // rosbag2 stores "unknown" with an empty text for a type whose definition it did not find.
    const bool unknown = it->second.first == "unknown" && t.definition.empty();
    t.definition_encoding = unknown ? "" : it->second.first;
  }
}

void readCounts(sqlite3* db, const std::string& path, Rosbag2SqliteCatalogue& cat) {
  std::map<std::int64_t, std::size_t> index_of;
  for (std::size_t i = 0; i < cat.topic_ids.size(); ++i) index_of.emplace(cat.topic_ids[i], i);
  SqliteStatement st(db, path, "SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id");
  while (st.step()) {
    const std::int64_t id = st.columnInt(0);
    const auto n = static_cast<std::uint64_t>(st.columnInt(1));
    cat.message_count += n;
    const auto it = index_of.find(id);
    if (it == index_of.end()) {
      cat.orphan_counts[id] += n;
    } else {
      cat.topics[it->second].message_count += n;
    }
  }
}

}  // namespace

Rosbag2SqliteCatalogue readRosbag2Catalogue(sqlite3* db, const std::string& path,
                                            const std::set<std::string>& tables) {
  for (const char* needed : {"topics", "messages"}) {
    if (!tables.count(needed)) {
      std::string found;
      for (const auto& t : tables) found += (found.empty() ? "" : ", ") + t;
      failBag(path, std::string("not a rosbag2 sqlite3 bag: no '") + needed + "' table (tables: " +
                        (found.empty() ? "none" : found) + ")");
    }
  }
  const auto message_cols = sqliteColumns(db, path, "messages");
  for (const char* needed : {"id", "topic_id", "timestamp", "data"}) {
    if (!message_cols.count(needed)) {
      failBag(path, std::string("not a rosbag2 sqlite3 bag: the messages table has no '") + needed + "' column");
    }
  }
  Rosbag2SqliteCatalogue cat;
  if (tables.count("schema")) readSchema(db, path, cat);
  readTopics(db, path, cat);
  if (tables.count("message_definitions")) readDefinitions(db, path, cat);
  readCounts(db, path, cat);
  return cat;
}

}  // namespace detail
}  // namespace lion
