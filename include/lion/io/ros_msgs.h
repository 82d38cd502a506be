#pragma once
/// The ROS messages LION reads and writes, in a ROS-free form, with their CDR (ROS 2)
/// decoders and encoders, and the ROS 1 serialization of the Livox CustomMsg (the other
/// ROS 1 types go through the ROS 1 message headers, lion/io/ros_convert.h).
///
/// Decoders throw CdrError naming the type and the problem (a truncated message, a length
/// beyond the bytes left, an encapsulation that is not CDR).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lion/core/types.h"
#include "lion/io/cdr.h"
#include "lion/io/pointcloud2.h"

namespace lion {

/// std_msgs/Header (ROS 2: builtin_interfaces/Time stamp {int32 sec, uint32 nanosec}, frame_id).
struct RosHeader {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string frame_id;
  double stamp() const { return static_cast<double>(sec) + 1e-9 * static_cast<double>(nanosec); }
  bool zero() const { return sec == 0 && nanosec == 0; }
};

struct ImuMsg {  ///< sensor_msgs/msg/Imu
  RosHeader header;
  Quat orientation = Quat::Identity();
  std::array<double, 9> orientation_covariance{};
  Vec3 angular_velocity = Vec3::Zero();
  std::array<double, 9> angular_velocity_covariance{};
  Vec3 linear_acceleration = Vec3::Zero();
  std::array<double, 9> linear_acceleration_covariance{};
};

struct TwistMsg {  ///< geometry_msgs/msg/Twist
  Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();
};

struct OdometryMsg {  ///< nav_msgs/msg/Odometry
  RosHeader header;
  std::string child_frame_id;
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  std::array<double, 36> pose_covariance{};
  TwistMsg twist;
  std::array<double, 36> twist_covariance{};
};

struct PoseStampedMsg {  ///< geometry_msgs/msg/PoseStamped
  RosHeader header;
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

struct TwistStampedMsg {  ///< geometry_msgs/msg/TwistStamped
  RosHeader header;
  TwistMsg twist;
};

struct TwistWithCovarianceStampedMsg {  ///< geometry_msgs/msg/TwistWithCovarianceStamped
  RosHeader header;
  TwistMsg twist;
  std::array<double, 36> covariance{};
};

struct TransformStampedMsg {  ///< geometry_msgs/msg/TransformStamped
  RosHeader header;           ///< frame_id: the parent
  std::string child_frame_id;
  Vec3 translation = Vec3::Zero();
  Quat rotation = Quat::Identity();
};

struct NavSatFixMsg {  ///< sensor_msgs/msg/NavSatFix (its status a sensor_msgs/msg/NavSatStatus)
  RosHeader header;
  std::int8_t status = 0;     ///< -1 no fix, 0 fix, 1 SBAS, 2 GBAS
  std::uint16_t service = 0;  ///< GPS 1, GLONASS 2, COMPASS 4, GALILEO 8
  double latitude = 0.0, longitude = 0.0, altitude = 0.0;  ///< [deg], [deg], [m]
  std::array<double, 9> position_covariance{};              ///< ENU [m^2], row major
  std::uint8_t position_covariance_type = 0;
};

struct TfMessageMsg {  ///< tf2_msgs/msg/TFMessage
  std::vector<TransformStampedMsg> transforms;
};

struct LivoxPoint {  ///< livox_ros_driver(2)/CustomPoint
  std::uint32_t offset_time = 0;  ///< [ns] after timebase
  float x = 0.f, y = 0.f, z = 0.f;
  std::uint8_t reflectivity = 0, tag = 0, line = 0;
};

struct LivoxCustomMsg {  ///< livox_ros_driver2/msg/CustomMsg (ROS 2), livox_ros_driver/CustomMsg (ROS 1)
  RosHeader header;
  std::uint64_t timebase = 0;     ///< [ns] time of the first point
  std::uint32_t point_num = 0;
  std::uint8_t lidar_id = 0;
  std::array<std::uint8_t, 3> rsvd{};
  std::vector<LivoxPoint> points;
};

// ROS 2 (CDR) decoders. `data` includes the 4-byte encapsulation header.
ImuMsg decodeImuCdr(const std::vector<std::uint8_t>& data);
OdometryMsg decodeOdometryCdr(const std::vector<std::uint8_t>& data);
PoseStampedMsg decodePoseStampedCdr(const std::vector<std::uint8_t>& data);
TwistStampedMsg decodeTwistStampedCdr(const std::vector<std::uint8_t>& data);
TwistWithCovarianceStampedMsg decodeTwistWithCovarianceStampedCdr(const std::vector<std::uint8_t>& data);
TfMessageMsg decodeTfMessageCdr(const std::vector<std::uint8_t>& data);
NavSatFixMsg decodeNavSatFixCdr(const std::vector<std::uint8_t>& data);
LivoxCustomMsg decodeLivoxCustomMsgCdr(const std::vector<std::uint8_t>& data);
/// sensor_msgs/msg/PointCloud2; raw.stamp = header stamp (0 when the header stamp is 0).
RawPointCloud decodePointCloud2Cdr(const std::vector<std::uint8_t>& data, RosHeader* header = nullptr);
/// The header alone (every stamped type starts with it), for stamps in `lion info`.
RosHeader decodeHeaderCdr(const std::vector<std::uint8_t>& data);

// ROS 2 (CDR, little endian) encoders.
std::vector<std::uint8_t> encodeImuCdr(const ImuMsg& msg);
std::vector<std::uint8_t> encodeOdometryCdr(const OdometryMsg& msg);
std::vector<std::uint8_t> encodePoseStampedCdr(const PoseStampedMsg& msg);
std::vector<std::uint8_t> encodeTwistStampedCdr(const TwistStampedMsg& msg);
std::vector<std::uint8_t> encodeTwistWithCovarianceStampedCdr(const TwistWithCovarianceStampedMsg& msg);
std::vector<std::uint8_t> encodeTfMessageCdr(const TfMessageMsg& msg);
std::vector<std::uint8_t> encodeNavSatFixCdr(const NavSatFixMsg& msg);
std::vector<std::uint8_t> encodeLivoxCustomMsgCdr(const LivoxCustomMsg& msg);
std::vector<std::uint8_t> encodePointCloud2Cdr(const RawPointCloud& cloud, const RosHeader& header);

// ROS 1 serialization of the Livox CustomMsg (little endian, no alignment, uint32-length
// strings without NUL, ROS 1 Header {uint32 seq, uint32 sec, uint32 nsec, string frame_id}).
LivoxCustomMsg decodeLivoxCustomMsgRos1(const std::vector<std::uint8_t>& data);
std::vector<std::uint8_t> encodeLivoxCustomMsgRos1(const LivoxCustomMsg& msg, std::uint32_t seq = 0);

/// A Livox CustomMsg as a PointCloud2-like cloud in the Livox PointCloud2 layout
/// (x y z float32, intensity float32 = reflectivity, tag uint8, line uint8, offset_time
/// uint32 ns relative to the stamp), stamp = timebase (header stamp when timebase is 0),
/// so the one PointCloud2 decoder handles it.
RawPointCloud rawCloudFromLivox(const LivoxCustomMsg& msg);

/// A scan as a Livox CustomMsg (what the simulated Mid-360 writes): timebase = the header
/// stamp [ns], offset_time = dt rounded to ns (negative dt clamped to 0), reflectivity =
/// intensity clamped to 0..255, line = ring.
LivoxCustomMsg livoxFromScan(const LidarScan& scan, const RosHeader& header);

/// The ROS 1 type name, MD5 sum and message definition of livox_ros_driver/CustomMsg.
struct Ros1TypeInfo {
  const char* type;
  const char* md5;
  const char* definition;
};
const Ros1TypeInfo& livoxCustomMsgRos1Type();

/// Message definitions as rosbag2 stores them (MCAP schema encoding "ros2msg": the type's
/// .msg text, then each dependency after a line of 80 '=' and "MSG: pkg/msg/Type"), for
/// the types above ("sensor_msgs/msg/Imu", ..., "livox_ros_driver2/msg/CustomMsg").
/// Throws std::invalid_argument for another type.
std::string ros2MessageDefinition(const std::string& type);

}  // namespace lion
