#pragma once
/// sensor_msgs/PointCloud2 decoding from the message's field table, whatever the layout:
/// Velodyne (time float32 s relative), Ouster (t uint32 ns relative), Hesai and Robosense (timestamp
/// float64 absolute s), Livox (timestamp / offset_time), and clouds with no per-point time.
/// Handles point_step padding, organized clouds, is_dense=false and big-endian data.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lion/core/types.h"

namespace lion {

class PointCloudError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Unit and reference of a per-point time field.
enum class PointTimeUnit : std::uint8_t { kNone, kSecondsRelative, kNanosecondsRelative, kSecondsAbsolute, kNanosecondsAbsolute };
const char* toString(PointTimeUnit u);

/// sensor_msgs/PointField datatypes.
namespace pointfield {
constexpr std::uint8_t kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5, kUint32 = 6, kFloat32 = 7,
                       kFloat64 = 8;
}  // namespace pointfield
/// Size in bytes of one element of a PointField datatype; 0 for an unknown datatype.
std::size_t pointFieldSize(std::uint8_t datatype);
/// "float32", "uint16", ...; "invalid(N)" for an unknown datatype.
std::string pointFieldTypeName(std::uint8_t datatype);

/// One entry of the PointCloud2 field table (PointField datatypes 1..8).
struct CloudField {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 1;
};

/// What the decoder found in a cloud's field table: which field feeds which value.
struct PointCloudLayout {
  std::string vendor;            ///< "velodyne", "ouster", "hesai", "robosense", "livox", "generic"
  std::string time_field;        ///< "" when the cloud has no per-point time
  PointTimeUnit time_unit = PointTimeUnit::kNone;
  bool has_intensity = false;
  bool has_ring = false;
  std::string intensity_field;   ///< "intensity" (or "" when absent)
  std::string ring_field;        ///< "ring", or "line" for Livox (or "" when absent)
  /// Where the decoded per-point times come from: kMeasured (time_field), kAzimuth
  /// (no time field, derive_time_from_azimuth) or kNone (all dt = 0).
  PointTimeSource time_source = PointTimeSource::kNone;
  std::string describe() const;  ///< one line, for logs and `lion info`
};

struct PointCloudDecodeOptions {
  std::string time_field = "auto";  ///< "auto" or a field name; "none" ignores time fields
  double min_range = 0.0;           ///< [m], points closer are dropped (0 = keep)
  double max_range = 1e9;           ///< [m]
  bool derive_time_from_azimuth = false;
  double sweep_period = 0.1;        ///< for azimuth-derived times [s]
  /// Spin direction for azimuth-derived times, seen from above (+z): Velodyne spins
  /// clockwise. The first point of the cloud is taken as the start of the sweep (dt = 0).
  bool azimuth_clockwise = true;
};

/// A PointCloud2 message in a ROS-free form (what a bag or node hands the decoder).
struct RawPointCloud {
  double stamp = 0.0;               ///< header stamp [s]
  std::uint32_t height = 1, width = 0;
  std::vector<CloudField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0, row_step = 0;
  std::vector<std::uint8_t> data;
  bool is_dense = true;
};

/// Chooses the layout from the field table (throws PointCloudError when x/y/z are missing
/// or a chosen time field does not exist). The time field comes from a fixed table of
/// known (name, datatype) pairs, tried in this order:
///   time float32/float64 -> s relative (Velodyne)     t uint32 -> ns relative (Ouster)
///   offset_time uint32   -> ns relative (Livox)       timestamp float64 -> absolute (Hesai, Robosense,
///   Livox): seconds, or nanoseconds when the values are ~1e9 x the header stamp.
/// options.time_field forces a field ("none": ignore time fields). The choice is logged
/// (info; a warning when times will be derived from azimuth or are absent): call this once
/// per topic (and again only when the field table changes) and reuse the layout.
PointCloudLayout detectLayout(const RawPointCloud& cloud, const PointCloudDecodeOptions& options);

/// Decodes into a LidarScan (dt relative to the stamp). Throws PointCloudError when the
/// field table is inconsistent with the data size. NaN/Inf points are dropped and counted.
LidarScan decodePointCloud(const RawPointCloud& cloud, const PointCloudLayout& layout,
                           const PointCloudDecodeOptions& options);

/// Encodes a scan in the Velodyne driver layout (x y z intensity float32, ring uint16,
/// time float32 seconds relative to the stamp). A scan whose time_source is kNone (no
/// per-point time, e.g. motion-compensated) is encoded without the time field.
RawPointCloud encodeVelodyne(const LidarScan& scan);

/// Checks that the field table is consistent with the sizes (datatypes known, every field
/// inside point_step, row_step >= width * point_step, data size == row_step * height).
/// Throws PointCloudError naming the problem.
void checkCloudConsistency(const RawPointCloud& cloud);

}  // namespace lion
