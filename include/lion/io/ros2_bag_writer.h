#pragma once
/// ROS 2 recording output: a rosbag2 bag directory as `ros2 bag record` leaves it, a
/// `metadata.yaml` (version 5, readable by Humble and later) beside one storage file,
/// `<name>_0.mcap` (zstd chunks, summary, schemas of encoding ros2msg) or `<name>_0.db3`
/// (sqlite3). Messages are CDR (little endian) with ROS 2 type names; the content of every
/// message equals what BagWriter (ROS 1) writes for the same call.
#include <memory>
#include <string>

#include "lion/io/bag_writer.h"

namespace lion {

enum class Rosbag2Storage { kMcap, kSqlite3 };
const char* toString(Rosbag2Storage s);

class Ros2BagWriter : public SensorBagWriter {
 public:
  /// Creates the directory `dir` (refused when it exists and is not empty: rosbag2 does
  /// the same), its storage file named after the directory. Throws BagError.
  Ros2BagWriter(const std::string& dir, Rosbag2Storage storage);
  ~Ros2BagWriter() override;
  Ros2BagWriter(const Ros2BagWriter&) = delete;
  Ros2BagWriter& operator=(const Ros2BagWriter&) = delete;

  void writeImu(const std::string& topic, const ImuSample& imu, const std::string& frame_id) override;
  void writeVelodyneCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) override;
  /// livox_ros_driver2/msg/CustomMsg (lion/io/ros_msgs.h livoxFromScan).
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
