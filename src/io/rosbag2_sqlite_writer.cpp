// Sqlite3BagWriter: a rosbag2 .db3 in the schema version 4 layout (rosbag2 Jazzy's
// sqlite3 storage), messages inserted through one prepared statement in transactions of
// up to kFlushMessages messages / kFlushBytes bytes. journal_mode=DELETE: the .db3 is
// self-contained once closed (no -wal/-shm files) and a crash keeps the last commit.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "lion/io/rosbag2_sqlite.h"
#include "rosbag2_sqlite_metadata.h"
#include "sqlite_db.h"

namespace lion {

using namespace detail;

namespace {

constexpr std::size_t kFlushMessages = 1000;         ///< messages per transaction
constexpr std::size_t kFlushBytes = 8u << 20;        ///< message bytes per transaction
constexpr int kBusyTimeoutMs = 2000;
constexpr int kSchemaVersion = 4;

// The DDL of rosbag2's sqlite3 storage, schema version 4.
constexpr const char* kCreateTables[] = {
    "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);",
    "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,metadata TEXT NOT NULL);",
    "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
    "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,type_description_hash TEXT NOT NULL);",
    "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,encoding TEXT NOT NULL,"
    "encoded_message_definition TEXT NOT NULL,type_description_hash TEXT NOT NULL);",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, "
    "data BLOB NOT NULL);",
    "CREATE INDEX timestamp_idx ON messages (timestamp ASC);",
};

struct WriterTopic {
  Rosbag2MetadataTopic meta;
};

}  // namespace

struct Sqlite3BagWriter::Impl {
  std::string path;
  sqlite3* db = nullptr;
  SqliteStatement insert_message, insert_topic, insert_definition;
  std::map<std::int64_t, WriterTopic> topics;  ///< by topic id
  std::set<std::string> defined_types;
  bool in_transaction = false, closed = false;
  std::size_t pending_messages = 0, pending_bytes = 0;
  std::int64_t t_min = std::numeric_limits<std::int64_t>::max(), t_max = std::numeric_limits<std::int64_t>::min();
  std::uint64_t message_count = 0;

  [[noreturn]] void fail(const std::string& what) const { throw BagError("sqlite3 bag '" + path + "': " + what); }

  void open(const std::string& ros_distro) {
    namespace fs = std::filesystem;
    for (const char* suffix : {"", "-journal", "-wal", "-shm"}) {
      std::error_code ec;
      fs::remove(path + suffix, ec);
      if (ec) fail(std::string("cannot remove the existing ") + (*suffix ? path + suffix : path) + ": " + ec.message());
    }
    const int rc = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    if (rc != SQLITE_OK) {
      const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
      sqlite3_close(db);
      db = nullptr;
      fail("cannot create: " + sqliteProblem(rc) + " (" + msg + ")");
    }
    sqlite3_extended_result_codes(db, 1);
    sqlite3_busy_timeout(db, kBusyTimeoutMs);
    sqliteExec(db, path, "PRAGMA journal_mode=DELETE;");
    sqliteExec(db, path, "BEGIN TRANSACTION;");
    for (const char* sql : kCreateTables) sqliteExec(db, path, sql);
    SqliteStatement schema(db, path, "INSERT INTO schema (schema_version, ros_distro) VALUES (?, ?)");
    schema.bind(1, std::int64_t{kSchemaVersion});
    schema.bind(2, ros_distro);
    schema.execute();
    sqliteExec(db, path, "COMMIT;");
    insert_topic = SqliteStatement(db, path,
                                   "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles, "
                                   "type_description_hash) VALUES (?, ?, ?, ?, '')");
    insert_definition = SqliteStatement(db, path,
                                        "INSERT INTO message_definitions (topic_type, encoding, "
                                        "encoded_message_definition, type_description_hash) VALUES (?, ?, ?, '')");
    insert_message = SqliteStatement(db, path, "INSERT INTO messages (timestamp, topic_id, data) VALUES (?, ?, ?)");
  }

  void begin() {
    if (in_transaction) return;
    sqliteExec(db, path, "BEGIN TRANSACTION;");
    in_transaction = true;
  }

  void commit() {
    if (!in_transaction) return;
    sqliteExec(db, path, "COMMIT;");
    in_transaction = false;
    pending_messages = pending_bytes = 0;
  }

