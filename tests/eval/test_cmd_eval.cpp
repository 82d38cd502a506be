// `lion eval` end to end: table, JSON, and clear errors for empty and non-overlapping files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "common/run_command.h"
#include "fixtures.h"

namespace lion {
namespace {

test::CommandResult runCli(const std::string& args) {
  return test::runCommand(std::string(LION_CLI) + " " + args + " 2>&1");
}

class CmdEval : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(LION_CLI)) GTEST_SKIP() << "the lion CLI is not built: " << LION_CLI;
    // One directory per test: ctest runs tests in parallel.
    dir_ = std::filesystem::path(LION_BINARY_DIR) / "test_cmd_eval" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir_);
  }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(CmdEval, TableAndJsonOfAScaledEstimate) {
  const Trajectory gt = testing::straightLine(1001, 0.1, 1.0);
  Trajectory est = gt;
  for (auto& p : est) p.T.translation().x() *= 1.01;
  writeTum(path("gt.tum"), gt);
  writeTum(path("est.tum"), est);
  const test::CommandResult table = runCli("eval --gt " + path("gt.tum") + " --est " + path("est.tum"));
  ASSERT_EQ(table.status, 0) << table.out;
  EXPECT_NE(table.out.find("t (drift)"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("100.00"), std::string::npos) << table.out;  // path length
  const test::CommandResult json = runCli("eval --json --rpe-delta 5 --gt " + path("gt.tum") + " --est " + path("est.tum"));
  ASSERT_EQ(json.status, 0) << json.out;
  EXPECT_NE(json.out.find("\"delta_m\": 5"), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\"final_position_error_m\": 1"), std::string::npos) << json.out;
}

TEST_F(CmdEval, ClearErrors) {
  writeTum(path("gt.tum"), testing::straightLine(100, 0.1, 1.0));
  writeTum(path("late.tum"), testing::straightLine(100, 0.1, 1.0, 5000.0));
  { std::ofstream(path("empty.tum")) << "# no poses\n"; }
  const test::CommandResult empty = runCli("eval --gt " + path("gt.tum") + " --est " + path("empty.tum"));
  EXPECT_NE(empty.status, 0);
  EXPECT_NE(empty.out.find("has no poses"), std::string::npos) << empty.out;
  const test::CommandResult late = runCli("eval --gt " + path("gt.tum") + " --est " + path("late.tum"));
  EXPECT_NE(late.status, 0);
  EXPECT_NE(late.out.find("do not overlap"), std::string::npos) << late.out;
  const test::CommandResult missing = runCli("eval --gt " + path("gt.tum") + " --est " + path("nonexistent.tum"));
  EXPECT_NE(missing.status, 0);
}

}  // namespace
}  // namespace lion
