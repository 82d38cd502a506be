// PointCloud2 decoding: each vendor layout built byte by byte in the test, every PointField
// datatype, padding, organized clouds, NaN, big-endian data, azimuth-derived times, range
// crop, and inconsistent field tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

#include "io_test_util.h"
#include "lion/config/lion_config.h"
#include "lion/io/bag_reader.h"
#include "lion/io/pointcloud2.h"

namespace lion {
namespace {

using Values = std::map<std::string, double>;

/// Writes one value of a PointField datatype, in little- or big-endian byte order.
void putValue(std::uint8_t* dst, std::uint8_t datatype, double v, bool big_endian) {
  std::uint8_t b[8];
  const std::size_t n = pointFieldSize(datatype);
  switch (datatype) {
    case pointfield::kInt8: { auto x = static_cast<std::int8_t>(v); std::memcpy(b, &x, 1); break; }
    case pointfield::kUint8: { auto x = static_cast<std::uint8_t>(v); std::memcpy(b, &x, 1); break; }
    case pointfield::kInt16: { auto x = static_cast<std::int16_t>(v); std::memcpy(b, &x, 2); break; }
    case pointfield::kUint16: { auto x = static_cast<std::uint16_t>(v); std::memcpy(b, &x, 2); break; }
    case pointfield::kInt32: { auto x = static_cast<std::int32_t>(v); std::memcpy(b, &x, 4); break; }
    case pointfield::kUint32: { auto x = static_cast<std::uint32_t>(v); std::memcpy(b, &x, 4); break; }
    case pointfield::kFloat32: { auto x = static_cast<float>(v); std::memcpy(b, &x, 4); break; }
    case pointfield::kFloat64: std::memcpy(b, &v, 8); break;
    default: FAIL() << "bad datatype";
  }
  if (big_endian) std::reverse(b, b + n);  // the test machine is little-endian (checked below)
  std::memcpy(dst, b, n);
}

/// A cloud with the given field table; points are row-major, each row padded by row_pad bytes.
RawPointCloud build(const std::vector<CloudField>& fields, std::uint32_t point_step, const std::vector<Values>& pts,
                    std::uint32_t height = 1, bool big_endian = false, std::uint32_t row_pad = 0, double stamp = 100.0) {
  RawPointCloud c;
  c.stamp = stamp;
  c.fields = fields;
  c.point_step = point_step;
  c.height = height;
  c.width = static_cast<std::uint32_t>(pts.size()) / height;
  c.row_step = c.width * point_step + row_pad;
  c.is_bigendian = big_endian;
  c.data.assign(static_cast<std::size_t>(c.row_step) * height, 0xAB);  // padding bytes are garbage
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::uint8_t* p = c.data.data() + (i / c.width) * c.row_step + (i % c.width) * point_step;
    for (const CloudField& f : fields) {
      auto it = pts[i].find(f.name);
      putValue(p + f.offset, f.datatype, it == pts[i].end() ? 0.0 : it->second, big_endian);
    }
    for (const auto& [k, v] : pts[i]) {
      if (std::isnan(v)) c.is_dense = false;
    }
  }
  return c;
}

Values xyz(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

TEST(PointCloud2, TestMachineIsLittleEndian) {
  const std::uint16_t one = 1;
  std::uint8_t b = 0;
  std::memcpy(&b, &one, 1);
  ASSERT_EQ(b, 1) << "the big-endian tests below assume a little-endian host";
}

TEST(PointCloud2, VelodyneRoundTripThroughEncoder) {
  const LidarScan in = test::makeScan(12.5, 20);
  const RawPointCloud c = encodeVelodyne(in);
  EXPECT_EQ(c.point_step, 22u);
  const PointCloudDecodeOptions opt;
  const PointCloudLayout layout = detectLayout(c, opt);
  EXPECT_EQ(layout.vendor, "velodyne");
  EXPECT_EQ(layout.time_field, "time");
  EXPECT_EQ(layout.time_unit, PointTimeUnit::kSecondsRelative);
  EXPECT_EQ(layout.time_source, PointTimeSource::kMeasured);
  EXPECT_TRUE(layout.has_intensity);
  EXPECT_TRUE(layout.has_ring);
  const LidarScan out = decodePointCloud(c, layout, opt);
  EXPECT_EQ(out.stamp, 12.5);
  EXPECT_EQ(out.time_source, PointTimeSource::kMeasured);
  ASSERT_EQ(out.points.size(), in.points.size());
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    EXPECT_EQ(out.points[i].p_L, in.points[i].p_L);
    EXPECT_EQ(out.points[i].dt, in.points[i].dt);
    EXPECT_EQ(out.points[i].intensity, in.points[i].intensity);
    EXPECT_EQ(out.points[i].ring, in.points[i].ring);
  }
}

// Ouster (ouster_ros PointOS): x y z + 4 pad, intensity f32 @16, t u32 ns @20, reflectivity
// u16 @24, ring u16 @26, ambient u16 @28, range u32 @32, point_step 48; organized 4 x 8.
TEST(PointCloud2, OusterOrganizedNanosecondsRelative) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1},  {"y", 4, 7, 1},  {"z", 8, 7, 1},   {"intensity", 16, 7, 1},
                                     {"t", 20, 6, 1}, {"reflectivity", 24, 4, 1}, {"ring", 26, 4, 1},
                                     {"ambient", 28, 4, 1}, {"range", 32, 6, 1}};
  std::vector<Values> pts;
  for (int ring = 0; ring < 4; ++ring) {
    for (int col = 0; col < 8; ++col) {
      Values v = xyz(2.0 + col, 0.5 * ring, 1.0);
      v["t"] = col * 12500000.0;  // 12.5 ms per column
      v["ring"] = ring;
      v["intensity"] = 100 + col;
      pts.push_back(v);
    }
  }
  const RawPointCloud c = build(f, 48, pts, 4, false, 16);
  PointCloudDecodeOptions opt;
  const PointCloudLayout layout = detectLayout(c, opt);
  EXPECT_EQ(layout.vendor, "ouster");
  EXPECT_EQ(layout.time_field, "t");
  EXPECT_EQ(layout.time_unit, PointTimeUnit::kNanosecondsRelative);
  const LidarScan s = decodePointCloud(c, layout, opt);
  ASSERT_EQ(s.points.size(), 32u);
  const LidarPoint& p = s.points[2 * 8 + 5];  // ring 2, column 5
  EXPECT_EQ(p.p_L.x(), 7.0f);
  EXPECT_EQ(p.p_L.y(), 1.0f);
  EXPECT_FLOAT_EQ(p.dt, 0.0625f);
  EXPECT_EQ(p.ring, 2);
  EXPECT_EQ(p.intensity, 105.0f);
}

