#pragma once
/// ROS1 bag input through librosbag_storage: a strictly time-ordered stream of IMU
/// (sensor_msgs/Imu), lidar (sensor_msgs/PointCloud2) and wheel (nav_msgs/Odometry, twist)
/// messages. Time order is by header stamp (falling back to record time when a stamp is 0).
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "lion/core/types.h"
#include "lion/io/pointcloud2.h"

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
};

/// One message of the stream.
struct SensorMessage {
  enum class Kind : std::uint8_t { kImu, kLidar, kWheel };
  Kind kind = Kind::kImu;
  double t = 0.0;                            ///< stamp used for ordering [s]
  ImuSample imu;
  LidarScan lidar;
  WheelSample wheel;
};

/// Counts of what was read, per topic, and problems met on the way.
struct BagReadStats {
  std::map<std::string, std::size_t> messages;   ///< per topic
  std::size_t reordered = 0;                     ///< messages whose stamp went back in time and were sorted
  std::size_t dropped_points = 0;                ///< NaN/Inf points dropped
};

class BagReader {
 public:
  /// Opens the bag; throws BagError (missing file, corrupt bag, wrong type on a topic).
  BagReader(const std::string& path, BagReaderOptions options);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  /// Next message in time order; false at the end. Throws BagError on a corrupt chunk or
  /// a message that cannot be decoded (names topic and problem).
  bool next(SensorMessage& out);

  const BagReadStats& stats() const;
  /// The layout detected on the lidar topic (after the first cloud has been decoded).
  const PointCloudLayout* lidarLayout() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion
