// encodeVelodyne(): a LidarScan in the Velodyne driver's PointCloud2 layout
// (velodyne_pointcloud PointcloudXYZIRT: x y z intensity float32, ring uint16, time float32,
// packed without padding, point_step 22 bytes). A scan without per-point times
// (time_source kNone: e.g. a motion-compensated cloud) is written without the time field
// (point_step 18 bytes).
#include <cmath>
#include <cstring>

#include "lion/io/pointcloud2.h"

namespace lion {
namespace {

template <class T>
void put(std::uint8_t* dst, T value) {
  std::memcpy(dst, &value, sizeof(T));
}

}  // namespace

RawPointCloud encodeVelodyne(const LidarScan& scan) {
  RawPointCloud cloud;
  cloud.stamp = scan.stamp;
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(scan.points.size());
  const bool with_time = scan.time_source != PointTimeSource::kNone;
  cloud.fields = {{"x", 0, pointfield::kFloat32, 1},         {"y", 4, pointfield::kFloat32, 1},
                  {"z", 8, pointfield::kFloat32, 1},         {"intensity", 12, pointfield::kFloat32, 1},
                  {"ring", 16, pointfield::kUint16, 1}};
  if (with_time) cloud.fields.push_back({"time", 18, pointfield::kFloat32, 1});
  const std::uint16_t probe = 1;
  std::uint8_t first_byte = 0;
  std::memcpy(&first_byte, &probe, 1);
  cloud.is_bigendian = first_byte == 0;  // the data below is written in host byte order
  cloud.point_step = with_time ? 22 : 18;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(static_cast<std::size_t>(cloud.row_step) * cloud.height);
  cloud.is_dense = true;
  std::uint8_t* dst = cloud.data.data();
  for (const LidarPoint& p : scan.points) {
    if (!p.p_L.allFinite()) cloud.is_dense = false;
    put(dst + 0, p.p_L.x());
    put(dst + 4, p.p_L.y());
    put(dst + 8, p.p_L.z());
    put(dst + 12, p.intensity);
    put(dst + 16, p.ring);
    if (with_time) put(dst + 18, p.dt);
    dst += cloud.point_step;
  }
  return cloud;
}

}  // namespace lion
