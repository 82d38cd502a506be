// `lion report` library: loading a fixture directory of runs (known errors -> known
// numbers in the HTML), the optional files, skipped methods, and clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include "fixtures.h"
#include "lion/eval/report.h"
#include "lion/io/point_cloud_file.h"
#include "report_fixture.h"

namespace lion {
namespace {

namespace fs = std::filesystem;

class ReportLoad : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::reportTestDir("test_report_data"); }
  std::string dir() const { return dir_.string(); }
  fs::path dir_;
};

std::string expectThrows(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception";
  return "";
}

TEST_F(ReportLoad, KnownErrorsGiveKnownNumbers) {
  testing::writeReportFixture(dir_);
  const ReportOptions options;
  const ReportData data = loadReportData(dir(), options);
  // lion first, then alphabetical; the corrupt method skipped with a warning; "notes" has no odometry.
  ASSERT_EQ(data.methods.size(), 2u);
  EXPECT_EQ(data.methods[0].name, "lion");
  EXPECT_EQ(data.methods[1].name, "alpha");
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_NE(data.warnings[0].find("broken"), std::string::npos) << data.warnings[0];
  EXPECT_NE(data.warnings[0].find("odometry.tum:3"), std::string::npos) << data.warnings[0];

  // lion: x scaled by 1.01 along a 100 m line -> t(m) = 0.01 sqrt(3335) = 0.57749 m, final 1 m.
  const ReportMethod& lion = data.methods[0];
  EXPECT_NEAR(lion.eval.paper.t_m, 0.01 * std::sqrt(3335.0), 1e-6);
  EXPECT_NEAR(lion.eval.paper.final_position_error, 1.0, 1e-6);
  ASSERT_EQ(lion.errors.t.size(), 1001u);
  EXPECT_NEAR(lion.errors.position_error.back(), 1.0, 1e-6);
  EXPECT_NEAR(lion.errors.position_error[500], 0.5, 1e-6);
  EXPECT_NEAR(lion.errors.attitude_error[500], 0.0, 1e-9);
  EXPECT_NEAR(data.methods[1].eval.paper.t_m, 0.0, 1e-9);

  // Optional files.
  ASSERT_EQ(lion.observability.size(), 3u);
  EXPECT_DOUBLE_EQ(lion.observability[1].kappa, 12.5);
  EXPECT_DOUBLE_EQ(lion.observability[1].eigenvalues[2], 125.0);
  EXPECT_DOUBLE_EQ(lion.observability[1].eigenvectors(1, 2), 1.0);  // e_max_y
  EXPECT_TRUE(lion.observability[1].degenerate);
  ASSERT_EQ(lion.extrinsics.size(), 2u);
  EXPECT_DOUBLE_EQ(lion.extrinsics[1].translation.y(), 0.09);
  ASSERT_EQ(lion.switches.size(), 2u);
  EXPECT_EQ(lion.switches[1].from, "lion");
  EXPECT_EQ(lion.switches[1].to, "wio");
  EXPECT_EQ(lion.switches[1].reason, "lion: degenerate; kappa 12.5");
  EXPECT_TRUE(data.methods[1].observability.empty());
  ASSERT_TRUE(data.T_B_L_true.has_value());
  EXPECT_NEAR(data.T_B_L_true->translation().y(), 0.1, 1e-12);
  ASSERT_TRUE(data.kappa_threshold.has_value());
  EXPECT_DOUBLE_EQ(*data.kappa_threshold, 9.0);

  const std::string html = renderReportHtml(data, options);
  EXPECT_NE(html.find("<td>0.577</td>"), std::string::npos);   // lion t(m)
  EXPECT_NE(html.find("<td>0.58</td>"), std::string::npos);    // lion t(%)
  EXPECT_NE(html.find("<td>1.000</td>"), std::string::npos);   // lion final error
  EXPECT_NE(html.find("<td>0.000</td>"), std::string::npos);   // alpha t(m)
  EXPECT_NE(html.find("<td>100.00</td>"), std::string::npos);  // path length
  EXPECT_NE(html.find("switch lion: lion -&gt; wio at t = 60 s (lion: degenerate; kappa 12.5)"), std::string::npos);
  EXPECT_NE(html.find("<td>lion: degenerate; kappa 12.5</td>"), std::string::npos);
  EXPECT_NE(html.find("threshold 9"), std::string::npos);
  EXPECT_NE(html.find("tx true = 0.2"), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-eigen-0\""), std::string::npos);
  EXPECT_NE(html.find("odometry.tum:3"), std::string::npos);  // the warning is on the page
  for (const char* id : {"fig-position-error", "fig-attitude-error", "fig-xy", "fig-extrinsics-0", "fig-kappa"}) {
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  }
  // Self-contained: no external resource.
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // Deterministic.
  EXPECT_EQ(html, renderReportHtml(loadReportData(dir(), options), options));
}

