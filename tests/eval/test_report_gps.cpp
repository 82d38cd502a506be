// The GPS comparison of `lion report` on a ROS 2 recording: NavSatFix in CDR (encoder and
// decoder), a bare MCAP with a NavSatFix topic found by type, and a method whose error
// against the track is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lion/eval/report.h"
#include "lion/io/bag_reader.h"
#include "lion/io/cdr.h"
#include "lion/io/mcap_writer.h"
#include "lion/io/navsat.h"
#include "lion/io/ros_msgs.h"
#include "report_fixture.h"

namespace lion {
namespace {

namespace fs = std::filesystem;

constexpr double kLat0 = 47.3769, kLon0 = 8.5417, kAlt0 = 410.0;
constexpr int kFixes = 60;

NavSatFixMsg fixAt(int i) {
  NavSatFixMsg m;
  m.header.sec = 1000 + i;
  m.header.nanosec = 0;
  m.header.frame_id = "gps";
  m.status = 0;
  m.service = 1;
  // About 1 m east per fix (a spherical degree; WGS84 makes it 1.002 m here).
  m.latitude = kLat0;
  m.longitude = kLon0 + i * 1.0 / (111320.0 * std::cos(kLat0 * M_PI / 180.0));
  m.altitude = kAlt0;
  m.position_covariance = {4, 0, 0, 0, 4, 0, 0, 0, 9};
  m.position_covariance_type = 2;
  return m;
}

void writeGpsMcap(const fs::path& path) {
  McapWriter w(path.string());
  const std::uint16_t schema =
      w.addSchema("sensor_msgs/msg/NavSatFix", "ros2msg", ros2MessageDefinition("sensor_msgs/msg/NavSatFix"));
  const std::uint16_t channel = w.addChannel(schema, "/gps/fix", "cdr");
  for (int i = 0; i < kFixes; ++i) {
    const std::vector<std::uint8_t> data = encodeNavSatFixCdr(fixAt(i));
    const std::uint64_t ns = static_cast<std::uint64_t>(1000 + i) * 1000000000ull;
    w.write(channel, static_cast<std::uint32_t>(i), ns, ns, data.data(), data.size());
  }
  w.close();
}

TEST(NavSatFixCdr, RoundTripAndTruncation) {
  const NavSatFixMsg in = fixAt(7);
  const std::vector<std::uint8_t> data = encodeNavSatFixCdr(in);
  const NavSatFixMsg out = decodeNavSatFixCdr(data);
  EXPECT_EQ(out.header.sec, in.header.sec);
  EXPECT_EQ(out.header.frame_id, "gps");
  EXPECT_EQ(out.status, 0);
  EXPECT_EQ(out.service, 1);
  EXPECT_EQ(out.latitude, in.latitude);
  EXPECT_EQ(out.longitude, in.longitude);
  EXPECT_EQ(out.altitude, in.altitude);
  EXPECT_EQ(out.position_covariance, in.position_covariance);
  EXPECT_EQ(out.position_covariance_type, 2);
  // Encapsulation 4, then (aligned from there) stamp 8 + frame_id (4 + "gps\0") = 16,
  // status 1, pad 1, service 2, pad 4 to 24, 3 + 9 doubles = 96, type 1: 4 + 121 bytes.
  EXPECT_EQ(data.size(), 125u);
  std::vector<std::uint8_t> cut(data.begin(), data.end() - 2);
  EXPECT_THROW(decodeNavSatFixCdr(cut), CdrError);
}

class ReportGpsRos2 : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::reportTestDir("test_report_gps"); }
  fs::path dir_;
};

TEST_F(ReportGpsRos2, FixesOfABareMcapAndTheComparison) {
  const fs::path mcap = dir_ / "gps.mcap";
  writeGpsMcap(mcap);
  EXPECT_EQ(findNavSatTopic(mcap.string()), "/gps/fix");
  const std::vector<NavSatFix> fixes = readNavSatFixes(mcap.string(), "/gps/fix");
  ASSERT_EQ(fixes.size(), static_cast<std::size_t>(kFixes));
  EXPECT_EQ(fixes[3].t, 1003.0);
  EXPECT_NEAR(fixes[3].position_covariance(2, 2), 9.0, 0.0);
  const std::vector<StampedPosition> enu = fixesToEnu(fixes);
  EXPECT_NEAR(enu.back().p.x(), kFixes - 1.0, 0.3);
  EXPECT_NEAR(enu.back().p.y(), 0.0, 0.01);
  EXPECT_THROW(readNavSatFixes(mcap.string(), "/other"), BagError);

  // A method: the ENU track turned by 30 deg about the start, then 1 m to the side from the
  // 45th fix on (after the 30 m the fit uses): error 0 before, 1 m after.
  const fs::path runs = dir_ / "runs";
  fs::create_directories(runs / "lion");
  Trajectory odo;
  const Mat3 R = expSO3(Vec3(0, 0, M_PI / 6));
  int off = 0;
  for (int i = 0; i < kFixes; ++i) {
    Vec3 p = enu[static_cast<std::size_t>(i)].p;
    if (i >= 45) p.y() += 1.0, ++off;
    odo.push_back({fixes[static_cast<std::size_t>(i)].t, makePose(R, R * p)});
  }
  writeTum((runs / "lion" / "odometry.tum").string(), odo);
  std::ofstream(runs / "lion" / "run.txt") << "method: lion\nbag: " << fs::absolute(mcap).string() << "\n";
  const ReportOptions options;
  const ReportData data = loadReportData(runs.string(), options);
  EXPECT_EQ(data.gps_topic, "/gps/fix");
  ASSERT_TRUE(data.methods[0].gps.has_value());
  const PositionTrackResult& g = *data.methods[0].gps;
  EXPECT_NEAR(g.heading_correction, -M_PI / 6, 1e-6);
  EXPECT_NEAR(g.rmse, std::sqrt(static_cast<double>(off) / kFixes), 1e-3);
  EXPECT_NEAR(g.final_error, 1.0, 1e-3);
  ASSERT_EQ(g.t.size(), g.errors.size());
  EXPECT_EQ(g.t.front(), 1000.0);
  const std::string html = renderReportHtml(data, options);
  EXPECT_NE(html.find("id=\"fig-gps-error\""), std::string::npos);
  EXPECT_NE(html.find("<td class=\"gps-rmse\">" + std::string(
                          [&] {
                            char b[32];
                            std::snprintf(b, sizeof(b), "%.3f", g.rmse);
                            return std::string(b);
                          }())),
            std::string::npos);
}

}  // namespace
}  // namespace lion
