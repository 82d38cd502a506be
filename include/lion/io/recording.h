#pragma once
/// A recording of serialized ROS messages, whatever its container: a ROS 1 `.bag`, a
/// rosbag2 directory (`metadata.yaml` beside `.mcap` or `.db3` files), a bare `.mcap`, a
/// bare `.db3`. The format is recognised from the content (magic bytes, metadata), not the
/// name. Messages come out raw (the bytes as recorded, with the topic's serialization
/// format), in the container's order: ROS 1 and sqlite3 by record time, MCAP in file order,
/// the files of a rosbag2 directory one after the other. Typed decoding and the reorder by
/// header stamp sit on top (lion/io/bag_reader.h).
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace lion {

/// Container formats LION reads.
enum class RecordingFormat : std::uint8_t { kRos1Bag, kMcap, kSqlite3, kRosbag2Directory };
const char* toString(RecordingFormat f);

/// One topic of a recording.
struct RecordingTopic {
  std::string name;
  /// As recorded: "sensor_msgs/Imu" (ROS 1) or "sensor_msgs/msg/Imu" (ROS 2).
  std::string type;
  /// Serialization format of the message bytes: "ros1" or "cdr" (others are named, not decoded).
  std::string encoding;
  std::string definition;           ///< message definition text ("" when the container has none)
  std::string definition_encoding;  ///< "ros1msg", "ros2msg", "ros2idl", ""
  std::uint64_t message_count = 0;  ///< as the container's index states it
  bool count_known = false;         ///< false: the container has no count (read to know)
};

/// One message, raw.
struct RecordedMessage {
  std::size_t topic = 0;            ///< index into RecordingReader::topics()
  std::int64_t log_time_ns = 0;     ///< record (receive) time [ns]
  std::vector<std::uint8_t> data;   ///< serialized message (for CDR: with its 4-byte encapsulation header)
};

/// The record-time span of a recording as its index or metadata states it.
struct RecordingSpan {
  bool known = false;  ///< false: the container states none (read to know)
  std::int64_t start_ns = 0, end_ns = 0;
  double seconds() const { return known ? 1e-9 * static_cast<double>(end_ns - start_ns) : 0.0; }
};

/// A container being read. Errors (missing or corrupt file, truncation that loses data
/// in the middle) throw BagError (lion/io/bag_reader.h) naming the file and the problem.
class RecordingReader {
 public:
  virtual ~RecordingReader() = default;
  virtual RecordingFormat format() const = 0;
  /// "ROS 1 bag", "MCAP (zstd chunks, summary)", "rosbag2 directory, storage sqlite3, 5 files"...
  virtual std::string describe() const = 0;
  /// Every topic of the recording (known before the first next()).
  virtual const std::vector<RecordingTopic>& topics() const = 0;
  /// Restricts next() to these topic indexes (an empty set: every topic). Before the first next().
  virtual void selectTopics(const std::set<std::size_t>& topics) = 0;
  /// The next message; false at the end.
  virtual bool next(RecordedMessage& out) = 0;
  /// Notes on the reading that lose no message (a file opened immutable, an index that
  /// disagrees with the messages).
  virtual std::vector<std::string> warnings() const { return {}; }
  /// Where the recording is damaged and messages were lost (a truncated MCAP: its cut,
  /// after every complete message before it was read); empty when intact.
  virtual std::vector<std::string> damage() const { return {}; }
  /// First and last record time from the index / metadata (ROS 1 index, MCAP statistics,
  /// rosbag2 metadata.yaml); unknown for a bare .db3 and an MCAP without statistics.
  virtual RecordingSpan span() const { return {}; }
};

/// Format of what is at `path` (a file or a directory), from its content. Throws BagError
/// for a missing path or an unknown content (naming the first bytes found).
RecordingFormat detectRecordingFormat(const std::string& path);

/// Opens `path` as the detected format. Throws BagError.
std::unique_ptr<RecordingReader> openRecording(const std::string& path);

/// Nanoseconds -> seconds as ROS's Time::toSec() (sec + 1e-9 nsec, without the rounding of
/// a double holding 1e18 ns).
double nsToSeconds(std::int64_t ns);

/// "sensor_msgs/msg/Imu" -> "sensor_msgs/Imu": the ROS 1 spelling of a type name, to
/// compare types across ROS 1 and ROS 2.
std::string canonicalTypeName(const std::string& type);

}  // namespace lion
