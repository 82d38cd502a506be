// `lion report` end to end through the CLI: default and explicit output, and clear errors.
#include <gtest/gtest.h>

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
  const CliResult no_gt = runCli("report " + runs_.string(), dir_);
  EXPECT_NE(no_gt.status, 0);
  EXPECT_NE(no_gt.err.find("groundtruth.tum"), std::string::npos) << no_gt.err;
  EXPECT_FALSE(fs::exists(runs_ / "report.html"));
  writeTum((dir_ / "gt.tum").string(), testing::straightLine(20, 0.1, 1.0));
  const CliResult bad_out = runCli("report " + runs_.string() + " --gt " + (dir_ / "gt.tum").string() +
                                       " --out " + (dir_ / "no" / "such" / "dir.html").string(),
                                   dir_);
  EXPECT_NE(bad_out.status, 0);
  EXPECT_NE(bad_out.err.find("cannot write"), std::string::npos) << bad_out.err;
}

}  // namespace
}  // namespace lion