// Hesai (PandarXT): x y z + pad, intensity f32 @16, timestamp f64 absolute s @24, ring u16 @32.
TEST(PointCloud2, HesaiAbsoluteSeconds) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 16, 7, 1},
                                     {"timestamp", 24, 8, 1}, {"ring", 32, 4, 1}};
  const double stamp = 1700000000.25;
  std::vector<Values> pts;
  for (int i = 0; i < 10; ++i) {
    Values v = xyz(1.0 + i, 2.0, 3.0);
    v["timestamp"] = stamp + 0.01 * i;
    v["ring"] = 31 - i;
    pts.push_back(v);
  }
  const RawPointCloud c = build(f, 48, pts, 1, false, 0, stamp);
  const PointCloudDecodeOptions opt;
  const PointCloudLayout layout = detectLayout(c, opt);
  EXPECT_EQ(layout.vendor, "hesai");
  EXPECT_EQ(layout.time_unit, PointTimeUnit::kSecondsAbsolute);
  const LidarScan s = decodePointCloud(c, layout, opt);
  ASSERT_EQ(s.points.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(s.points[i].dt, 0.01 * i, 1e-6);  // float64 at 1.7e9 s: ~0.2 us
  EXPECT_EQ(s.points[9].ring, 22);
}

// Robosense (rslidar_sdk XYZIRT): x y z f32 + pad, intensity u8 @16, ring u16 @18, timestamp
// f64 absolute s @24; point_step 32.
TEST(PointCloud2, RobosenseAbsoluteSeconds) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1},         {"y", 4, 7, 1},        {"z", 8, 7, 1},
                                     {"intensity", 16, 2, 1}, {"ring", 18, 4, 1}, {"timestamp", 24, 8, 1}};
  const double stamp = 1690000000.5;
  std::vector<Values> pts;
  for (int i = 0; i < 12; ++i) {
    Values v = xyz(2.0, -1.0 - i, 0.5);
    v["intensity"] = 10 * i;
    v["ring"] = i % 16;
    v["timestamp"] = stamp + 0.1 * i / 12.0;
    pts.push_back(v);
  }
  const RawPointCloud c = build(f, 32, pts, 1, false, 0, stamp);
  const PointCloudDecodeOptions opt;
  const PointCloudLayout layout = detectLayout(c, opt);
  EXPECT_EQ(layout.vendor, "robosense");
  EXPECT_EQ(layout.time_field, "timestamp");
  EXPECT_EQ(layout.time_unit, PointTimeUnit::kSecondsAbsolute);
  const LidarScan s = decodePointCloud(c, layout, opt);
  ASSERT_EQ(s.points.size(), 12u);
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(s.points[i].dt, 0.1 * i / 12.0, 1e-6);
    EXPECT_EQ(s.points[i].ring, i % 16);
    EXPECT_EQ(s.points[i].intensity, 10.0f * i);
    EXPECT_EQ(s.points[i].p_L.y(), -1.0f - i);
  }
}

