#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "lion/io/point_cloud_file.h"

namespace lion {
namespace {

LidarScan randomScan(std::size_t n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-50.f, 50.f), ut(0.f, 0.1f);
  LidarScan s;
  for (std::size_t i = 0; i < n; ++i) {
    LidarPoint p;
    p.p_L = Eigen::Vector3f(u(rng), u(rng), u(rng) * 0.1f);
    p.intensity = std::abs(u(rng));
    p.dt = ut(rng);
    p.ring = static_cast<std::uint16_t>(i % 16);
    s.points.push_back(p);
  }
  return s;
}

std::string tempPath(const std::string& name) { return testing::TempDir() + "lion_pcf_" + name; }

void expectSamePoints(const LidarScan& a, const LidarScan& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].p_L, b.points[i].p_L) << i;  // bit-exact through %.9g and binary
    EXPECT_EQ(a.points[i].intensity, b.points[i].intensity) << i;
    EXPECT_EQ(a.points[i].dt, b.points[i].dt) << i;
    EXPECT_EQ(a.points[i].ring, b.points[i].ring) << i;
  }
}

TEST(PointCloudFile, RoundTripAllFormats) {
  const LidarScan scan = randomScan(500);
  const std::pair<PointCloudFileFormat, const char*> formats[] = {{PointCloudFileFormat::kPlyAscii, "a.ply"},
                                                                  {PointCloudFileFormat::kPlyBinary, "b.ply"},
                                                                  {PointCloudFileFormat::kPcdAscii, "a.pcd"},
                                                                  {PointCloudFileFormat::kPcdBinary, "b.pcd"}};
  for (const auto& [fmt, name] : formats) {
    const std::string path = tempPath(name);
    writePointCloudFile(path, scan, fmt);
    const LidarScan back = readPointCloudFile(path);
    SCOPED_TRACE(name);
    expectSamePoints(scan, back);
    EXPECT_EQ(back.time_source, PointTimeSource::kMeasured);
    EXPECT_EQ(back.dropped_invalid, 0u);
  }
}

TEST(PointCloudFile, ReadsForeignLayoutsAndDropsNaN) {
  // PLY with double coordinates, an extra uchar property, big-endian, a face element after.
  std::ostringstream ply(std::ios::binary);
  ply << "ply\nformat binary_big_endian 1.0\ncomment x\nelement vertex 2\nproperty double x\nproperty double y\n"
         "property double z\nproperty uchar red\nproperty float scalar_intensity\nelement face 0\n"
         "property list uchar int vertex_indices\nend_header\n";
  auto putBE = [&](const void* v, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(v);
    for (std::size_t i = 0; i < n; ++i) ply.put(static_cast<char>(b[n - 1 - i]));  // host is little-endian
  };
  const double xyz[2][3] = {{1.5, -2.25, 3.0}, {std::nan(""), 0.0, 0.0}};
  for (const auto& p : xyz) {
    for (double v : p) putBE(&v, 8);
    ply.put(char(7));
    const float inten = 42.f;
    putBE(&inten, 4);
  }
  std::istringstream in(ply.str(), std::ios::binary);
  const LidarScan s = readPly(in);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.dropped_invalid, 1u);
  EXPECT_EQ(s.points[0].p_L, Eigen::Vector3f(1.5f, -2.25f, 3.0f));
  EXPECT_EQ(s.points[0].intensity, 42.f);
  EXPECT_EQ(s.time_source, PointTimeSource::kNone);

  // PCD ascii with a COUNT 3 field in the middle and an organized NaN point.
  std::istringstream pcd(
      "# comment\nVERSION .7\nFIELDS x y z normal intensity\nSIZE 4 4 4 4 4\nTYPE F F F F F\nCOUNT 1 1 1 3 1\n"
      "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3 0 0 1 9\nnan nan nan 0 0 0 0\n");
  const LidarScan p = readPcd(pcd);
  ASSERT_EQ(p.points.size(), 1u);
  EXPECT_EQ(p.points[0].p_L, Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(p.points[0].intensity, 9.f);
  EXPECT_EQ(p.dropped_invalid, 1u);
}

TEST(PointCloudFile, ReadsPcdBinaryCompressed) {
  // Two points, fields x y z (F 4), all values 1.0f. Field-major data is 24 bytes: the
  // 4-byte pattern six times. LZF: a 4-byte literal, then a back reference of 20 bytes
  // at distance 4 (ctrl 0xE0 | 0, extra length 11, offset low byte 3).
  std::string data("\x03\x00\x00\x80\x3f\xe0\x0b\x03", 8);
  std::uint32_t sizes[2] = {static_cast<std::uint32_t>(data.size()), 24};
  std::string file = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n"
                     "DATA binary_compressed\n";
  file.append(reinterpret_cast<const char*>(sizes), 8);
  file += data;
  std::istringstream in(file, std::ios::binary);
  const LidarScan s = readPcd(in);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].p_L, Eigen::Vector3f(1, 1, 1));
  // Corrupt stream: the back reference points before the start.
  std::string bad = file;
  bad[bad.size() - 1] = '\x10';
  std::istringstream in2(bad, std::ios::binary);
  EXPECT_THROW(readPcd(in2), PointCloudError);
}

void expectError(const std::string& text, const std::string& what, bool pcd = false) {
  std::istringstream in(text, std::ios::binary);
  try {
    if (pcd) readPcd(in, "f"); else readPly(in, "f");
    ADD_FAILURE() << "no error for: " << what;
  } catch (const PointCloudError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(PointCloudFile, MalformedFilesGiveClearErrors) {
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n";
  expectError("plx\n", "not a PLY file");
  expectError(head + std::string(12, '\0'), "truncated");
  expectError("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nend_header\n1 2\n3 4\n",
              "no x, y and z");
  expectError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
              "end_header\n1 2 abc\n", "not a number");
  expectError("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
              "end_header\n1 2 3\n", "truncated");
  expectError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "no end_header");
  expectError("ply\nformat weird 1.0\nend_header\n", "unknown PLY format");
  expectError("ply\nformat ascii 1.0\nelement vertex -3\n", "bad element count");
  expectError("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n", "unknown PLY property type");
  expectError("ply\nformat ascii 1.0\nelement vertex 99999999999999\nproperty float x\nend_header\n", "implausibly large");
  expectError(std::string("ply\n") + std::string(10000, 'x'), "header line too long");
  const std::string pcd = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 1\nPOINTS 3\n";
  expectError(pcd + "DATA binary\n" + std::string(20, '\0'), "truncated", true);
  expectError(pcd + "DATA ascii\n1 2 3\n1 2\n", "expected 3 values", true);
  expectError("FIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n", "different lengths", true);
  expectError("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA zip\n", "unknown PCD DATA", true);
  expectError("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\n", "no DATA line", true);
  expectError("FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nPOINTS 1\nDATA ascii\n", "unsupported PCD field type", true);
  EXPECT_THROW(readPointCloudFile("/nonexistent/dir/x.ply"), PointCloudError);
  EXPECT_THROW(writePointCloudFile("/nonexistent/dir/x.ply", LidarScan{}, PointCloudFileFormat::kPlyAscii),
               PointCloudError);
}

}  // namespace
}  // namespace lion
