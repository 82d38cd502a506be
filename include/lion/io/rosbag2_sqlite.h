#pragma once
/// rosbag2's sqlite3 storage (`.db3`), through Debian's libsqlite3: read-only reading of
/// every schema rosbag2 has written (the `topics` table with or without
/// offered_qos_profiles / type_description_hash, with or without the `schema`, `metadata`
/// and `message_definitions` tables), and writing in the current schema (version 4:
/// schema, metadata, topics, message_definitions, messages, as Jazzy writes them).
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "lion/io/recording.h"

namespace lion {

/// A `.db3` as a RecordingReader: topics from the `topics` table (definitions from
/// `message_definitions` when present, counts from `messages`), messages in
/// (timestamp, id) order. Opened read-only without taking locks when the file or its
/// directory is not writable. Throws BagError naming the file: missing, not an SQLite
/// database, not a rosbag2 database (no topics/messages table), corrupt, locked.
class Sqlite3BagReader : public RecordingReader {
 public:
  explicit Sqlite3BagReader(const std::string& path);
  ~Sqlite3BagReader() override;
  RecordingFormat format() const override { return RecordingFormat::kSqlite3; }
  std::string describe() const override;
  const std::vector<RecordingTopic>& topics() const override;
  void selectTopics(const std::set<std::size_t>& topics) override;
  bool next(RecordedMessage& out) override;
  /// The `schema` table's version and ros_distro ("" / 0 when absent).
  int schemaVersion() const;
  std::string rosDistro() const;
  /// The `topics` table's offered_qos_profiles / type_description_hash of topic index
  /// `topic` ("" when the column is absent); throws std::out_of_range for a bad index.
  const std::string& offeredQosProfiles(std::size_t topic) const;
  const std::string& typeDescriptionHash(std::size_t topic) const;
  /// Whether the file was opened with SQLite's immutable=1 (read-only location, or a
  /// read-only open that failed on the -wal/-shm files): no locks, no -wal content read.
  bool openedImmutable() const;
  std::vector<std::string> warnings() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a `.db3` as rosbag2 does (one transaction per flush, index on timestamp).
class Sqlite3BagWriter {
 public:
  /// Creates/overwrites; throws BagError naming the file.
  explicit Sqlite3BagWriter(const std::string& path, const std::string& ros_distro = "jazzy");
  ~Sqlite3BagWriter();
  /// Returns the topic id (1, 2, ...). definition: ros2msg text (stored in message_definitions).
  std::int64_t addTopic(const std::string& name, const std::string& type, const std::string& serialization_format,
                        const std::string& offered_qos_profiles, const std::string& definition);
  void write(std::int64_t topic_id, std::int64_t timestamp_ns, const std::uint8_t* data, std::size_t size);
  /// Commits and closes; throws BagError on an SQLite error.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion
