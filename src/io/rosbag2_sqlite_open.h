#pragma once
// Opening a rosbag2 `.db3` read-only and reading its catalogue (schema, topics,
// definitions, counts). Internal to lion_io (src/io/rosbag2_sqlite_reader.cpp).
#include <sqlite3.h>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "lion/io/recording.h"

namespace lion {
namespace detail {

/// A read-only connection to a `.db3`.
struct SqliteReadConnection {
  sqlite3* db = nullptr;
  bool immutable = false;            ///< opened with the URI parameter immutable=1
  std::string immutable_reason;      ///< why ("" when not immutable)
};

/// Opens `path` read-only (SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, busy timeout
/// `busy_timeout_ms`) and runs a first query on its schema. The file is opened with
/// immutable=1 (no locks, no -shm/-wal files touched) when it or its directory is not
/// writable, or when the plain read-only open fails on the -wal/-shm files. Throws BagError
/// naming the file: missing, a directory, not an SQLite database, corrupt, locked.
/// `tables` receives the names of the database's tables.
SqliteReadConnection openSqliteReadOnly(const std::string& path, int busy_timeout_ms,
                                        std::set<std::string>& tables);

/// The catalogue of a rosbag2 `.db3`.
struct Rosbag2SqliteCatalogue {
  int schema_version = 0;            ///< the `schema` table's version (0: no such table)
  std::string ros_distro;
  std::vector<RecordingTopic> topics;           ///< in `topics` id order
  std::vector<std::int64_t> topic_ids;          ///< the sqlite id of each topic
  std::vector<std::string> qos_profiles;        ///< offered_qos_profiles per topic ("" when absent)
  std::vector<std::string> type_hashes;         ///< type_description_hash per topic ("" when absent)
  std::map<std::int64_t, std::uint64_t> orphan_counts;  ///< messages on ids absent from `topics`
  std::uint64_t message_count = 0;              ///< all rows of `messages`
};

/// Reads the catalogue; throws BagError naming the file ("not a rosbag2 sqlite3 bag" when
/// the `topics` or `messages` table or a needed column is missing).
Rosbag2SqliteCatalogue readRosbag2Catalogue(sqlite3* db, const std::string& path,
                                            const std::set<std::string>& tables);

}  // namespace detail
}  // namespace lion
