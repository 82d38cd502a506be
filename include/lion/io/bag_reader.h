#pragma once
/// Sensor input from a recording of any format lion/io/recording.h opens (ROS 1 bag, MCAP,
/// sqlite3, rosbag2 directory): a strictly time-ordered stream of IMU (sensor_msgs/Imu),
/// lidar (sensor_msgs/PointCloud2, livox_ros_driver(2)/CustomMsg) and wheel
/// (nav_msgs/Odometry, geometry_msgs/TwistStamped, geometry_msgs/TwistWithCovarianceStamped:
/// twist.linear.x and twist.angular.z) messages, ROS 1 or CDR serialized. Time order is by
/// header stamp (falling back to record time when a stamp is 0).
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lion/core/sensor_message.h"
#include "lion/core/types.h"
#include "lion/io/pointcloud2.h"
#include "lion/io/recording.h"

namespace lion {

/// A bag that cannot be read as asked: names the file, topic (if any) and problem.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BagReaderOptions {
  std::string imu_topic = "/imu/data";      ///< empty: not read
  std::string lidar_topic = "/velodyne_points";
  std::string wheel_topic = "/wheel/odom";
  bool require_all_topics = false;           ///< missing topic is an error (else a warning)
  PointCloudDecodeOptions cloud;             ///< time field choice, range crop
  /// Messages are held back until a message stamped this much later has been read, so a
  /// bag recorded out of stamp order comes out sorted. A message older than one already
  /// handed out is dropped and counted (BagReadStats::dropped_late). [s]
  double reorder_window = 0.5;
  std::size_t reorder_max_messages = 100000; ///< the buffer never holds more than this
  /// Wheel variances used when an Odometry message's twist covariance is zero.
  double wheel_speed_noise = 0.05;           ///< [m/s]
  double wheel_yaw_rate_noise = 0.05;        ///< [rad/s]
};

struct LionConfig;
/// Topics, time field, range crop, azimuth sweep and wheel noise from the config.
BagReaderOptions bagReaderOptionsFromConfig(const LionConfig& config);

/// Counts of what was read, per topic, and problems met on the way.
struct BagReadStats {
  std::map<std::string, std::size_t> messages;   ///< per topic
  std::size_t reordered = 0;                     ///< messages whose stamp went back in time and were sorted
  std::size_t dropped_points = 0;                ///< NaN/Inf points dropped
  std::size_t dropped_duplicates = 0;            ///< same stamp as the previous message of its topic
  std::size_t dropped_late = 0;                  ///< older than the reorder window could fix
  /// Messages whose bytes were read but could not be decoded (a malformed PointCloud2, an
  /// IMU or odometry message that does not deserialize): skipped, per topic.
  std::map<std::string, std::size_t> undecodable;
  std::string first_undecodable;                 ///< topic, record time and reason of the first one
  std::size_t undecodableTotal() const;
};

/// "N undecodable message(s) skipped (topic: count, ...; first: reason)", or "" when none.
std::string undecodableSummary(const BagReadStats& stats);

/// The bag as a MessageSource (lion/core/sensor_message.h).
class BagReader : public MessageSource {
 public:
  /// Opens the recording (format from its content); throws BagError (missing file, corrupt
  /// container, wrong type on a topic, a topic serialized in a format other than ros1 / cdr).
  BagReader(const std::string& path, BagReaderOptions options);
  ~BagReader() override;
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  /// Next message in time order; false at the end. A message that cannot be decoded is
  /// skipped, logged (rate-limited) and counted (BagReadStats::undecodable); a corrupt
  /// chunk or record, after which the bag cannot be read on, throws BagError (names topic
  /// and problem).
  bool next(SensorMessage& out) override;

  const BagReadStats& stats() const;
  /// Whether the bag has the configured topic of this sensor (with the right type).
  bool hasSensor(SensorMessage::Kind kind) const;
  /// The layout detected on the lidar topic (after the first cloud has been decoded).
  const PointCloudLayout* lidarLayout() const;
  /// The container being read (format, topics, warnings such as a truncated file's cut).
  const RecordingReader& recording() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What `lion info` shows about one topic of a bag.
struct BagTopicSummary {
  std::string topic;
  std::string type;                          ///< as recorded (ROS 1 or ROS 2 spelling)
  std::string encoding;                      ///< serialization format: "ros1", "cdr", ...
  bool decodable = true;                     ///< the encoding is one LION decodes (ros1, cdr)
  std::size_t count = 0;                     ///< messages read
  std::uint64_t indexed_count = 0;           ///< as the container's index / metadata states
  bool indexed_count_known = false;
  double first_time = 0.0, last_time = 0.0;  ///< record times [s]
  double duration = 0.0;                     ///< last - first record time [s]
  double rate_record = 0.0;   ///< 1 / median record-time period [Hz], as `rosbag info --freq`; 0 if < 2 msgs
  double rate_stamp = 0.0;    ///< 1 / median header-stamp period [Hz]; 0 if no header or < 2 msgs
  std::size_t stamp_reorders = 0;            ///< header stamps going back in time
  // PointCloud2 topics: the first message decoded.
  bool is_cloud = false;
  PointCloudLayout layout;
  std::size_t first_cloud_points = 0;        ///< width * height of the first cloud
  std::string cloud_error;                   ///< why the first cloud could not be decoded
};

struct BagSummary {
  std::string path;
  std::string format;                        ///< the container, RecordingReader::describe()
  std::vector<std::string> warnings;         ///< notes that lose no message (RecordingReader::warnings)
  std::vector<std::string> damage;           ///< where messages were lost, e.g. a truncated MCAP's cut
  double start = 0.0, end = 0.0, duration = 0.0;  ///< record times [s]
  std::size_t messages = 0;
  std::vector<BagTopicSummary> topics;       ///< sorted by topic name
};

/// Reads a whole recording (every message, to get header stamps). Throws BagError naming
/// the file for a missing or corrupted recording (a cut MCAP is read up to the cut and
/// named in `damage`).
BagSummary summarizeBag(const std::string& path, const PointCloudDecodeOptions& cloud_options = {});

}  // namespace lion