// Livox (livox_ros_driver2 PointCloud2): x y z intensity f32, tag u8 @16, line u8 @17,
// timestamp f64 absolute ns @18; point_step 26.
TEST(PointCloud2, LivoxAbsoluteNanoseconds) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1},
                                     {"tag", 16, 2, 1}, {"line", 17, 2, 1}, {"timestamp", 18, 8, 1}};
  const double stamp = 1650000000.5;
  std::vector<Values> pts;
  for (int i = 0; i < 6; ++i) {
    Values v = xyz(5.0, -1.0 * i, 0.5);
    v["timestamp"] = (stamp + 0.02 * i) * 1e9;
    v["line"] = i % 4;
    pts.push_back(v);
  }
  const RawPointCloud c = build(f, 26, pts, 1, false, 0, stamp);
  const PointCloudDecodeOptions opt;
  const PointCloudLayout layout = detectLayout(c, opt);
  EXPECT_EQ(layout.vendor, "livox");
  EXPECT_EQ(layout.time_field, "timestamp");
  EXPECT_EQ(layout.time_unit, PointTimeUnit::kNanosecondsAbsolute);
  EXPECT_EQ(layout.ring_field, "line");
  const LidarScan s = decodePointCloud(c, layout, opt);
  ASSERT_EQ(s.points.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(s.points[i].dt, 0.02 * i, 1e-6);
  EXPECT_EQ(s.points[5].ring, 1);
}

// Livox custom-to-PointCloud2 style: offset_time u32 ns relative @20 after reflectivity/tag/line.
TEST(PointCloud2, LivoxOffsetTimeNanosecondsRelative) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"reflectivity", 12, 2, 1},
                                     {"tag", 13, 2, 1}, {"line", 14, 2, 1}, {"offset_time", 16, 6, 1}};
  std::vector<Values> pts;
  for (int i = 0; i < 5; ++i) {
    Values v = xyz(1.0, 1.0, 1.0 + i);
    v["offset_time"] = 1000000.0 * i;  // 1 ms steps
    pts.push_back(v);
  }
  const RawPointCloud c = build(f, 20, pts);
  const PointCloudDecodeOptions opt;
  const PointCloudLayout layout = detectLayout(c, opt);
  EXPECT_EQ(layout.vendor, "livox");
  EXPECT_EQ(layout.time_unit, PointTimeUnit::kNanosecondsRelative);
  EXPECT_FALSE(layout.has_intensity);
  const LidarScan s = decodePointCloud(c, layout, opt);
  ASSERT_EQ(s.points.size(), 5u);
  EXPECT_FLOAT_EQ(s.points[4].dt, 0.004f);
}

