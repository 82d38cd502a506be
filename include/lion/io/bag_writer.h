#pragma once
/// Recording output: the sensor-message writer interface, and its ROS 1 bag implementation
/// through librosbag_storage (the ROS 2 one, MCAP or sqlite3, is lion/io/ros2_bag_writer.h).
#include <memory>
#include <string>

#include "lion/core/types.h"

namespace lion {

/// How rosbag compresses the chunks of a written bag.
enum class BagCompression { kNone, kBz2, kLz4 };

/// Writes sensor messages into a recording, each stamped (header and record time) with
/// its own time. Every implementation gives the same message content for the same call
/// (so `lion run` decodes the same inputs whatever the format). Errors throw BagError
/// (lion/io/bag_reader.h) naming the file.
class SensorBagWriter {
 public:
  virtual ~SensorBagWriter() = default;
  virtual void writeImu(const std::string& topic, const ImuSample& imu, const std::string& frame_id) = 0;
  /// sensor_msgs/PointCloud2 in the Velodyne driver layout (x y z intensity ring time).
  virtual void writeVelodyneCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) = 0;
  /// A Livox CustomMsg (livox_ros_driver/CustomMsg in ROS 1, livox_ros_driver2/msg/CustomMsg
  /// in ROS 2), as lion/io/ros_msgs.h livoxFromScan builds it.
  virtual void writeLivoxCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) = 0;
  /// nav_msgs/Odometry carrying the wheel twist (linear.x, angular.z) and its variances.
  virtual void writeWheelOdometry(const std::string& topic, const WheelSample& wheel, const std::string& frame_id,
                                  const std::string& child_frame_id) = 0;
  /// nav_msgs/Odometry with a full pose (for estimator output).
  virtual void writeOdometry(const std::string& topic, const OdometryOutput& odom, const std::string& frame_id,
                             const std::string& child_frame_id) = 0;
  virtual void writePose(const std::string& topic, double t, const Pose& T, const std::string& frame_id) = 0;
  /// One tf2_msgs/TFMessage on /tf_static with parent <- child (latched / transient local).
  virtual void writeStaticTransform(double t, const Pose& T_parent_child, const std::string& parent,
                                    const std::string& child) = 0;
  /// Finishes the recording (index, summary, metadata); further writes throw.
  virtual void close() = 0;
  /// Where the recording is (a file, or a rosbag2 directory).
  virtual std::string path() const = 0;
};

class BagWriter : public SensorBagWriter {
 public:
  /// Creates/overwrites the bag; throws BagError (from bag_reader.h) when it cannot.
  explicit BagWriter(const std::string& path, BagCompression compression = BagCompression::kNone);
  ~BagWriter() override;
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  void writeImu(const std::string& topic, const ImuSample& imu, const std::string& frame_id) override;
  void writeVelodyneCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) override;
  void writeLivoxCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) override;
  void writeWheelOdometry(const std::string& topic, const WheelSample& wheel, const std::string& frame_id,
                          const std::string& child_frame_id) override;
  void writeOdometry(const std::string& topic, const OdometryOutput& odom, const std::string& frame_id,
                     const std::string& child_frame_id) override;
  void writePose(const std::string& topic, double t, const Pose& T, const std::string& frame_id) override;
  void writeStaticTransform(double t, const Pose& T_parent_child, const std::string& parent,
                            const std::string& child) override;
  void close() override;
  std::string path() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion
