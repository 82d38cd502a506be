// `lion report` library: loading a fixture directory of runs (known errors -> known
// numbers in the HTML), the optional files, skipped methods, and clear errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <string>
#include <vector>

#include "fixtures.h"
#include "lion/eval/report.h"
#include "lion/io/point_cloud_file.h"
#include "report_fixture.h"

namespace lion {
namespace {

namespace fs = std::filesystem;

const ReportOptions kDefaults;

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
  const ReportData data = loadReportData(dir(), kDefaults);
  ASSERT_EQ(data.methods.size(), 1u);
  EXPECT_FALSE(data.T_B_L_true.has_value());
  EXPECT_FALSE(data.kappa_threshold.has_value());
  const std::string html = renderReportHtml(data, kDefaults);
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

/// The ids of the <svg> plots of a page, in order.
std::vector<std::string> plotIds(const std::string& html) {
  std::vector<std::string> ids;
  const std::string key = "<svg class=\"plot\" id=\"";
  for (std::size_t p = html.find(key); p != std::string::npos; p = html.find(key, p + 1)) {
    const std::size_t a = p + key.size();
    ids.push_back(html.substr(a, html.find('"', a) - a));
  }
  return ids;
}

bool hasId(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

std::size_t count(const std::string& html, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = html.find(what); p != std::string::npos; p = html.find(what, p + 1)) ++n;
  return n;
}

TEST_F(ReportLoad, WithoutGroundTruthShowsTheRunsOwnFigures) {
  testing::writeRunFixtureWithoutGroundTruth(dir_);
  const ReportOptions options;
  const ReportData data = loadReportData(dir(), options);
  EXPECT_FALSE(data.hasGroundTruth());
  EXPECT_EQ(data.gt_file, "");
  ASSERT_EQ(data.methods.size(), 2u);  // lion, alpha (broken skipped)
  EXPECT_FALSE(data.methods[0].evaluated);
  ASSERT_EQ(data.methods[0].health.size(), 4u);
  EXPECT_EQ(data.methods[0].health[2].state, "WARN");
  EXPECT_NEAR(data.methods[0].health[2].frontend_ms, 12.5, 1e-12);
  EXPECT_TRUE(std::isnan(data.methods[0].health[0].kappa));
  EXPECT_NEAR(data.t0, 100.0, 1e-9);  // the odometry's first stamp, the earliest of the data
  const std::string html = renderReportHtml(data, options);
  const std::vector<std::string> ids = plotIds(html);
  for (const char* id : {"fig-top", "fig-side", "fig-speed", "fig-health", "fig-source", "fig-cost", "fig-kappa",
                         "fig-extrinsics-0"}) {
    EXPECT_TRUE(hasId(ids, id)) << id;
  }
  for (const char* id : {"fig-position-error", "fig-attitude-error", "fig-xy", "fig-error-x", "fig-lateral-error"}) {
    EXPECT_FALSE(hasId(ids, id)) << id;  // they need a ground truth
  }
  EXPECT_NE(html.find("id=\"no-ground-truth\""), std::string::npos);
  // The degenerate scan (t = 130 .. the next scan at 190) shaded on the kappa, speed and health plots.
  const std::size_t kappa = html.find("id=\"fig-kappa\"");
  EXPECT_NE(html.find("class=\"band\"", kappa), std::string::npos);
  EXPECT_NE(html.find("degenerate (low observability) from 30.0 s to 90.0 s"), std::string::npos);
  EXPECT_EQ(html.find("gps-rmse"), std::string::npos);  // no GPS in this directory
}

TEST_F(ReportLoad, DegenerateStretchesAndPerAxisErrorsWithGroundTruth) {
  testing::writeReportFixture(dir_);
  const ReportOptions options;
  const ReportData data = loadReportData(dir(), options);
  const ErrorSeries& e = data.methods[0].errors;  // lion: x scaled by 1.01
  ASSERT_EQ(e.position_gt.size(), e.t.size());
  EXPECT_NEAR(e.position.back().x() - e.position_gt.back().x(), 1.0, 1e-6);
  EXPECT_NEAR(e.position.back().y() - e.position_gt.back().y(), 0.0, 1e-9);
  // The error is along the direction of travel: no lateral error; 100 m travelled.
  EXPECT_NEAR(e.lateral_error.back(), 0.0, 1e-9);
  EXPECT_NEAR(e.distance.back(), 100.0, 1e-6);
  const std::string html = renderReportHtml(data, options);
  const std::vector<std::string> ids = plotIds(html);
  for (const char* id : {"fig-position-error", "fig-error-x", "fig-error-y", "fig-error-z", "fig-attitude-error",
                         "fig-xy", "fig-lateral-error", "fig-side", "fig-speed"}) {
    EXPECT_TRUE(hasId(ids, id)) << id;
  }
  // Shaded on the position error plot.
  const std::size_t fig = html.find("id=\"fig-position-error\"");
  EXPECT_LT(html.find("class=\"band\"", fig), html.find("</svg>", fig));
  // lion solid and widest, alpha dashed and narrower (both visible where they coincide).
  const std::size_t lion = html.find("<title>lion</title>", fig), alpha = html.find("<title>alpha</title>", fig);
  ASSERT_NE(alpha, std::string::npos);
  const std::size_t alpha_path = html.rfind("<path", alpha);
  EXPECT_NE(html.substr(alpha_path, alpha - alpha_path).find("stroke-dasharray"), std::string::npos);
  const std::size_t lion_path = html.rfind("<path", lion);
  EXPECT_EQ(html.substr(lion_path, lion - lion_path).find("stroke-dasharray"), std::string::npos);
}

TEST_F(ReportLoad, TheRotationAteOfAStraightPathIsFlagged) {
  const ReportOptions options;
  testing::writeReportFixture(dir_);  // a 100 m straight line
  ReportData data = loadReportData(dir(), options);
  EXPECT_NEAR(data.gt_heading_change_deg, 0.0, 1e-9);
  std::string html = renderReportHtml(data, options);
  const std::size_t table = html.find("<table class=\"metrics\">");
  const std::size_t table_end = html.find("</table>", table);
  EXPECT_EQ(count(html.substr(table, table_end - table), "<span class=\"flag\""), 2u);  // lion and alpha

  // A full circle: every heading, nothing flagged.
  const fs::path round = dir_ / "round";
  fs::create_directories(round / "lion");
  const Trajectory gt = testing::circle(629, 0.1, 10.0, 0.1);
  writeTum((round / "groundtruth.tum").string(), gt);
  writeTum((round / "lion" / "odometry.tum").string(), gt);
  data = loadReportData(round.string(), options);
  EXPECT_GT(data.gt_heading_change_deg, 300.0);
  html = renderReportHtml(data, options);
  const std::size_t t2 = html.find("<table class=\"metrics\">");
  EXPECT_EQ(count(html.substr(t2, html.find("</table>", t2) - t2), "<span class=\"flag\""), 0u);
}

TEST_F(ReportLoad, HeadingChange) {
  EXPECT_NEAR(headingChangeDeg(testing::straightLine(101, 0.1, 1.0)), 0.0, 1e-9);
  // A quarter of a circle of radius 10 m (15.8 m of arc): the heading turns by 90 deg; the
  // chords every 1 m see it from half a chord after the start to up to 1.5 chords before
  // the end (0.1 rad per metre: at most 2.9 + 8.6 deg less).
  const Trajectory quarter = testing::circle(158, 0.1, 10.0, 0.1);
  EXPECT_GT(headingChangeDeg(quarter), 90.5 - 11.5);
  EXPECT_LT(headingChangeDeg(quarter), 90.5);
  EXPECT_EQ(headingChangeDeg({}), 0.0);
}

TEST_F(ReportLoad, AFixedExtrinsicIsMarked) {
  const ReportOptions options;
  testing::writeReportFixture(dir_);
  std::ofstream(dir_ / "alpha" / "extrinsics.csv") << "t,tx,ty,tz,qx,qy,qz,qw\n100.1,0.2,0.1,0,0,0,0,1\n"
                                                      "150,0.2,0.1,0,0,0,0,1\n190,0.2,0.1,0,0,0,0,1\n";
  const ReportData data = loadReportData(dir(), options);
  EXPECT_FALSE(data.methods[0].extrinsicFixed());  // lion's ty moves
  EXPECT_TRUE(data.methods[1].extrinsicFixed());
  const std::string html = renderReportHtml(data, options);
  EXPECT_EQ(count(html, "<p class=\"fixed\""), 1u);
  EXPECT_NE(html.find("alpha: extrinsic translation of T_B_L - fixed (not estimated)"), std::string::npos);
  EXPECT_EQ(html.find("lion: extrinsic translation of T_B_L - fixed"), std::string::npos);
}

TEST_F(ReportLoad, FindsTheCalibrationNextToASimulation) {
  const ReportOptions options;
  // `lion simulate --out DIR` writes DIR/groundtruth.tum and DIR/calibration.yaml.
  testing::writeReportFixture(dir_);
  fs::rename(dir_ / "sim" / "calibration.yaml", dir_ / "calibration.yaml");
  const ReportData data = loadReportData(dir(), options);
  EXPECT_EQ(fs::path(data.calibration_file), dir_ / "calibration.yaml");
  ASSERT_TRUE(data.T_B_L_true.has_value());
  EXPECT_NEAR(data.T_B_L_true->translation().x(), 0.2, 1e-12);
  ASSERT_TRUE(data.kappa_threshold.has_value());
  EXPECT_EQ(*data.kappa_threshold, 9.0);
}

TEST_F(ReportLoad, ClearErrors) {
  // Not a directory.
  EXPECT_NE(expectThrows([&] { loadReportData((dir_ / "nope").string(), kDefaults); }).find("not a directory"),
            std::string::npos);
  // A ground truth that was asked for but is missing.
  fs::create_directories(dir_ / "lion");
  writeTum((dir_ / "lion" / "odometry.tum").string(), testing::straightLine(50, 0.1, 1.0));
  ReportOptions missing;
  missing.gt_file = (dir_ / "no-such-gt.tum").string();
  std::string msg = expectThrows([&] { loadReportData(dir(), missing); });
  EXPECT_NE(msg.find("no-such-gt.tum"), std::string::npos) << msg;
  // A GPS topic asked for without a recording to read it from.
  ReportOptions gps;
  gps.gps_topic = "/fix";
  msg = expectThrows([&] { loadReportData(dir(), gps); });
  EXPECT_NE(msg.find("--gps-topic /fix"), std::string::npos) << msg;
  // Corrupt ground truth: file and line.
  { std::ofstream(dir_ / "groundtruth.tum") << "# t x y z qx qy qz qw\n0 0 0 0 0 0 0 1\n1 2 three\n"; }
  msg = expectThrows([&] { loadReportData(dir(), kDefaults); });
  EXPECT_NE(msg.find("groundtruth.tum:3"), std::string::npos) << msg;
  // Corrupt calibration.
  writeTum((dir_ / "groundtruth.tum").string(), testing::straightLine(50, 0.1, 1.0));
  fs::create_directories(dir_ / "sim");
  { std::ofstream(dir_ / "sim" / "calibration.yaml") << "extrinsics: {T_B_L: {translation: [1, 2]}}\n"; }
  msg = expectThrows([&] { loadReportData(dir(), kDefaults); });
  EXPECT_NE(msg.find("calibration.yaml"), std::string::npos) << msg;
  fs::remove(dir_ / "sim" / "calibration.yaml");
  // The only method does not overlap the ground truth: nothing to report.
  writeTum((dir_ / "lion" / "odometry.tum").string(), testing::straightLine(50, 0.1, 1.0, 9000.0));
  msg = expectThrows([&] { loadReportData(dir(), kDefaults); });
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
  const ReportData data = loadReportData(dir(), kDefaults);
  ASSERT_EQ(data.methods.size(), 1u);
  EXPECT_EQ(data.methods[0].name, "wio");
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_NE(data.warnings[0].find("method 'lion' skipped"), std::string::npos) << data.warnings[0];
  EXPECT_NE(data.warnings[0].find("observability.csv"), std::string::npos) << data.warnings[0];
}

}  // namespace
}  // namespace lion