TEST_F(ReportLoad, LongSeriesAreDecimated) {
  testing::writeReportFixture(dir_);
  ReportOptions options;
  options.max_points = 100;
  const ReportData data = loadReportData(dir(), options);
  const std::string html = renderReportHtml(data, options);
  // Every curve has at most 100 points: count the vertices of the position-error paths.
  const std::size_t fig = html.find("id=\"fig-position-error\"");
  ASSERT_NE(fig, std::string::npos);
  const std::size_t end = html.find("</svg>", fig);
  std::size_t paths = 0;
  for (std::size_t p = html.find("<path d=\"", fig); p < end; p = html.find("<path d=\"", p + 1)) {
    const std::string d = html.substr(p, html.find('"', p + 9) - p);
    std::size_t vertices = 0;
    for (char c : d) vertices += (c == 'M' || c == 'L');
    EXPECT_LE(vertices, 100u);
    EXPECT_GE(vertices, 2u);
    ++paths;
  }
  EXPECT_EQ(paths, 2u);
}

TEST_F(ReportLoad, OptionalFilesMayBeAbsent) {
  const Trajectory gt = testing::straightLine(101, 0.1, 1.0);
  fs::create_directories(dir_ / "scan-to-scan");
  writeTum((dir_ / "groundtruth.tum").string(), gt);
  writeTum((dir_ / "scan-to-scan" / "odometry.tum").string(), gt);
  const ReportData data = loadReportData(dir(), ReportOptions{});
  ASSERT_EQ(data.methods.size(), 1u);
  EXPECT_FALSE(data.T_B_L_true.has_value());
  EXPECT_FALSE(data.kappa_threshold.has_value());
  const std::string html = renderReportHtml(data, ReportOptions{});
  EXPECT_NE(html.find("No method wrote an observability.csv"), std::string::npos);
  EXPECT_NE(html.find("No method wrote an extrinsics.csv"), std::string::npos);
  EXPECT_EQ(html.find("Source switches"), std::string::npos);
  EXPECT_EQ(html.find("Maps (top view)"), std::string::npos);
}

TEST_F(ReportLoad, DrawsTheTopViewOfAMethodsMap) {
  testing::writeReportFixture(dir_);
  LidarScan map;
  for (int i = 0; i < 500; ++i) {  // two walls along the path, 1 m apart
    LidarPoint p;
    p.p_L = Eigen::Vector3f(0.2f * static_cast<float>(i / 2), (i % 2) ? 1.0f : -1.0f, 0.5f);
    map.points.push_back(p);
  }
  writePointCloudFile((dir_ / "lion" / "map.pcd").string(), map, PointCloudFileFormat::kPcdBinary);
  ReportOptions options;
  options.max_map_points = 100;
  const ReportData data = loadReportData(dir(), options);
  ASSERT_EQ(data.methods.front().name, "lion");
  ASSERT_LE(data.methods.front().map_points.size(), 100u);  // decimated by stride
  ASSERT_GE(data.methods.front().map_points.size(), 50u);
  EXPECT_NEAR(std::abs(data.methods.front().map_points[1].y()), 1.0, 1e-6);
  EXPECT_TRUE(data.methods[1].map_points.empty());  // alpha has none
  const std::string html = renderReportHtml(data, options);
  EXPECT_NE(html.find("Maps (top view)"), std::string::npos);
  EXPECT_NE(html.find("map: lion (" + std::to_string(data.methods.front().map_points.size()) + " points shown)"),
            std::string::npos);
  EXPECT_EQ(html.find("map: alpha"), std::string::npos);
}

