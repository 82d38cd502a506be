// BagWriter: sensor and odometry messages into a ROS1 bag through librosbag_storage.
#include "lion/io/bag_writer.h"

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <spdlog/spdlog.h>

#include <boost/make_shared.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstring>

#include "lion/io/bag_reader.h"
#include "lion/io/pointcloud2.h"
#include "lion/io/ros_convert.h"
#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

/// A message already serialized (ROS 1 wire format), with its type's name, MD5 and
/// definition: what rosbag needs to write a type whose C++ header LION does not have.
struct SerializedRos1Message {
  const Ros1TypeInfo* info = nullptr;
  std::vector<std::uint8_t> bytes;
};

}  // namespace
}  // namespace lion

namespace ros {
namespace message_traits {
template <>
struct IsMessage<lion::SerializedRos1Message> : TrueType {};
template <>
struct MD5Sum<lion::SerializedRos1Message> {
  static const char* value(const lion::SerializedRos1Message& m) { return m.info->md5; }
};
template <>
struct DataType<lion::SerializedRos1Message> {
  static const char* value(const lion::SerializedRos1Message& m) { return m.info->type; }
};
template <>
struct Definition<lion::SerializedRos1Message> {
  static const char* value(const lion::SerializedRos1Message& m) { return m.info->definition; }
};
}  // namespace message_traits
namespace serialization {
template <>
struct Serializer<lion::SerializedRos1Message> {
  template <typename Stream>
  inline static void write(Stream& stream, const lion::SerializedRos1Message& m) {
    std::memcpy(stream.advance(static_cast<std::uint32_t>(m.bytes.size())), m.bytes.data(), m.bytes.size());
  }
  inline static std::uint32_t serializedLength(const lion::SerializedRos1Message& m) {
    return static_cast<std::uint32_t>(m.bytes.size());
  }
};
}  // namespace serialization
}  // namespace ros

namespace lion {
namespace {

ros::Time toRosTime(double t, const std::string& what) {
  if (!std::isfinite(t) || t < 0.0 || t > 4294967295.0) {
    throw BagError("bag writer: " + what + ": time " + std::to_string(t) + " s cannot be stored as ROS time");
  }
  return ros::Time(t);
}

void fill(geometry_msgs::Point& out, const Vec3& p) {
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
}
void fill(geometry_msgs::Vector3& out, const Vec3& v) {
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
}
void fill(geometry_msgs::Quaternion& out, const Quat& q) {
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  out.w = q.w();
}
void fill(geometry_msgs::Pose& out, const Pose& T) {
  fill(out.position, Vec3(T.translation()));
  fill(out.orientation, Quat(T.linear()).normalized());
}

}  // namespace

struct BagWriter::Impl {
  std::string path;
  rosbag::Bag bag;
  bool open = false;

  template <class M>
  void write(const std::string& topic, const ros::Time& stamp, const M& msg,
             const boost::shared_ptr<ros::M_string>& connection_header = {}) {
    if (!open) throw BagError("bag writer: '" + path + "' is closed; cannot write to " + topic);
    // rosbag rejects record times below TIME_MIN (1 ns); a stamp of 0 is recorded at 1 ns.
    const ros::Time record_time = stamp < ros::TIME_MIN ? ros::TIME_MIN : stamp;
    try {
      bag.write(topic, record_time, msg, connection_header);
    } catch (const rosbag::BagException& e) {
      throw BagError("bag writer: '" + path + "', topic " + topic + ": " + e.what());
    }
  }
};

BagWriter::BagWriter(const std::string& path, BagCompression compression) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  try {
    impl_->bag.open(path, rosbag::bagmode::Write);
    impl_->bag.setCompression(compression == BagCompression::kBz2   ? rosbag::compression::BZ2
                              : compression == BagCompression::kLz4 ? rosbag::compression::LZ4
                                                                    : rosbag::compression::Uncompressed);
  } catch (const rosbag::BagException& e) {
    throw BagError("cannot create bag '" + path + "': " + e.what());
  }
  impl_->open = true;
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("bag writer: closing '{}' failed: {}", impl_->path, e.what());
  }
}

