// A Livox CustomMsg as a PointCloud2-like cloud, so the one PointCloud2 decoder reads it.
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

}  // namespace lion
