// PointCloud2 decoding: layout detection from the field table and the point loop.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "lion/io/pointcloud2.h"

namespace lion {
namespace {

bool hostIsBigEndian() {
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}

/// Reads element 0 of one field of a point as double, swapping bytes when needed.
class FieldReader {
 public:
  FieldReader() = default;
  FieldReader(const CloudField& f, bool swap) : offset_(f.offset), datatype_(f.datatype), size_(pointFieldSize(f.datatype)), swap_(swap) {}

  double read(const std::uint8_t* point) const {
    std::uint8_t b[8];
    std::memcpy(b, point + offset_, size_);
    if (swap_) std::reverse(b, b + size_);
    switch (datatype_) {
      case pointfield::kInt8: return as<std::int8_t>(b);
      case pointfield::kUint8: return as<std::uint8_t>(b);
      case pointfield::kInt16: return as<std::int16_t>(b);
      case pointfield::kUint16: return as<std::uint16_t>(b);
      case pointfield::kInt32: return as<std::int32_t>(b);
      case pointfield::kUint32: return as<std::uint32_t>(b);
      case pointfield::kFloat32: return as<float>(b);
      case pointfield::kFloat64: return as<double>(b);
      default: return std::nan("");
    }
  }

 private:
  template <class T>
  static double as(const std::uint8_t* b) {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return static_cast<double>(v);
  }
  std::uint32_t offset_ = 0;
  std::uint8_t datatype_ = 0;
  std::size_t size_ = 0;
  bool swap_ = false;
};

/// A coordinate a lidar can measure [m]: finite, at most 10 km, zero or above 1 um.
bool plausibleCoordinate(double v) { return std::isfinite(v) && std::abs(v) <= 1e4 && (v == 0.0 || std::abs(v) >= 1e-6); }

/// Byte-swapped floats read as magnitudes anywhere from 1e-38 to 1e38: a cloud whose float
/// coordinates are mostly implausible in its declared byte order (is_bigendian) and
/// plausible in the other has the wrong flag. Checks up to 64 points spread over the cloud.
void checkByteOrder(const RawPointCloud& cloud, const CloudField& fx, const CloudField& fy, const CloudField& fz,
                    bool swap) {
  const auto is_float = [](const CloudField& f) {
    return f.datatype == pointfield::kFloat32 || f.datatype == pointfield::kFloat64;
  };
  if (!is_float(fx) || !is_float(fy) || !is_float(fz)) return;  // integer coordinates: not told apart
  const std::size_t total = static_cast<std::size_t>(cloud.width) * cloud.height;
  const std::size_t n = std::min<std::size_t>(64, total);
  if (n < 16) return;
  const FieldReader declared[3] = {FieldReader(fx, swap), FieldReader(fy, swap), FieldReader(fz, swap)};
  const FieldReader other[3] = {FieldReader(fx, !swap), FieldReader(fy, !swap), FieldReader(fz, !swap)};
  std::size_t ok_declared = 0, ok_other = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = k * total / n;
    const std::uint8_t* p = cloud.data.data() + (i / cloud.width) * cloud.row_step + (i % cloud.width) * cloud.point_step;
    const auto plausible = [p](const FieldReader* r) {
      return plausibleCoordinate(r[0].read(p)) && plausibleCoordinate(r[1].read(p)) && plausibleCoordinate(r[2].read(p));
    };
    ok_declared += plausible(declared) ? 1 : 0;
    ok_other += plausible(other) ? 1 : 0;
  }
  if (2 * ok_declared < n && 10 * ok_other >= 9 * n) {
    throw PointCloudError(std::string("is_bigendian is ") + (cloud.is_bigendian ? "true" : "false") + " but the points read as " +
                          (cloud.is_bigendian ? "little" : "big") + "-endian data (" + std::to_string(ok_declared) + " of " +
                          std::to_string(n) + " sampled points plausible as declared, " + std::to_string(ok_other) +
                          " the other way): the driver's byte-order flag is wrong");
  }
}

const CloudField* findField(const RawPointCloud& cloud, const std::string& name) {
  for (const CloudField& f : cloud.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

bool isFloat(std::uint8_t dt) { return dt == pointfield::kFloat32 || dt == pointfield::kFloat64; }

/// The table of known per-point time fields, in the order they are tried.
std::optional<PointTimeUnit> knownTimeUnit(const std::string& name, std::uint8_t datatype) {
  if (name == "time" && isFloat(datatype)) return PointTimeUnit::kSecondsRelative;
  if (name == "t" && datatype == pointfield::kUint32) return PointTimeUnit::kNanosecondsRelative;
  if (name == "offset_time" && datatype == pointfield::kUint32) return PointTimeUnit::kNanosecondsRelative;
  if (name == "timestamp" && datatype == pointfield::kFloat64) return PointTimeUnit::kSecondsAbsolute;
  return std::nullopt;
}
const char* const kTimeFieldOrder[] = {"time", "t", "offset_time", "timestamp"};

/// Absolute float64 "timestamp": seconds (Hesai) or nanoseconds (livox_ros_driver2),
/// decided by comparing the first finite value with the header stamp.
PointTimeUnit absoluteUnit(const RawPointCloud& cloud, const CloudField& f) {
  const std::uint64_t n = static_cast<std::uint64_t>(cloud.width) * cloud.height;
  if (n == 0 || cloud.data.empty()) return PointTimeUnit::kSecondsAbsolute;
  const FieldReader reader(f, cloud.is_bigendian != hostIsBigEndian());
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::uint64_t row = i / cloud.width, col = i % cloud.width;
    const double v = reader.read(cloud.data.data() + row * cloud.row_step + col * cloud.point_step);
    if (!std::isfinite(v)) continue;
    constexpr double kTolerance = 3600.0;  // [s]
    if (std::abs(v - cloud.stamp) <= kTolerance) return PointTimeUnit::kSecondsAbsolute;
    if (std::abs(v * 1e-9 - cloud.stamp) <= kTolerance) return PointTimeUnit::kNanosecondsAbsolute;
    spdlog::warn("point time field '{}': first value {} is neither seconds nor nanoseconds near the stamp {:.9f}; "
                 "reading it as absolute seconds",
                 f.name, v, cloud.stamp);
    return PointTimeUnit::kSecondsAbsolute;
  }
  return PointTimeUnit::kSecondsAbsolute;
}

std::string guessVendor(const RawPointCloud& c) {
  auto has = [&](const char* n) { return findField(c, n) != nullptr; };
  if (has("t") && (has("reflectivity") || has("ambient") || has("range"))) return "ouster";
  if (has("offset_time") || (has("tag") && has("line"))) return "livox";
  if (has("timestamp") && has("ring")) {
    // Both put absolute seconds in `timestamp`; rslidar_sdk's XYZIRT has the ring before
    // the timestamp (ring @18, timestamp @24), Hesai's XYZIT after it (timestamp @24, ring @32).
    return findField(c, "ring")->offset < findField(c, "timestamp")->offset ? "robosense" : "hesai";
  }
  if (has("time") && has("ring")) return "velodyne";
  return "generic";
}

}  // namespace

PointCloudLayout detectLayout(const RawPointCloud& cloud, const PointCloudDecodeOptions& options) {
  checkCloudConsistency(cloud);
  for (const char* axis : {"x", "y", "z"}) {
    if (!findField(cloud, axis)) throw PointCloudError(std::string("cloud has no '") + axis + "' field");
  }
  PointCloudLayout layout;
  layout.vendor = guessVendor(cloud);
  if (findField(cloud, "intensity")) {
    layout.has_intensity = true;
    layout.intensity_field = "intensity";
  }
  for (const char* ring : {"ring", "line"}) {
    if (findField(cloud, ring)) {
      layout.has_ring = true;
      layout.ring_field = ring;
      break;
    }
  }

  const CloudField* time = nullptr;
  if (options.time_field == "auto") {
    for (const char* name : kTimeFieldOrder) {
      const CloudField* f = findField(cloud, name);
      if (!f) continue;
      if (knownTimeUnit(f->name, f->datatype)) {
        time = f;
        break;
      }
      spdlog::warn("point time field candidate '{}' has datatype {}, not in the table of known time fields; skipped",
                   f->name, pointFieldTypeName(f->datatype));
    }
  } else if (options.time_field != "none") {
    time = findField(cloud, options.time_field);
    if (!time) throw PointCloudError("configured time field '" + options.time_field + "' is not in the cloud");
  }

  if (time) {
    layout.time_field = time->name;
    layout.time_source = PointTimeSource::kMeasured;
    if (auto unit = knownTimeUnit(time->name, time->datatype)) {
      layout.time_unit = *unit == PointTimeUnit::kSecondsAbsolute ? absoluteUnit(cloud, *time) : *unit;
    } else {
      // Forced field outside the table: floats are seconds, integers nanoseconds, relative.
      layout.time_unit = isFloat(time->datatype) ? PointTimeUnit::kSecondsRelative : PointTimeUnit::kNanosecondsRelative;
      spdlog::warn("point time field '{}' ({}) is forced by the config but not in the table of known time fields: "
                   "reading it as {}",
                   time->name, pointFieldTypeName(time->datatype), toString(layout.time_unit));
    }
    spdlog::info("point cloud: {} (datatype {})", layout.describe(), pointFieldTypeName(time->datatype));
  } else {
    layout.time_source = options.derive_time_from_azimuth ? PointTimeSource::kAzimuth : PointTimeSource::kNone;
    if (layout.time_source == PointTimeSource::kAzimuth) {
      spdlog::warn("point cloud has no per-point time field: deriving times from the azimuth of a {} sweep of {} s "
                   "(first point = stamp)",
                   options.azimuth_clockwise ? "clockwise" : "counter-clockwise", options.sweep_period);
    } else {
      spdlog::info("point cloud has no per-point time field: used as it is, all points at the stamp (no deskew; "
                   "lidar.derive_time_from_azimuth: true derives times from the azimuth of a spinning sweep)");
    }
  }
  return layout;
}

LidarScan decodePointCloud(const RawPointCloud& cloud, const PointCloudLayout& layout,
                           const PointCloudDecodeOptions& options) {
  checkCloudConsistency(cloud);
  const bool swap = cloud.is_bigendian != hostIsBigEndian();
  auto reader = [&](const std::string& name, bool required) -> std::optional<FieldReader> {
    const CloudField* f = findField(cloud, name);
    if (!f) {
      if (required) throw PointCloudError("cloud has no '" + name + "' field (the layout expects it)");
      return std::nullopt;
    }
    return FieldReader(*f, swap);
  };
  const FieldReader rx = *reader("x", true), ry = *reader("y", true), rz = *reader("z", true);
  checkByteOrder(cloud, *findField(cloud, "x"), *findField(cloud, "y"), *findField(cloud, "z"), swap);
  const bool measured = layout.time_source == PointTimeSource::kMeasured;
  const std::optional<FieldReader> rt = measured ? reader(layout.time_field, true) : std::nullopt;
  const std::optional<FieldReader> ri = layout.has_intensity ? reader(layout.intensity_field, true) : std::nullopt;
  const std::optional<FieldReader> rr = layout.has_ring ? reader(layout.ring_field, true) : std::nullopt;

  double time_scale = 1.0, time_offset = 0.0;  // dt = value * scale - offset
  switch (layout.time_unit) {
    case PointTimeUnit::kNone:
    case PointTimeUnit::kSecondsRelative: break;
    case PointTimeUnit::kNanosecondsRelative: time_scale = 1e-9; break;
    case PointTimeUnit::kSecondsAbsolute: time_offset = cloud.stamp; break;
    case PointTimeUnit::kNanosecondsAbsolute: time_scale = 1e-9; time_offset = cloud.stamp; break;
  }
  const double min_r2 = options.min_range * options.min_range;
  const double max_r2 = options.max_range * options.max_range;
  const bool azimuth = layout.time_source == PointTimeSource::kAzimuth;
  constexpr double kTwoPi = 2.0 * M_PI;
  std::optional<double> azimuth0;

  LidarScan scan;
  scan.stamp = cloud.stamp;
  scan.time_source = layout.time_source;
  scan.points.reserve(static_cast<std::size_t>(cloud.width) * cloud.height);
  // Width 0: no points, whatever the height (a height of 4e9 must not cost 4e9 empty rows).
  const std::uint32_t rows = cloud.width == 0 ? 0 : cloud.height;
  for (std::uint32_t row = 0; row < rows; ++row) {
    const std::uint8_t* p = cloud.data.data() + static_cast<std::size_t>(row) * cloud.row_step;
    for (std::uint32_t col = 0; col < cloud.width; ++col, p += cloud.point_step) {
      const double x = rx.read(p), y = ry.read(p), z = rz.read(p);
      double dt = 0.0;
      if (rt) {
        const double v = rt->read(p);
        dt = std::isfinite(v) ? v * time_scale - time_offset : v;
      }
      constexpr double kFloatMax = static_cast<double>(std::numeric_limits<float>::max());
      if (!(std::abs(x) <= kFloatMax && std::abs(y) <= kFloatMax && std::abs(z) <= kFloatMax &&
            std::abs(dt) <= kFloatMax)) {  // NaN, Inf, or beyond float: invalid
        ++scan.dropped_invalid;
        continue;
      }
      if (azimuth) {
        const double a = std::atan2(y, x);
        if (!azimuth0) azimuth0 = a;
        double swept = options.azimuth_clockwise ? *azimuth0 - a : a - *azimuth0;
        swept -= kTwoPi * std::floor(swept / kTwoPi);  // [0, 2 pi)
        dt = swept / kTwoPi * options.sweep_period;
      }
      const double r2 = x * x + y * y + z * z;
      if (r2 < min_r2 || r2 > max_r2) continue;
      LidarPoint pt;
      pt.p_L = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      pt.dt = static_cast<float>(dt);
      if (ri) {
        const double v = ri->read(p);
        pt.intensity = std::abs(v) <= kFloatMax ? static_cast<float>(v) : 0.0f;
      }
      if (rr) {
        const double v = rr->read(p);
        pt.ring = static_cast<std::uint16_t>(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 65535.0));
      }
      scan.points.push_back(pt);
    }
  }
  return scan;
}

}  // namespace lion
