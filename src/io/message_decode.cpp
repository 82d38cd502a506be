// Typed decoding of recorded messages, ROS 1 or CDR (see message_decode.h).
#include "message_decode.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstring>

#include "bag_common.h"

namespace lion::detail {
namespace {

double recordSeconds(std::int64_t ns) { return nsToSeconds(ns); }

double stampOr(const RosHeader& h, std::int64_t record_ns) { return h.zero() ? recordSeconds(record_ns) : h.stamp(); }

WheelSample wheelFromTwist(const TwistMsg& tw, const double* cov36, double t, double speed_noise, double yaw_noise) {
  WheelSample w;
  w.t = t;
  w.v_forward = tw.linear.x();
  w.yaw_rate = tw.angular.z();
  const double var_v = cov36 ? cov36[0] : 0.0, var_w = cov36 ? cov36[35] : 0.0;
  w.var_v_forward = var_v > 0.0 ? var_v : speed_noise * speed_noise;
  w.var_yaw_rate = var_w > 0.0 ? var_w : yaw_noise * yaw_noise;
  return w;
}

}  // namespace

MsgKind msgKindOf(const std::string& type) {
  const std::string t = canonicalTypeName(type);
  if (t == "sensor_msgs/Imu") return MsgKind::kImu;
  if (t == "sensor_msgs/PointCloud2") return MsgKind::kPointCloud2;
  if (t == "livox_ros_driver/CustomMsg" || t == "livox_ros_driver2/CustomMsg") return MsgKind::kLivoxCustom;
  if (t == "nav_msgs/Odometry") return MsgKind::kOdometry;
  if (t == "geometry_msgs/TwistStamped") return MsgKind::kTwistStamped;
  if (t == "geometry_msgs/TwistWithCovarianceStamped") return MsgKind::kTwistWithCovarianceStamped;
  if (t == "geometry_msgs/PoseStamped") return MsgKind::kPoseStamped;
  if (t == "tf2_msgs/TFMessage") return MsgKind::kTfMessage;
  return MsgKind::kOther;
}

bool isCdr(const RecordingTopic& topic) { return topic.encoding == "cdr"; }

std::string encodingProblem(const RecordingTopic& topic) {
  if (topic.encoding == "ros1" || topic.encoding == "cdr") return "";
  return "topic " + topic.name + " (" + topic.type + ") is serialized as '" + topic.encoding +
         "'; LION decodes 'ros1' and 'cdr' only";
}

bool headerStamp(const RecordingTopic& topic, const std::vector<std::uint8_t>& data, double& stamp) {
  if (isCdr(topic)) {
    try {
      stamp = decodeHeaderCdr(data).stamp();
      return true;
    } catch (const std::exception&) {
      return false;
    }
  }
  if (data.size() < 12) return false;  // ROS 1: seq, sec, nsec
  std::uint32_t sec = 0, nsec = 0;
  std::memcpy(&sec, data.data() + 4, 4);
  std::memcpy(&nsec, data.data() + 8, 4);
  stamp = static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
  return true;
}

ImuSample decodeImu(const RecordingTopic& topic, const std::vector<std::uint8_t>& data, std::int64_t record_ns) {
  ImuSample s;
  if (isCdr(topic)) {
    const ImuMsg m = decodeImuCdr(data);
    s.t = stampOr(m.header, record_ns);
    s.acc_B = m.linear_acceleration;
    s.omega_B = m.angular_velocity;
    return s;
  }
  const auto msg = deserializeMessage<sensor_msgs::Imu>(data);
  return imuFromMsg(msg, stampSeconds(msg.header.stamp, ros::Time().fromNSec(static_cast<std::uint64_t>(record_ns))));
}

WheelSample decodeWheel(const RecordingTopic& topic, MsgKind kind, const std::vector<std::uint8_t>& data,
                        std::int64_t record_ns, double speed_noise, double yaw_rate_noise) {
  const ros::Time record = ros::Time().fromNSec(static_cast<std::uint64_t>(record_ns));
  if (isCdr(topic)) {
    switch (kind) {
      case MsgKind::kOdometry: {
        const OdometryMsg m = decodeOdometryCdr(data);
        return wheelFromTwist(m.twist, m.twist_covariance.data(), stampOr(m.header, record_ns), speed_noise,
                              yaw_rate_noise);
      }
      case MsgKind::kTwistStamped: {
        const TwistStampedMsg m = decodeTwistStampedCdr(data);
        return wheelFromTwist(m.twist, nullptr, stampOr(m.header, record_ns), speed_noise, yaw_rate_noise);
      }
      case MsgKind::kTwistWithCovarianceStamped: {
        const TwistWithCovarianceStampedMsg m = decodeTwistWithCovarianceStampedCdr(data);
        return wheelFromTwist(m.twist, m.covariance.data(), stampOr(m.header, record_ns), speed_noise,
                              yaw_rate_noise);
      }
      default: break;
    }
    throw std::runtime_error("topic " + topic.name + ": " + topic.type + " is not a wheel twist type");
  }
  switch (kind) {
    case MsgKind::kOdometry: {
      const auto msg = deserializeMessage<nav_msgs::Odometry>(data);
      return wheelFromMsg(msg, stampSeconds(msg.header.stamp, record), speed_noise, yaw_rate_noise);
    }
    case MsgKind::kTwistStamped: {
      const auto msg = deserializeMessage<geometry_msgs::TwistStamped>(data);
      TwistMsg tw;
      tw.linear = Vec3(msg.twist.linear.x, msg.twist.linear.y, msg.twist.linear.z);
      tw.angular = Vec3(msg.twist.angular.x, msg.twist.angular.y, msg.twist.angular.z);
      return wheelFromTwist(tw, nullptr, stampSeconds(msg.header.stamp, record), speed_noise, yaw_rate_noise);
    }
    case MsgKind::kTwistWithCovarianceStamped: {
      const auto msg = deserializeMessage<geometry_msgs::TwistWithCovarianceStamped>(data);
      TwistMsg tw;
      tw.linear = Vec3(msg.twist.twist.linear.x, msg.twist.twist.linear.y, msg.twist.twist.linear.z);
      tw.angular = Vec3(msg.twist.twist.angular.x, msg.twist.twist.angular.y, msg.twist.twist.angular.z);
      return wheelFromTwist(tw, msg.twist.covariance.data(), stampSeconds(msg.header.stamp, record), speed_noise,
                            yaw_rate_noise);
    }
    default: break;
  }
  throw std::runtime_error("topic " + topic.name + ": " + topic.type + " is not a wheel twist type");
}

RawPointCloud decodeCloud(const RecordingTopic& topic, MsgKind kind, std::vector<std::uint8_t>& data,
                          std::int64_t record_ns, RosHeader* header) {
  const ros::Time record = ros::Time().fromNSec(static_cast<std::uint64_t>(record_ns));
  if (kind == MsgKind::kLivoxCustom) {
    LivoxCustomMsg m = isCdr(topic) ? decodeLivoxCustomMsgCdr(data) : decodeLivoxCustomMsgRos1(data);
    if (header) *header = m.header;
    if (m.timebase == 0 && m.header.zero()) {
      m.header.sec = static_cast<std::int32_t>(record.sec);
      m.header.nanosec = record.nsec;
    }
    return rawCloudFromLivox(m);
  }
  if (isCdr(topic)) {
    RosHeader h;
    RawPointCloud raw = decodePointCloud2Cdr(data, &h);
    raw.stamp = stampOr(h, record_ns);
    if (header) *header = std::move(h);
    return raw;
  }
  sensor_msgs::PointCloud2 msg;
  try {
    checkSerializedPointCloud2(data);
    msg = deserializeMessage<sensor_msgs::PointCloud2>(data);
  } catch (const std::runtime_error& e) {  // a length prefix past the end, an overrun
    throw PointCloudError(e.what());
  }
  std::vector<std::uint8_t>().swap(data);
  const double stamp = stampOrRecordTime(msg.header.stamp, record);
  if (header) {
    header->sec = static_cast<std::int32_t>(msg.header.stamp.sec);
    header->nanosec = msg.header.stamp.nsec;
    header->frame_id = msg.header.frame_id;
  }
  RawPointCloud raw = toRawPointCloud(std::move(msg));
  raw.stamp = stamp;
  return raw;
}

TfMessageMsg decodeTf(const RecordingTopic& topic, const std::vector<std::uint8_t>& data) {
  if (isCdr(topic)) return decodeTfMessageCdr(data);
  const auto msg = deserializeMessage<tf2_msgs::TFMessage>(data);
  TfMessageMsg out;
  for (const auto& t : msg.transforms) {
    TransformStampedMsg x;
    x.header.sec = static_cast<std::int32_t>(t.header.stamp.sec);
    x.header.nanosec = t.header.stamp.nsec;
    x.header.frame_id = t.header.frame_id;
    x.child_frame_id = t.child_frame_id;
    x.translation = Vec3(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
    x.rotation = Quat(t.transform.rotation.w, t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z);
    out.transforms.push_back(std::move(x));
  }
  return out;
}

std::string headerFrame(const RecordingTopic& topic, MsgKind kind, const std::vector<std::uint8_t>& data) {
  if (kind == MsgKind::kTfMessage || kind == MsgKind::kOther) return "";
  try {
    if (isCdr(topic)) return decodeHeaderCdr(data).frame_id;
    if (data.size() < 16) return "";
    std::uint32_t len = 0;
    std::memcpy(&len, data.data() + 12, 4);
    if (len > data.size() - 16) return "";
    return std::string(reinterpret_cast<const char*>(data.data()) + 16, len);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace lion::detail