TEST(PointCloud2, NoTimeFieldNoneOrAzimuth) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  // Points on a circle, clockwise from azimuth +90 deg in 8 steps of 45 deg.
  std::vector<Values> pts;
  for (int i = 0; i < 8; ++i) {
    const double a = M_PI / 2 - i * M_PI / 4;
    pts.push_back(xyz(10.0 * std::cos(a), 10.0 * std::sin(a), 0.0));
  }
  const RawPointCloud c = build(f, 12, pts);
  PointCloudDecodeOptions opt;
  // The default (a cloud without times is taken as already motion-compensated), and the
  // config's default reaches the decoder.
  EXPECT_FALSE(opt.derive_time_from_azimuth);
  EXPECT_FALSE(LionConfig{}.lidar.derive_time_from_azimuth);
  EXPECT_FALSE(bagReaderOptionsFromConfig(LionConfig{}).cloud.derive_time_from_azimuth);
  PointCloudLayout layout = detectLayout(c, opt);
  EXPECT_EQ(layout.time_source, PointTimeSource::kNone);
  EXPECT_EQ(layout.time_field, "");
  LidarScan s = decodePointCloud(c, layout, opt);
  EXPECT_EQ(s.time_source, PointTimeSource::kNone);
  for (const auto& p : s.points) EXPECT_EQ(p.dt, 0.0f);

  opt.derive_time_from_azimuth = true;
  opt.sweep_period = 0.1;
  layout = detectLayout(c, opt);
  EXPECT_EQ(layout.time_source, PointTimeSource::kAzimuth);
  s = decodePointCloud(c, layout, opt);
  EXPECT_EQ(s.time_source, PointTimeSource::kAzimuth);
  ASSERT_EQ(s.points.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(s.points[i].dt, 0.1 * i / 8.0, 1e-6) << i;

  opt.azimuth_clockwise = false;  // the same points seen as a counter-clockwise sweep
  s = decodePointCloud(c, layout, opt);
  for (int i = 1; i < 8; ++i) EXPECT_NEAR(s.points[i].dt, 0.1 * (8 - i) / 8.0, 1e-6) << i;
}

TEST(PointCloud2, ForcedTimeField) {
  const RawPointCloud c = encodeVelodyne(test::makeScan(1.0, 4));
  PointCloudDecodeOptions opt;
  opt.time_field = "none";
  opt.derive_time_from_azimuth = false;
  EXPECT_EQ(detectLayout(c, opt).time_source, PointTimeSource::kNone);
  opt.time_field = "time";
  EXPECT_EQ(detectLayout(c, opt).time_field, "time");
  opt.time_field = "offset_time";
  EXPECT_THROW(detectLayout(c, opt), PointCloudError);
  // A forced field outside the table (an integer): read as ns relative, with a warning.
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"t", 12, 8, 1}};
  Values v = xyz(1, 2, 3);
  v["t"] = 0.05;
  const RawPointCloud c2 = build(f, 20, {v});
  opt.time_field = "auto";
  opt.derive_time_from_azimuth = true;
  EXPECT_EQ(detectLayout(c2, opt).time_source, PointTimeSource::kAzimuth);  // float64 't' is not in the table
  opt.time_field = "t";
  const PointCloudLayout l2 = detectLayout(c2, opt);
  EXPECT_EQ(l2.time_unit, PointTimeUnit::kSecondsRelative);
  EXPECT_FLOAT_EQ(decodePointCloud(c2, l2, opt).points.at(0).dt, 0.05f);
}

