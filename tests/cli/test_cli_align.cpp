// `lion align` end to end: the real pair from identity, and a malformed file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>

#include "lion/core/se3.h"
#include "common/shared_data.h"

namespace lion {
namespace {

const std::string kDir = std::string(LION_SHARED_DIR) + "/data/gicp_pair/";

/// Runs a command, returns its stdout and exit status.
std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!p) return out;
  char buf[512];
  while (fgets(buf, sizeof(buf), p)) out += buf;
  const int rc = pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

bool cliExists() {
  struct stat st;
  return stat(LION_CLI, &st) == 0;
}

TEST(CliAlign, RealPairFromIdentity) {
  LION_REQUIRE_SHARED_FILE(kDir + "target.ply");
  if (!cliExists()) GTEST_SKIP() << "lion CLI not built at " << LION_CLI;
  int status = -1;
  const std::string out = run(std::string(LION_CLI) + " align " + kDir + "target.ply " + kDir + "source.ply", &status);
  ASSERT_EQ(status, 0) << out;
  std::istringstream in(out);
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "T_target_source:");
  Mat4 M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) ASSERT_TRUE(static_cast<bool>(in >> M(r, c)));
  std::ifstream ref_in(kDir + "T_target_source.txt");
  Mat4 R;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) ref_in >> R(r, c);
  EXPECT_LT((M.topRightCorner<3, 1>() - R.topRightCorner<3, 1>()).norm(), 0.02);
  EXPECT_LT(rotationAngleBetween(M.topLeftCorner<3, 3>(), orthonormalize(R.topLeftCorner<3, 3>())), 0.5 * M_PI / 180.0);
  EXPECT_NE(out.find("converged: true"), std::string::npos);
  EXPECT_NE(out.find("iterations: "), std::string::npos);
  EXPECT_NE(out.find("time_ms: "), std::string::npos);
}

TEST(CliAlign, MalformedInputFailsCleanly) {
  LION_REQUIRE_SHARED_FILE(kDir + "target.ply");
  if (!cliExists()) GTEST_SKIP() << "lion CLI not built at " << LION_CLI;
  const std::string bad = testing::TempDir() + "lion_cli_bad.ply";
  std::ofstream(bad) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n";
  int status = -1;
  run(std::string(LION_CLI) + " align " + bad + " " + kDir + "source.ply", &status);
  EXPECT_EQ(status, 1);
  const std::string bad_init = testing::TempDir() + "lion_cli_bad_init.txt";
  std::ofstream(bad_init) << "1 0 0 0\n0 2 0 0\n0 0 1 0\n0 0 0 1\n";
  run(std::string(LION_CLI) + " align " + kDir + "target.ply " + kDir + "source.ply --init " + bad_init, &status);
  EXPECT_EQ(status, 1);
}

}  // namespace
}  // namespace lion
