// `lion report` end to end through the CLI: default and explicit output, and clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/run_command.h"
#include "report_fixture.h"

namespace lion {
namespace {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string out;  ///< stdout only
  std::string err;
};

CliResult runCli(const std::string& args, const fs::path& dir) {
  CliResult r;
  const fs::path err = dir / "stderr.txt";
  const test::CommandResult c = test::runCommand(std::string(LION_CLI) + " " + args + " 2>" + err.string());
  r.status = c.status;
  r.out = c.out;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class CmdReport : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(LION_CLI)) GTEST_SKIP() << "the lion CLI is not built: " << LION_CLI;
    dir_ = testing::reportTestDir("test_cmd_report");
    runs_ = dir_ / "runs";
    fs::create_directories(runs_);
  }
  fs::path dir_, runs_;
};

TEST_F(CmdReport, WritesTheReportAndPrintsItsAbsolutePath) {
  testing::writeReportFixture(runs_);
  const CliResult r = runCli("report " + runs_.string(), dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const fs::path expected = fs::absolute(runs_ / "report.html").lexically_normal();
  EXPECT_EQ(r.out, expected.string() + "\n");
  ASSERT_TRUE(fs::exists(expected));
  const std::string html = readFile(expected);
  EXPECT_NE(html.find("<td>0.577</td>"), std::string::npos);
  EXPECT_NE(html.find("threshold 9"), std::string::npos);
  EXPECT_NE(r.err.find("broken"), std::string::npos) << r.err;  // the skipped method is logged

  const fs::path out = dir_ / "custom.html";
  const CliResult r2 = runCli("report " + runs_.string() + " --out " + out.string() + " --kappa-threshold 7", dir_);
  ASSERT_EQ(r2.status, 0) << r2.out << r2.err;
  EXPECT_NE(readFile(out).find("threshold 7"), std::string::npos);
}

TEST_F(CmdReport, ClearErrors) {
  const CliResult missing = runCli("report " + (dir_ / "nonexistent").string(), dir_);
  EXPECT_NE(missing.status, 0);
  fs::create_directories(runs_ / "lion");
  writeTum((runs_ / "lion" / "odometry.tum").string(), testing::straightLine(20, 0.1, 1.0));
  // Without ground truth: the run's own figures, no error.
  const CliResult no_gt = runCli("report " + runs_.string(), dir_);
  EXPECT_EQ(no_gt.status, 0) << no_gt.err;
  EXPECT_NE(readFile(runs_ / "report.html").find("id=\"no-ground-truth\""), std::string::npos);
  fs::remove(runs_ / "report.html");
  // A GPS topic asked for with a recording that has none.
  const CliResult no_gps = runCli("report " + runs_.string() + " --bag " + (dir_ / "stderr.txt").string() +
                                      " --gps-topic /fix", dir_);
  EXPECT_NE(no_gps.status, 0);
  EXPECT_NE(no_gps.err.find("GPS"), std::string::npos) << no_gps.err;
  EXPECT_FALSE(fs::exists(runs_ / "report.html"));
  writeTum((dir_ / "gt.tum").string(), testing::straightLine(20, 0.1, 1.0));
  const CliResult bad_out = runCli("report " + runs_.string() + " --gt " + (dir_ / "gt.tum").string() +
                                       " --out " + (dir_ / "no" / "such" / "dir.html").string(),
                                   dir_);
  EXPECT_NE(bad_out.status, 0);
  EXPECT_NE(bad_out.err.find("cannot write"), std::string::npos) << bad_out.err;
}

/// The number in the first `<td class="gps-rmse">` of a page, nan when there is none.
double gpsRmse(const std::string& html) {
  const std::string key = "<td class=\"gps-rmse\">";
  const std::size_t p = html.find(key);
  return p == std::string::npos ? std::nan("") : std::atof(html.c_str() + p + key.size());
}

// A real run without ground truth: WIO on the Husky bag (IMU, wheel odometry, GPS), then
// `lion report` finds the bag from run.txt and the NavSatFix topic by itself.
TEST_F(CmdReport, HuskyRunAgainstTheGpsOfItsBag) {
  const std::string bag = std::string(LION_SHARED_DIR) + "/data/husky_imu_wheel_gps/test1.bag";
  if (!fs::exists(bag)) GTEST_SKIP() << "the Husky bag is not there (" << bag << "): ../shared is absent";
  const std::string config = std::string(LION_SOURCE_DIR) + "/config/robots/husky-wio.yaml";
  const CliResult run = runCli("run " + bag + " --method wio --config " + config + " --out " + (runs_ / "wio").string(),
                               dir_);
  ASSERT_EQ(run.status, 0) << run.err;
  const CliResult r = runCli("report " + runs_.string(), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = readFile(runs_ / "report.html");
  EXPECT_NE(html.find("id=\"fig-gps-xy\""), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-gps-error\""), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-top\""), std::string::npos);
  EXPECT_NE(html.find("topic <code>/fix</code>"), std::string::npos);
  const double rmse = gpsRmse(html);
  ASSERT_TRUE(std::isfinite(rmse)) << "no GPS RMSE on the page";
  // As test_wio_husky (the same comparison in the library): 6.65 m measured over 345 m.
  EXPECT_GT(rmse, 1.0);
  EXPECT_LT(rmse, 0.025 * 345.0);

  // The same with the recording and topic named.
  const fs::path out = dir_ / "named.html";
  const CliResult named =
      runCli("report " + runs_.string() + " --bag " + bag + " --gps-topic /fix --out " + out.string(), dir_);
  ASSERT_EQ(named.status, 0) << named.err;
  EXPECT_NEAR(gpsRmse(readFile(out)), rmse, 1e-9);
  // A topic that is not a NavSatFix is an error naming it.
  const CliResult wrong = runCli("report " + runs_.string() + " --gps-topic /imu/data --out " + out.string(), dir_);
  EXPECT_NE(wrong.status, 0);
  EXPECT_NE(wrong.err.find("/imu/data"), std::string::npos) << wrong.err;
}

}  // namespace
}  // namespace lion
