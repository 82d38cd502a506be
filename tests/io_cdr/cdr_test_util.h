#pragma once
// Byte builders for hand-assembled CDR / ROS 1 messages and sample messages of every type.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "lion/io/ros_msgs.h"

namespace lion::cdr_test {

using Bytes = std::vector<std::uint8_t>;

/// Appends an integer's bytes in the given order (explicit, independent of the codec).
inline void putInt(Bytes& b, std::uint64_t v, std::size_t size, bool big_endian = false) {
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t shift = 8 * (big_endian ? size - 1 - i : i);
    b.push_back(static_cast<std::uint8_t>(v >> shift));
  }
}
inline void putU32(Bytes& b, std::uint32_t v, bool be = false) { putInt(b, v, 4, be); }
inline void putF64(Bytes& b, double v, bool be = false) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  putInt(b, bits, 8, be);
}
inline void putF32(Bytes& b, float v, bool be = false) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  putInt(b, bits, 4, be);
}
inline void putZeros(Bytes& b, std::size_t n) { b.insert(b.end(), n, 0); }
inline void putText(Bytes& b, const std::string& s) { b.insert(b.end(), s.begin(), s.end()); }

inline RosHeader sampleHeader(const std::string& frame = "base_link") {
  RosHeader h;
  h.sec = 1700000123;
  h.nanosec = 456789012;
  h.frame_id = frame;
  return h;
}

inline ImuMsg sampleImu() {
  ImuMsg m;
  m.header = sampleHeader("imu_link");
  m.orientation = Quat(0.9, 0.1, -0.2, 0.3).normalized();
  for (int i = 0; i < 9; ++i) {
    m.orientation_covariance[i] = 0.01 * (i + 1);
    m.angular_velocity_covariance[i] = -0.5 * i;
    m.linear_acceleration_covariance[i] = 1e-3 * i * i;
  }
  m.angular_velocity = Vec3(0.01, -0.02, 0.3);
  m.linear_acceleration = Vec3(0.1, 0.2, 9.81);
  return m;
}

inline OdometryMsg sampleOdometry() {
  OdometryMsg m;
  m.header = sampleHeader("odom");
  m.child_frame_id = "base_footprint";
  m.position = Vec3(1.5, -2.25, 0.125);
  m.orientation = Quat(0.7, 0.0, 0.0, 0.7).normalized();
  for (int i = 0; i < 36; ++i) {
    m.pose_covariance[i] = i;
    m.twist_covariance[i] = -i * 0.5;
  }
  m.twist.linear = Vec3(0.5, 0.0, 0.01);
  m.twist.angular = Vec3(0.0, 0.02, -0.1);
  return m;
}

inline PoseStampedMsg samplePoseStamped() {
  PoseStampedMsg m;
  m.header = sampleHeader("map");
  m.position = Vec3(10.0, 20.0, -3.0);
  m.orientation = Quat(0.5, 0.5, 0.5, 0.5);
  return m;
}

inline TwistStampedMsg sampleTwistStamped() {
  TwistStampedMsg m;
  m.header = sampleHeader("base");
  m.twist.linear = Vec3(1, 2, 3);
  m.twist.angular = Vec3(-1, -2, -3);
  return m;
}

inline TwistWithCovarianceStampedMsg sampleTwistWithCovarianceStamped() {
  TwistWithCovarianceStampedMsg m;
  m.header = sampleHeader("wheel");
  m.twist.linear = Vec3(0.3, 0, 0);
  m.twist.angular = Vec3(0, 0, 0.05);
  for (int i = 0; i < 36; ++i) m.covariance[i] = (i % 7 == 0) ? 0.01 : 0.0;
  return m;
}

inline TfMessageMsg sampleTfMessage() {
  TfMessageMsg m;
  for (int i = 0; i < 3; ++i) {
    TransformStampedMsg t;
    t.header = sampleHeader(i == 0 ? "odom" : "b");
    t.header.nanosec += i;
    t.child_frame_id = std::string(static_cast<std::size_t>(i + 1), 'c');  // lengths 1, 2, 3: varied padding
    t.translation = Vec3(i, -i, 0.5 * i);
    t.rotation = Quat(1.0, 0.1 * i, 0.0, 0.0).normalized();
    m.transforms.push_back(t);
  }
  return m;
}

inline LivoxCustomMsg sampleLivox(std::size_t n = 5) {
  LivoxCustomMsg m;
  m.header = sampleHeader("livox_frame");
  m.timebase = 1700000123456789012ull;
  m.point_num = static_cast<std::uint32_t>(n);
  m.lidar_id = 3;
  m.rsvd = {7, 8, 9};
  for (std::size_t i = 0; i < n; ++i) {
    LivoxPoint p;
    p.offset_time = static_cast<std::uint32_t>(i * 20000);  // 20 us apart
    p.x = 1.0f + static_cast<float>(i);
    p.y = -0.5f * static_cast<float>(i);
    p.z = 0.25f;
    p.reflectivity = static_cast<std::uint8_t>(10 * i);
    p.tag = static_cast<std::uint8_t>(i % 4);
    p.line = static_cast<std::uint8_t>(i % 4);
    m.points.push_back(p);
  }
  return m;
}

inline RawPointCloud sampleCloud() {
  RawPointCloud c;
  c.height = 2;
  c.width = 3;
  c.fields = {{"x", 0, pointfield::kFloat32, 1},
              {"y", 4, pointfield::kFloat32, 1},
              {"z", 8, pointfield::kFloat32, 1},
              {"t", 12, pointfield::kUint32, 1}};
  c.point_step = 16;
  c.row_step = 48;
  c.is_bigendian = false;
  c.is_dense = false;
  for (std::size_t i = 0; i < 6; ++i) {
    putF32(c.data, 1.0f + static_cast<float>(i));
    putF32(c.data, 2.0f);
    putF32(c.data, -1.0f);
    putU32(c.data, static_cast<std::uint32_t>(i * 1000));
  }
  return c;
}

}  // namespace lion::cdr_test
