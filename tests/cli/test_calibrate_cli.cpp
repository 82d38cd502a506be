// `lion calibrate` end to end on simulated bags: a short handheld-calibration recording from
// a guess 10 cm and 5 deg off on every axis writes a config that loads and whose observed
// axes are near the simulator's truth; a still recording observes nothing: no file, exit 1.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/run_command.h"
#include "lion/config/lion_config.h"
#include "lion/core/so3.h"

namespace {

namespace fs = std::filesystem;
using Result = lion::test::CommandResult;

Result run(const std::string& cmd) { return lion::test::runCommand(cmd + " 2>&1"); }
std::string lion() { return std::string(LION_CLI); }
constexpr double kDeg = 3.14159265358979323846 / 180.0;

class CalibrateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LION_BINARY_DIR) /
           ("test-cli-calibrate-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  /// Simulates handheld-calibration for `duration` s into dir_/sim; the truth from its calibration.yaml.
  void simulate(double duration) {
    const Result r = run(lion() + " simulate --scenario handheld-calibration --duration " + std::to_string(duration) +
                         " --out " + (dir_ / "sim").string());
    ASSERT_EQ(r.status, 0) << r.out;
    truth_ = lion::loadConfigFile((dir_ / "sim/calibration.yaml").string()).extrinsics.T_B_L.toPose();
  }
  /// The simulator's config with T_B_L 10 cm and 5 deg off on every axis.
  fs::path writeGuess() const {
    lion::Pose guess = truth_;
    guess.linear() = truth_.linear() * lion::expSO3(lion::Vec3::Constant(5.0 * kDeg));
    guess.translation() += lion::Vec3::Constant(0.1);
    YAML::Node root = YAML::LoadFile((dir_ / "sim/calibration.yaml").string());
    const lion::PoseConfig pc = lion::PoseConfig::fromPose(guess);
    for (std::size_t i = 0; i < 3; ++i) root["extrinsics"]["T_B_L"]["translation"][i] = pc.translation[i];
    for (std::size_t i = 0; i < 4; ++i) root["extrinsics"]["T_B_L"]["rotation_xyzw"][i] = pc.rotation_xyzw[i];
    const fs::path p = dir_ / "guess.yaml";
    YAML::Emitter e;
    e.SetDoublePrecision(12);
    e << root;
    std::ofstream(p) << e.c_str() << "\n";
    return p;
  }
  fs::path bag() const { return dir_ / "sim" / "handheld-calibration.bag"; }
  fs::path dir_;
  lion::Pose truth_ = lion::Pose::Identity();
};

TEST_F(CalibrateCli, WritesAConfigWithTheObservedAxes) {
  ASSERT_NO_FATAL_FAILURE(simulate(20.0));
  const fs::path guess = writeGuess(), out = dir_ / "calib.yaml";
  const Result r = run(lion() + " calibrate " + bag().string() + " --config " + guess.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("spatial extrinsic T_B_L only"), std::string::npos) << r.out;
  for (const char* axis : {"rx", "ry", "rz", "tx", "ty", "tz"}) {
    const std::size_t at = r.out.find(std::string("    ") + axis + " ");
    ASSERT_NE(at, std::string::npos) << axis << "\n" << r.out;
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_EQ(line.find("not observed"), std::string::npos) << line;  // this motion observes every axis
    EXPECT_NE(line.find("observed"), std::string::npos) << line;
  }
  ASSERT_TRUE(fs::exists(out));
  // The snippet loads as a config, keeps the input's other keys and holds the calibration.
  const lion::LionConfig cal = lion::loadConfigFile(out.string());
  const lion::LionConfig in = lion::loadConfigFile(guess.string());
  EXPECT_EQ(cal.imu.accel_noise_density, in.imu.accel_noise_density);
  EXPECT_FALSE(cal.extrinsics.estimate_online);
  const lion::Pose T = cal.extrinsics.T_B_L.toPose();
  const lion::Vec3 e = T.translation() - truth_.translation();
  const double rot = lion::logSO3(truth_.linear().transpose() * T.linear()).norm();
  std::printf("lion calibrate, 20 s handheld-calibration: error (%.4f, %.4f, %.4f) m, rotation %.3f deg\n", e.x(), e.y(),
              e.z(), rot / kDeg);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(e(i)), 0.01) << "axis " << i;
  EXPECT_LT(rot, 0.3 * kDeg);
  // `lion run --config` reads it.
  const Result rr = run(lion() + " run " + bag().string() + " --config " + out.string() + " --duration 6 --out " +
                        (dir_ / "run").string());
  EXPECT_EQ(rr.status, 0) << rr.out;
  EXPECT_NE(rr.out.find("extrinsic T_B_L from config file"), std::string::npos) << rr.out;
}

TEST_F(CalibrateCli, AStillRecordingWritesNothing) {
  ASSERT_NO_FATAL_FAILURE(simulate(2.8));  // the rig stands still for the first 3 s
  const fs::path guess = writeGuess(), out = dir_ / "calib.yaml";
  for (const std::string force : {"", " --force"}) {
    const Result r =
        run(lion() + " calibrate " + bag().string() + " --config " + guess.string() + " --out " + out.string() + force);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("too short or too still"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Nothing written"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