TEST(PointCloud2, EveryDatatypeBothByteOrders) {
  struct Case {
    std::uint8_t type;
    double value;
  };
  const std::vector<Case> cases = {{pointfield::kInt8, -100},        {pointfield::kUint8, 250},
                                   {pointfield::kInt16, -30000},     {pointfield::kUint16, 65000},
                                   {pointfield::kInt32, -2000000000}, {pointfield::kUint32, 4000000000.0},
                                   {pointfield::kFloat32, -1.5},     {pointfield::kFloat64, 1e300}};
  for (const Case& k : cases) {
    for (bool big : {false, true}) {
      // x of the tested type at an odd offset (unaligned), y z float32, ring of the same type.
      const std::vector<CloudField> f = {{"y", 0, 7, 1}, {"z", 4, 7, 1}, {"x", 9, k.type, 1}, {"intensity", 17, k.type, 1}};
      Values v = xyz(k.value, 0.25, -0.75);
      v["intensity"] = k.value;
      const RawPointCloud c = build(f, 27, {v, v}, 1, big);
      PointCloudDecodeOptions opt;
      opt.max_range = 1e301;
      const LidarScan s = decodePointCloud(c, detectLayout(c, opt), opt);
      if (k.type == pointfield::kFloat64) {  // 1e300 does not fit the float of a LidarPoint: invalid
        EXPECT_EQ(s.points.size(), 0u);
        EXPECT_EQ(s.dropped_invalid, 2u);
        continue;
      }
      ASSERT_EQ(s.points.size(), 2u) << pointFieldTypeName(k.type) << " big=" << big;
      EXPECT_EQ(s.points[0].p_L.x(), static_cast<float>(k.value)) << pointFieldTypeName(k.type) << " big=" << big;
      EXPECT_EQ(s.points[1].intensity, static_cast<float>(k.value));
      EXPECT_EQ(s.points[0].p_L.y(), 0.25f);
      EXPECT_EQ(s.points[0].p_L.z(), -0.75f);
    }
  }
}

TEST(PointCloud2, BigEndianVelodyneMatchesLittleEndian) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1},
                                     {"ring", 16, 4, 1}, {"time", 18, 7, 1}};
  std::vector<Values> pts;
  for (int i = 0; i < 12; ++i) {
    Values v = xyz(0.5 * i + 1, -0.25 * i, 0.125 * i);
    v["intensity"] = i * 3;
    v["ring"] = 300 + i;
    v["time"] = 0.001 * i;
    pts.push_back(v);
  }
  const PointCloudDecodeOptions opt;
  const RawPointCloud le = build(f, 22, pts, 1, false), be = build(f, 22, pts, 1, true);
  EXPECT_NE(le.data, be.data);
  const LidarScan a = decodePointCloud(le, detectLayout(le, opt), opt);
  const LidarScan b = decodePointCloud(be, detectLayout(be, opt), opt);
  ASSERT_EQ(a.points.size(), 12u);
  ASSERT_EQ(b.points.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(a.points[i].p_L, b.points[i].p_L);
    EXPECT_EQ(a.points[i].dt, b.points[i].dt);
    EXPECT_EQ(b.points[i].ring, 300 + i);
    EXPECT_EQ(b.points[i].intensity, 3.0f * i);
  }
}

TEST(PointCloud2, AWrongByteOrderFlagIsRefused) {
  // Little-endian bytes flagged big-endian, and the other way round: refused with a clear
  // error (byte-swapped floats read as magnitudes from 1e-38 to 1e38); correctly flagged
  // clouds of either order decode (BigEndianVelodyneMatchesLittleEndian).
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"time", 12, 7, 1}};
  std::vector<Values> pts;
  for (int i = 0; i < 40; ++i) {
    Values v = xyz(3.0 + 0.37 * i, -2.0 + 0.11 * i, 0.5 - 0.05 * i);
    v["time"] = 0.0025 * i;
    pts.push_back(v);
  }
  const PointCloudDecodeOptions opt;
  for (const bool big : {false, true}) {
    RawPointCloud c = build(f, 16, pts, 1, big);
    c.is_bigendian = !big;
    try {
      decodePointCloud(c, detectLayout(c, opt), opt);
      FAIL() << "decoded a cloud with a wrong byte-order flag (data big-endian: " << big << ")";
    } catch (const PointCloudError& e) {
      EXPECT_NE(std::string(e.what()).find("is_bigendian"), std::string::npos) << e.what();
    }
  }
}