TEST_F(ReportLoad, ClearErrors) {
  // Not a directory.
  EXPECT_NE(expectThrows([&] { loadReportData((dir_ / "nope").string(), {}); }).find("not a directory"),
            std::string::npos);
  // No ground truth.
  fs::create_directories(dir_ / "lion");
  writeTum((dir_ / "lion" / "odometry.tum").string(), testing::straightLine(50, 0.1, 1.0));
  std::string msg = expectThrows([&] { loadReportData(dir(), {}); });
  EXPECT_NE(msg.find("groundtruth.tum"), std::string::npos) << msg;
  // Corrupt ground truth: file and line.
  { std::ofstream(dir_ / "groundtruth.tum") << "# t x y z qx qy qz qw\n0 0 0 0 0 0 0 1\n1 2 three\n"; }
  msg = expectThrows([&] { loadReportData(dir(), {}); });
  EXPECT_NE(msg.find("groundtruth.tum:3"), std::string::npos) << msg;
  // Corrupt calibration.
  writeTum((dir_ / "groundtruth.tum").string(), testing::straightLine(50, 0.1, 1.0));
  fs::create_directories(dir_ / "sim");
  { std::ofstream(dir_ / "sim" / "calibration.yaml") << "extrinsics: {T_B_L: {translation: [1, 2]}}\n"; }
  msg = expectThrows([&] { loadReportData(dir(), {}); });
  EXPECT_NE(msg.find("calibration.yaml"), std::string::npos) << msg;
  fs::remove(dir_ / "sim" / "calibration.yaml");
  // The only method does not overlap the ground truth: nothing to report.
  writeTum((dir_ / "lion" / "odometry.tum").string(), testing::straightLine(50, 0.1, 1.0, 9000.0));
  msg = expectThrows([&] { loadReportData(dir(), {}); });
  EXPECT_NE(msg.find("no method could be loaded"), std::string::npos) << msg;
  EXPECT_NE(msg.find("do not overlap"), std::string::npos) << msg;
  // A corrupt CSV names the file, line and column.
  writeTum((dir_ / "lion" / "odometry.tum").string(), testing::straightLine(50, 0.1, 1.0));
  { std::ofstream(dir_ / "lion" / "extrinsics.csv") << "t,tx,ty,tz,qx,qy,qz,qw\n100,0,0,0,0,0,0,1\n101,0,x,0,0,0,0,1\n"; }
  msg = expectThrows([&] { readExtrinsicsCsv((dir_ / "lion" / "extrinsics.csv").string()); });
  EXPECT_NE(msg.find("extrinsics.csv:3: column 'ty'"), std::string::npos) << msg;
  { std::ofstream(dir_ / "lion" / "switches.csv") << "t,from,reason\n"; }
  msg = expectThrows([&] { readSwitchesCsv((dir_ / "lion" / "switches.csv").string()); });
  EXPECT_NE(msg.find("switches.csv:1: no column 'to'"), std::string::npos) << msg;
  { std::ofstream(dir_ / "lion" / "observability.csv") << "t,kappa\n1,2,3\n"; }
  msg = expectThrows([&] { readObservabilityCsv((dir_ / "lion" / "observability.csv").string()); });
  EXPECT_NE(msg.find("no column 'lambda_min'"), std::string::npos) << msg;
  // A method with a corrupt optional file is skipped, not fatal when another is fine.
  fs::create_directories(dir_ / "wio");
  writeTum((dir_ / "wio" / "odometry.tum").string(), testing::straightLine(50, 0.1, 1.0));
  const ReportData data = loadReportData(dir(), {});
  ASSERT_EQ(data.methods.size(), 1u);
  EXPECT_EQ(data.methods[0].name, "wio");
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_NE(data.warnings[0].find("method 'lion' skipped"), std::string::npos) << data.warnings[0];
  EXPECT_NE(data.warnings[0].find("observability.csv"), std::string::npos) << data.warnings[0];
}

}  // namespace
}  // namespace lion