void BagWriter::writeImu(const std::string& topic, const ImuSample& imu, const std::string& frame_id) {
  sensor_msgs::Imu msg;
  msg.header.stamp = toRosTime(imu.t, topic);
  msg.header.frame_id = frame_id;
  msg.orientation.w = 1.0;
  msg.orientation_covariance[0] = -1.0;  // REP 145: no orientation estimate
  fill(msg.angular_velocity, imu.omega_B);
  fill(msg.linear_acceleration, imu.acc_B);
  impl_->write(topic, msg.header.stamp, msg);
}

void BagWriter::writeVelodyneCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) {
  const RawPointCloud raw = encodeVelodyne(scan);
  const sensor_msgs::PointCloud2 msg = msgFromRawCloud(raw, toRosTime(raw.stamp, topic), frame_id);
  impl_->write(topic, msg.header.stamp, msg);
}

void BagWriter::writeLivoxCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) {
  const ros::Time stamp = toRosTime(scan.stamp, topic);
  RosHeader h;
  h.sec = static_cast<std::int32_t>(stamp.sec);
  h.nanosec = stamp.nsec;
  h.frame_id = frame_id;
  SerializedRos1Message msg;
  msg.info = &livoxCustomMsgRos1Type();
  msg.bytes = encodeLivoxCustomMsgRos1(livoxFromScan(scan, h));
  impl_->write(topic, stamp, msg);
}

void BagWriter::writeWheelOdometry(const std::string& topic, const WheelSample& wheel, const std::string& frame_id,
                                   const std::string& child_frame_id) {
  nav_msgs::Odometry msg;
  msg.header.stamp = toRosTime(wheel.t, topic);
  msg.header.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.pose.pose.orientation.w = 1.0;
  msg.twist.twist.linear.x = wheel.v_forward;
  msg.twist.twist.angular.z = wheel.yaw_rate;
  msg.twist.covariance[0] = wheel.var_v_forward;  // row-major 6x6 over (x y z rx ry rz)
  msg.twist.covariance[35] = wheel.var_yaw_rate;
  impl_->write(topic, msg.header.stamp, msg);
}

void BagWriter::writeOdometry(const std::string& topic, const OdometryOutput& odom, const std::string& frame_id,
                              const std::string& child_frame_id) {
  nav_msgs::Odometry msg;
  msg.header.stamp = toRosTime(odom.t, topic);
  msg.header.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  fill(msg.pose.pose, odom.T_W_B);
  // Our covariance is over [phi; rho]; ROS orders (x y z rx ry rz): swap the blocks.
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      msg.pose.covariance[static_cast<std::size_t>(6 * r + c)] = odom.covariance((r + 3) % 6, (c + 3) % 6);
    }
  }
  // ROS twist is expressed in the child frame (B).
  fill(msg.twist.twist.linear, Vec3(odom.T_W_B.linear().transpose() * odom.v_W));
  fill(msg.twist.twist.angular, odom.omega_B);
  impl_->write(topic, msg.header.stamp, msg);
}

void BagWriter::writePose(const std::string& topic, double t, const Pose& T, const std::string& frame_id) {
  geometry_msgs::PoseStamped msg;
  msg.header.stamp = toRosTime(t, topic);
  msg.header.frame_id = frame_id;
  fill(msg.pose, T);
  impl_->write(topic, msg.header.stamp, msg);
}

void BagWriter::writeStaticTransform(double t, const Pose& T_parent_child, const std::string& parent,
                                     const std::string& child) {
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = toRosTime(t, "/tf_static");
  tf.header.frame_id = parent;
  tf.child_frame_id = child;
  fill(tf.transform.translation, Vec3(T_parent_child.translation()));
  fill(tf.transform.rotation, Quat(T_parent_child.linear()).normalized());
  tf2_msgs::TFMessage msg;
  msg.transforms.push_back(tf);
  // /tf_static is latched, as tf2_ros's static broadcaster publishes it.
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::datatype(msg);
  (*header)["md5sum"] = ros::message_traits::md5sum(msg);
  (*header)["message_definition"] = ros::message_traits::definition(msg);
  (*header)["callerid"] = "/lion";
  (*header)["latching"] = "1";
  impl_->write("/tf_static", tf.header.stamp, msg, header);
}

std::string BagWriter::path() const { return impl_->path; }

void BagWriter::close() {
  if (!impl_->open) return;
  impl_->open = false;
  try {
    impl_->bag.close();
  } catch (const rosbag::BagException& e) {
    throw BagError("bag writer: closing '" + impl_->path + "' failed: " + e.what());
  }
}

}  // namespace lion
