// A Livox CustomMsg as a PointCloud2-like cloud, so the one PointCloud2 decoder reads it.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

// Packed little-endian layout, as livox_ros_driver2 packs its PointCloud2 points:
// x y z intensity float32 at 0 4 8 12, tag uint8 at 16, line uint8 at 17, offset_time
// uint32 [ns] at 18 (detectLayout reads "offset_time" uint32 as ns relative to the stamp).
constexpr std::uint32_t kPointStep = 22;

template <class U>
void putLe(std::uint8_t* p, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void putF32(std::uint8_t* p, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  putLe(p, bits);
}

}  // namespace

RawPointCloud rawCloudFromLivox(const LivoxCustomMsg& msg) {
  if (msg.points.size() > 0xffffffffu / kPointStep) {
    throw PointCloudError("Livox message of " + std::to_string(msg.points.size()) +
                          " points does not fit one PointCloud2 row (row_step is uint32)");
  }
  RawPointCloud c;
  // offset_time counts from timebase; without a timebase the points are taken as
  // relative to the header stamp.
  c.stamp = msg.timebase != 0 ? 1e-9 * static_cast<double>(msg.timebase) : msg.header.stamp();
  c.height = 1;
  c.width = static_cast<std::uint32_t>(msg.points.size());
  c.fields = {{"x", 0, pointfield::kFloat32, 1},         {"y", 4, pointfield::kFloat32, 1},
              {"z", 8, pointfield::kFloat32, 1},         {"intensity", 12, pointfield::kFloat32, 1},
              {"tag", 16, pointfield::kUint8, 1},        {"line", 17, pointfield::kUint8, 1},
              {"offset_time", 18, pointfield::kUint32, 1}};
  c.is_bigendian = false;
  c.point_step = kPointStep;
  c.row_step = kPointStep * c.width;
  c.is_dense = true;
  c.data.resize(static_cast<std::size_t>(c.row_step));
  std::uint8_t* p = c.data.data();
  for (const LivoxPoint& pt : msg.points) {
    putF32(p + 0, pt.x);
    putF32(p + 4, pt.y);
    putF32(p + 8, pt.z);
    putF32(p + 12, static_cast<float>(pt.reflectivity));
    p[16] = pt.tag;
    p[17] = pt.line;
    putLe(p + 18, pt.offset_time);
    p += kPointStep;
  }
  return c;
}

LivoxCustomMsg livoxFromScan(const LidarScan& scan, const RosHeader& header) {
  LivoxCustomMsg m;
  m.header = header;
  m.timebase = static_cast<std::uint64_t>(header.sec) * 1000000000ULL + header.nanosec;
  m.points.reserve(scan.points.size());
  for (const LidarPoint& p : scan.points) {
    LivoxPoint q;
    q.offset_time = static_cast<std::uint32_t>(std::llround(std::max(0.0, static_cast<double>(p.dt)) * 1e9));
    q.x = p.p_L.x();
    q.y = p.p_L.y();
    q.z = p.p_L.z();
    q.reflectivity = static_cast<std::uint8_t>(std::clamp(std::lround(p.intensity), 0L, 255L));
    q.line = static_cast<std::uint8_t>(p.ring);
    m.points.push_back(q);
  }
  m.point_num = static_cast<std::uint32_t>(m.points.size());
  return m;
}

const Ros1TypeInfo& livoxCustomMsgRos1Type() {
  // MD5 as genmsg computes it (equal to the one livox_ros_driver's generated header carries).
  static const Ros1TypeInfo info{
      "livox_ros_driver/CustomMsg", "e4d6829bdfe657cb6c21a746c86b21a6",
      "# Livox publish pointcloud msg format.\n\n"
      "Header header             # ROS standard message header\n"
      "uint64 timebase           # The time of first point\n"
      "uint32 point_num          # Total number of pointclouds\n"
      "uint8  lidar_id           # Lidar device id number\n"
      "uint8[3]  rsvd            # Reserved use\n"
      "CustomPoint[] points      # Pointcloud data\n\n\n"
      "================================================================================\n"
      "MSG: std_msgs/Header\n"
      "# Standard metadata for higher-level stamped data types.\n"
      "uint32 seq\ntime stamp\nstring frame_id\n\n"
      "================================================================================\n"
      "MSG: livox_ros_driver/CustomPoint\n"
      "# Livox costom pointcloud format.\n\n"
      "uint32 offset_time      # offset time relative to the base time\n"
      "float32 x               # X axis, unit:m\n"
      "float32 y               # Y axis, unit:m\n"
      "float32 z               # Z axis, unit:m\n"
      "uint8 reflectivity      # reflectivity, 0~255\n"
      "uint8 tag               # livox tag\n"
      "uint8 line              # laser number in lidar\n"};
  return info;
}

}  // namespace lion