  void writeMetadata() {
    Rosbag2FileMetadata m;
    m.file_name = std::filesystem::path(path).filename().string();
    m.message_count = message_count;
    m.start_ns = message_count ? t_min : std::numeric_limits<std::int64_t>::max();
    m.duration_ns = message_count ? t_max - t_min : 0;
    for (const auto& [id, t] : topics) m.topics.push_back(t.meta);
    SqliteStatement st(db, path, "INSERT INTO metadata (metadata_version, metadata) VALUES (?, ?)");
    st.bind(1, std::int64_t{kRosbag2MetadataVersion});
    st.bind(2, rosbag2MetadataYaml(m));
    st.execute();
  }

  void close() {
    if (closed) return;
    closed = true;  // a failure below leaves the file as the last commit made it
    begin();
    writeMetadata();
    commit();
    insert_message = SqliteStatement();
    insert_topic = SqliteStatement();
    insert_definition = SqliteStatement();
    const int rc = sqlite3_close(db);
    sqlite3* const failed = rc == SQLITE_OK ? nullptr : db;
    db = nullptr;
    if (failed) {
      sqlite3_close_v2(failed);
      fail("cannot close: " + sqliteProblem(rc));
    }
  }

  ~Impl() {
    insert_message = SqliteStatement();
    insert_topic = SqliteStatement();
    insert_definition = SqliteStatement();
    if (db) sqlite3_close_v2(db);
  }
};

Sqlite3BagWriter::Sqlite3BagWriter(const std::string& path, const std::string& ros_distro)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->open(ros_distro);
}

Sqlite3BagWriter::~Sqlite3BagWriter() {
  if (impl_->closed) return;
  try {
    impl_->close();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

std::int64_t Sqlite3BagWriter::addTopic(const std::string& name, const std::string& type,
                                        const std::string& serialization_format,
                                        const std::string& offered_qos_profiles, const std::string& definition) {
  Impl& w = *impl_;
  if (w.closed) w.fail("addTopic after close()");
  for (const auto& [id, t] : w.topics) {
    if (t.meta.name != name) continue;
    if (t.meta.type == type && t.meta.serialization_format == serialization_format) return id;  // as rosbag2: once
    w.fail("topic '" + name + "' added twice with different types ('" + t.meta.type + "', '" + type + "')");
  }
  w.insert_topic.bind(1, name);
  w.insert_topic.bind(2, type);
  w.insert_topic.bind(3, serialization_format);
  w.insert_topic.bind(4, offered_qos_profiles);
  w.insert_topic.execute();
  const std::int64_t id = sqlite3_last_insert_rowid(w.db);
  if (!w.defined_types.count(type)) {
    // rosbag2 stores encoding "unknown" with an empty text when it has no definition.
    w.insert_definition.bind(1, type);
    w.insert_definition.bind(2, std::string(definition.empty() ? "unknown" : "ros2msg"));
    w.insert_definition.bind(3, definition);
    w.insert_definition.execute();
    w.defined_types.insert(type);
  }
  WriterTopic t;
  t.meta = {name, type, serialization_format, offered_qos_profiles, 0};
  w.topics.emplace(id, std::move(t));
  return id;
}

void Sqlite3BagWriter::write(std::int64_t topic_id, std::int64_t timestamp_ns, const std::uint8_t* data,
                             std::size_t size) {
  Impl& w = *impl_;
  if (w.closed) w.fail("write after close()");
  const auto it = w.topics.find(topic_id);
  if (it == w.topics.end()) w.fail("write on topic id " + std::to_string(topic_id) + ", which addTopic did not return");
  if (!data && size > 0) w.fail("write of " + std::to_string(size) + " bytes from a null pointer");
  w.begin();
  w.insert_message.bind(1, timestamp_ns);
  w.insert_message.bind(2, topic_id);
  w.insert_message.bindBlob(3, data, size);
  w.insert_message.execute();
  ++it->second.meta.message_count;
  ++w.message_count;
  w.t_min = std::min(w.t_min, timestamp_ns);
  w.t_max = std::max(w.t_max, timestamp_ns);
  ++w.pending_messages;
  w.pending_bytes += size;
  if (w.pending_messages >= kFlushMessages || w.pending_bytes >= kFlushBytes) w.commit();
}

void Sqlite3BagWriter::close() { impl_->close(); }

}  // namespace lion
