// PointCloud2 field-table helpers: datatype sizes and names, layout description, and the
// consistency check of a field table against the message sizes.
#include <sstream>

#include "lion/io/pointcloud2.h"

namespace lion {

const char* toString(PointTimeUnit u) {
  switch (u) {
    case PointTimeUnit::kNone: return "none";
    case PointTimeUnit::kSecondsRelative: return "seconds relative to stamp";
    case PointTimeUnit::kNanosecondsRelative: return "nanoseconds relative to stamp";
    case PointTimeUnit::kSecondsAbsolute: return "absolute seconds";
    case PointTimeUnit::kNanosecondsAbsolute: return "absolute nanoseconds";
  }
  return "unknown";
}

std::size_t pointFieldSize(std::uint8_t datatype) {
  switch (datatype) {
    case pointfield::kInt8:
    case pointfield::kUint8: return 1;
    case pointfield::kInt16:
    case pointfield::kUint16: return 2;
    case pointfield::kInt32:
    case pointfield::kUint32:
    case pointfield::kFloat32: return 4;
    case pointfield::kFloat64: return 8;
    default: return 0;
  }
}

std::string pointFieldTypeName(std::uint8_t datatype) {
  switch (datatype) {
    case pointfield::kInt8: return "int8";
    case pointfield::kUint8: return "uint8";
    case pointfield::kInt16: return "int16";
    case pointfield::kUint16: return "uint16";
    case pointfield::kInt32: return "int32";
    case pointfield::kUint32: return "uint32";
    case pointfield::kFloat32: return "float32";
    case pointfield::kFloat64: return "float64";
    default: return "invalid(" + std::to_string(datatype) + ")";
  }
}

std::string PointCloudLayout::describe() const {
  std::ostringstream s;
  s << vendor << " layout, time: ";
  switch (time_source) {
    case PointTimeSource::kMeasured: s << "field '" << time_field << "' (" << toString(time_unit) << ")"; break;
    case PointTimeSource::kAzimuth: s << "none in the cloud, derived from azimuth"; break;
    case PointTimeSource::kNone: s << "none (all points at the stamp)"; break;
  }
  s << ", intensity: " << (has_intensity ? "'" + intensity_field + "'" : std::string("no"));
  s << ", ring: " << (has_ring ? "'" + ring_field + "'" : std::string("no"));
  return s.str();
}

void checkCloudConsistency(const RawPointCloud& cloud) {
  const std::uint64_t n_points = static_cast<std::uint64_t>(cloud.width) * cloud.height;
  if (n_points > 0 && cloud.point_step == 0) throw PointCloudError("point_step is 0 for a cloud of " + std::to_string(n_points) + " points");
  for (const CloudField& f : cloud.fields) {
    const std::size_t size = pointFieldSize(f.datatype);
    if (size == 0) {
      throw PointCloudError("field '" + f.name + "' has unknown datatype " + std::to_string(f.datatype));
    }
    if (f.count == 0) throw PointCloudError("field '" + f.name + "' has count 0");
    const std::uint64_t end = static_cast<std::uint64_t>(f.offset) + static_cast<std::uint64_t>(size) * f.count;
    if (end > cloud.point_step) {
      throw PointCloudError("field '" + f.name + "' (offset " + std::to_string(f.offset) + ", " +
                            pointFieldTypeName(f.datatype) + " x" + std::to_string(f.count) + ") ends at byte " +
                            std::to_string(end) + ", beyond point_step " + std::to_string(cloud.point_step));
    }
  }
  const std::uint64_t min_row = static_cast<std::uint64_t>(cloud.width) * cloud.point_step;
  if (cloud.row_step < min_row) {
    throw PointCloudError("row_step " + std::to_string(cloud.row_step) + " is smaller than width * point_step = " +
                          std::to_string(cloud.width) + " * " + std::to_string(cloud.point_step));
  }
  const std::uint64_t expected = static_cast<std::uint64_t>(cloud.row_step) * cloud.height;
  if (expected != cloud.data.size()) {
    throw PointCloudError("data size " + std::to_string(cloud.data.size()) + " bytes != row_step * height = " +
                          std::to_string(cloud.row_step) + " * " + std::to_string(cloud.height) + " = " +
                          std::to_string(expected));
  }
}

}  // namespace lion
