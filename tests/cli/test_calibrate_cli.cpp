// `lion calibrate` end to end on simulated bags: a short handheld-calibration recording from
// a guess 10 cm and 5 deg off on every axis writes a config that loads and whose observed
// axes and time offset are near the simulator's truth (also with the lidar stamps 20 ms late);
// a still recording observes nothing: no file, exit 1.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "lion_cli.h"
#include "lion/config/lion_config.h"
#include "lion/core/so3.h"

namespace {

namespace fs = std::filesystem;
using Result = lion::test::CommandResult;

using lion::test::cli::run;
using lion::test::cli::lion;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

class CalibrateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LION_BINARY_DIR) /
           ("test-cli-calibrate-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  /// Simulates handheld-calibration for `duration` s into dir_/sim; the truth from its
  /// calibration.yaml. lidar_lag: the lidar stamps' lag (the scenario's lidar.time_offset).
  void simulate(double duration, double lidar_lag = 0.0) {
    std::string scenario = "handheld-calibration";
    if (lidar_lag != 0.0) {
      YAML::Node s = YAML::LoadFile(std::string(LION_SOURCE_DIR) + "/config/scenarios/handheld-calibration.yaml");
      s["lidar"]["time_offset"] = lidar_lag;
      fs::create_directories(dir_);
      scenario = (dir_ / "handheld-calibration.yaml").string();
      YAML::Emitter e;
      e << s;
      std::ofstream(scenario) << e.c_str() << "\n";
    }
    const Result r = run(lion() + " simulate --scenario " + scenario + " --duration " + std::to_string(duration) +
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
  EXPECT_NE(r.out.find("extrinsic T_B_L and lidar-IMU time offset"), std::string::npos) << r.out;
  // The simulated clocks agree: the time offset is observed near 0 and written.
  const std::size_t td_at = r.out.find("  time offset (t_imu = t_lidar + offset): ");
  ASSERT_NE(td_at, std::string::npos) << r.out;
  const std::string td_line = r.out.substr(td_at, r.out.find('\n', td_at) - td_at);
  EXPECT_NE(td_line.find("pairs, observed (prior"), std::string::npos) << td_line;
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
  EXPECT_FALSE(cal.extrinsics.estimate_time_offset);
  EXPECT_LT(std::abs(cal.extrinsics.time_offset), 0.001) << cal.extrinsics.time_offset;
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

// Lidar stamps 20 ms late: the first pass observes the time offset, the second calibrates the
// extrinsic with it applied; both written.
TEST_F(CalibrateCli, CalibratesTheTimeOffsetAndTheExtrinsicWithIt) {
  ASSERT_NO_FATAL_FAILURE(simulate(20.0, 0.02));
  const fs::path guess = writeGuess(), out = dir_ / "calib.yaml";
  const Result r = run(lion() + " calibrate " + bag().string() + " --config " + guess.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("two passes"), std::string::npos) << r.out;
  const lion::LionConfig cal = lion::loadConfigFile(out.string());
  const lion::Pose T = cal.extrinsics.T_B_L.toPose();
  const lion::Vec3 e = T.translation() - truth_.translation();
  const double rot = lion::logSO3(truth_.linear().transpose() * T.linear()).norm();
  std::printf("lion calibrate, 20 s handheld-calibration, lidar 20 ms late: time offset %.3f ms, error (%.4f, %.4f, "
              "%.4f) m, rotation %.3f deg\n",
              1e3 * cal.extrinsics.time_offset, e.x(), e.y(), e.z(), rot / kDeg);
  EXPECT_LT(std::abs(cal.extrinsics.time_offset - (-0.02)), 0.001);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(e(i)), 0.01) << "axis " << i;
  EXPECT_LT(rot, 0.3 * kDeg);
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
