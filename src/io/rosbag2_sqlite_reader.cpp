// Sqlite3BagReader: a rosbag2 .db3 as a RecordingReader; messages by (timestamp, id).
#include <spdlog/spdlog.h>

#include <filesystem>
#include <map>
#include <stdexcept>

#include "lion/io/rosbag2_sqlite.h"
#include "rosbag2_sqlite_open.h"
#include "sqlite_db.h"

namespace lion {

using namespace detail;

namespace {
constexpr int kBusyTimeoutMs = 2000;  ///< a locked database fails after this wait, never hangs
}  // namespace

struct Sqlite3BagReader::Impl {
  std::string path;
  SqliteReadConnection conn;
  Rosbag2SqliteCatalogue cat;
  std::map<std::int64_t, std::size_t> index_of_id;
  std::set<std::size_t> selection;
  SqliteStatement messages;
  bool started = false, done = false;
  std::vector<std::string> warnings;
  std::string error;  ///< the BagError that stopped next() ("" while none)

  ~Impl() {
    messages = SqliteStatement();  // finalized before the connection closes
    sqlite3_close(conn.db);
  }

  void start() {
    std::string sql = "SELECT topic_id, timestamp, data FROM messages";
    if (!selection.empty()) {
      std::string ids;
      for (const std::size_t i : selection) ids += (ids.empty() ? "" : ", ") + std::to_string(cat.topic_ids[i]);
      sql += " WHERE topic_id IN (" + ids + ")";
    }
    sql += " ORDER BY timestamp, id";
    messages = SqliteStatement(conn.db, path, sql);
    started = true;
  }

  bool next(RecordedMessage& out) {
    // After an error the statement would restart from the first row: the error stays.
    if (!error.empty()) throw BagError(error);
    if (done) return false;
    try {
      return step(out);
    } catch (const BagError& e) {
      error = e.what();
      throw;
    }
  }

  bool step(RecordedMessage& out) {
    if (!started) start();
    while (messages.step()) {
      const auto it = index_of_id.find(messages.columnInt(0));
      if (it == index_of_id.end()) continue;  // a topic id the topics table lacks (a warning says how many)
      out.topic = it->second;
      out.log_time_ns = messages.columnInt(1);
      std::size_t size = 0;
      const std::uint8_t* blob = messages.columnBlob(2, size);
      if (blob && size > 0) {
        out.data.assign(blob, blob + size);
      } else {
        out.data.clear();
      }
      return true;
    }
    done = true;
    return false;
  }
};

Sqlite3BagReader::Sqlite3BagReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  std::set<std::string> tables;
  impl_->conn = openSqliteReadOnly(path, kBusyTimeoutMs, tables);
  if (impl_->conn.immutable) {
    spdlog::debug("sqlite3 bag '{}': opened with immutable=1 ({})", path, impl_->conn.immutable_reason);
    std::error_code ec;
    const auto wal_size = std::filesystem::file_size(path + "-wal", ec);
    if (!ec && wal_size > 0) {
      impl_->warnings.push_back("sqlite3 bag '" + path + "': opened with immutable=1 (" +
                                impl_->conn.immutable_reason + "); its -wal file (" + std::to_string(wal_size) +
                                " bytes) is not read: messages not yet checkpointed are missing");
    }
  }
  impl_->cat = readRosbag2Catalogue(impl_->conn.db, path, tables);
  for (std::size_t i = 0; i < impl_->cat.topic_ids.size(); ++i) impl_->index_of_id.emplace(impl_->cat.topic_ids[i], i);
  for (const auto& [id, n] : impl_->cat.orphan_counts) {
    impl_->warnings.push_back("sqlite3 bag '" + path + "': " + std::to_string(n) + " messages on topic id " +
                              std::to_string(id) + ", which the topics table does not have (skipped)");
  }
}

Sqlite3BagReader::~Sqlite3BagReader() = default;

std::string Sqlite3BagReader::describe() const {
  const auto& cat = impl_->cat;
  std::string s = "rosbag2 sqlite3 (.db3), ";
  s += cat.schema_version > 0 ? "schema version " + std::to_string(cat.schema_version) : std::string("no schema table");
  if (!cat.ros_distro.empty()) s += " (" + cat.ros_distro + ")";
  s += ", " + std::to_string(cat.topics.size()) + " topics, " + std::to_string(cat.message_count) + " messages";
  if (impl_->conn.immutable) s += ", read with immutable=1 (" + impl_->conn.immutable_reason + ")";
  return s;
}

const std::vector<RecordingTopic>& Sqlite3BagReader::topics() const { return impl_->cat.topics; }

void Sqlite3BagReader::selectTopics(const std::set<std::size_t>& topics) {
  if (impl_->started) throw BagError("sqlite3 bag '" + impl_->path + "': selectTopics after the first next()");
  for (const std::size_t i : topics) {
    if (i >= impl_->cat.topics.size()) {
      throw BagError("sqlite3 bag '" + impl_->path + "': selectTopics: no topic index " + std::to_string(i) + " (" +
                     std::to_string(impl_->cat.topics.size()) + " topics)");
    }
  }
  impl_->selection = topics;
}

bool Sqlite3BagReader::next(RecordedMessage& out) { return impl_->next(out); }

int Sqlite3BagReader::schemaVersion() const { return impl_->cat.schema_version; }
std::string Sqlite3BagReader::rosDistro() const { return impl_->cat.ros_distro; }
const std::string& Sqlite3BagReader::offeredQosProfiles(std::size_t topic) const {
  return impl_->cat.qos_profiles.at(topic);
}
const std::string& Sqlite3BagReader::typeDescriptionHash(std::size_t topic) const {
  return impl_->cat.type_hashes.at(topic);
}
bool Sqlite3BagReader::openedImmutable() const { return impl_->conn.immutable; }
std::vector<std::string> Sqlite3BagReader::warnings() const { return impl_->warnings; }

}  // namespace lion