TEST(PointCloud2, NanInfDroppedAndCountedRangeCropped) {
  const std::vector<CloudField> f = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"time", 12, 7, 1}};
  const double nan = std::nan(""), inf = INFINITY;
  std::vector<Values> pts = {xyz(1, 0, 0), xyz(nan, nan, nan), xyz(0.2, 0, 0), xyz(0, inf, 0),
                             xyz(50, 0, 0), xyz(0, 0, -inf), xyz(3, 4, 0), xyz(1, 1, 1)};
  pts[7]["time"] = nan;  // a NaN time makes the point invalid as well
  RawPointCloud c = build(f, 16, pts, 2);  // organized 2 x 4, is_dense = false
  EXPECT_FALSE(c.is_dense);
  PointCloudDecodeOptions opt;
  opt.min_range = 0.5;
  opt.max_range = 10.0;
  const LidarScan s = decodePointCloud(c, detectLayout(c, opt), opt);
  EXPECT_EQ(s.dropped_invalid, 4u);
  ASSERT_EQ(s.points.size(), 2u);  // 0.2 m and 50 m cropped
  EXPECT_EQ(s.points[0].p_L.x(), 1.0f);
  EXPECT_EQ(s.points[1].p_L.y(), 4.0f);
}

TEST(PointCloud2, InconsistentCloudsAreErrors) {
  const RawPointCloud good = encodeVelodyne(test::makeScan(1.0, 5));
  const PointCloudDecodeOptions opt;
  const PointCloudLayout layout = detectLayout(good, opt);
  auto message = [&](const RawPointCloud& c) -> std::string {
    try {
      decodePointCloud(c, layout, opt);
    } catch (const PointCloudError& e) {
      return e.what();
    }
    return "";
  };
  RawPointCloud c = good;
  c.data.pop_back();
  EXPECT_NE(message(c).find("data size 109 bytes != row_step * height"), std::string::npos) << message(c);
  c = good;
  c.height = 2;  // claims twice the points the data holds
  EXPECT_NE(message(c).find("data size"), std::string::npos);
  c = good;
  c.fields[5].offset = 20;  // float32 time at 20..24 > point_step 22
  EXPECT_NE(message(c).find("field 'time'"), std::string::npos);
  EXPECT_NE(message(c).find("beyond point_step 22"), std::string::npos);
  c = good;
  c.row_step = 100;  // < width * point_step = 110
  c.data.resize(100);
  EXPECT_NE(message(c).find("row_step 100 is smaller"), std::string::npos);
  c = good;
  c.fields[3].datatype = 9;
  EXPECT_NE(message(c).find("unknown datatype 9"), std::string::npos);
  EXPECT_THROW(detectLayout(c, opt), PointCloudError);
  c = good;
  c.point_step = 0;
  c.row_step = 0;
  c.data.clear();
  EXPECT_NE(message(c).find("point_step is 0"), std::string::npos);
  c = good;
  c.fields.erase(c.fields.begin() + 2);  // no z
  EXPECT_THROW(detectLayout(c, opt), PointCloudError);
  EXPECT_NE(message(c).find("no 'z' field"), std::string::npos);
  c = good;
  c.fields.pop_back();  // the layout's time field has vanished
  EXPECT_NE(message(c).find("no 'time' field"), std::string::npos);
}

TEST(PointCloud2, EmptyCloudIsValid) {
  const RawPointCloud c = encodeVelodyne(LidarScan{});
  const PointCloudDecodeOptions opt;
  const LidarScan s = decodePointCloud(c, detectLayout(c, opt), opt);
  EXPECT_TRUE(s.points.empty());
  EXPECT_EQ(s.dropped_invalid, 0u);
}

// Found by fuzz_pointcloud2: width 0 with a height of 4e9 (data size 0 = row_step 0 *
// height) decoded 4e9 empty rows (a hang of seconds). Now it is empty at once.
TEST(PointCloud2, ZeroWidthWithHugeHeightIsEmptyAtOnce) {
  RawPointCloud c = encodeVelodyne(LidarScan{});
  c.height = 0xfffffff8u;
  c.row_step = 0;
  const PointCloudDecodeOptions opt;
  const auto start = std::chrono::steady_clock::now();
  const LidarScan s = decodePointCloud(c, detectLayout(c, opt), opt);
  EXPECT_TRUE(s.points.empty());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
}

}  // namespace
}  // namespace lion
