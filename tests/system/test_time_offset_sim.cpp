// The online lidar-IMU time offset (extrinsics.estimate_time_offset) on the simulator's
// ground truth. The simulator's lidar.time_offset is the lidar stamps' lag
// (stamp = true time + lidar.time_offset); LION's extrinsics.time_offset is what corrects it
// (t_imu = t_lidar_stamp + time_offset): the truth for LION is -lidar.time_offset.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_run.h"

namespace lion::test {
namespace {

sim::Scenario withLidarClockOffset(const std::string& name, double lag) {
  sim::Scenario s = loadTestScenario(name);
  s.lidar.time_offset = lag;
  return s;
}

/// The estimate at the last keyframe of a run of `duration` s with the offset estimated.
KeyframeOutput estimateOn(const sim::Scenario& s, double duration) {
  const SimRun run = runOnSimulation(s, duration, PipelineMethod::kLion, [](LionConfig& c) {
    c.extrinsics.estimate_time_offset = true;
  });
  EXPECT_TRUE(run.summary.time_offset_online);
  EXPECT_FALSE(run.keyframe_outputs.empty());
  return run.keyframe_outputs.empty() ? KeyframeOutput{} : run.keyframe_outputs.back();
}

void expectConverges(const std::string& name, double lag, double duration, double tolerance) {
  const KeyframeOutput k = estimateOn(withLidarClockOffset(name, lag), duration);
  std::printf("%s, lidar stamps %+.0f ms late: estimate %+.2f ms (truth %+.1f ms), sigma %.2f ms after %.0f s\n",
              name.c_str(), 1e3 * lag, 1e3 * k.time_offset, -1e3 * lag, 1e3 * k.time_offset_sigma, duration);
  EXPECT_NEAR(k.time_offset, -lag, tolerance) << name << " lag " << lag;
  EXPECT_TRUE(std::isfinite(k.time_offset_sigma));
}

// The ground robot's calibration slalom (yaw turns, the floor's roll and pitch); 2 s of the
// run are the static start, so 22 s give 20 s of motion.
TEST(TimeOffsetSim, ConvergesOnTheRobotSlalom) {
  expectConverges("calibration", 0.02, 22.0, 0.002);
  expectConverges("calibration", -0.03, 22.0, 0.002);
}

TEST(TimeOffsetSim, ConvergesHandheld) {
  expectConverges("handheld", 0.02, 22.0, 0.001);
  expectConverges("handheld", -0.03, 22.0, 0.001);
}

// On arch-coal-mine: an uncorrected 20 ms offset degrades t(%), the estimated one brings it
// back near the run without offset; a fixed extrinsics.time_offset that matches does too.
TEST(TimeOffsetSim, EstimatingTheOffsetRestoresTheAccuracy) {
  constexpr double kDuration = 60.0;
  const sim::Scenario clean = loadTestScenario("arch-coal-mine");
  const sim::Scenario late = withLidarClockOffset("arch-coal-mine", 0.02);
  const auto tPercent = [&](const sim::Scenario& s, const std::function<void(LionConfig&)>& tweak) {
    const SimRun run = runOnSimulation(s, kDuration, PipelineMethod::kLion, tweak);
    return evaluateRun(run.gt, run.odometry).paper.t_percent;
  };
  const double none = tPercent(clean, {});
  const double uncorrected = tPercent(late, {});
  const double estimated = tPercent(late, [](LionConfig& c) { c.extrinsics.estimate_time_offset = true; });
  const double fixed = tPercent(late, [](LionConfig& c) { c.extrinsics.time_offset = -0.02; });
  std::printf("arch-coal-mine %.0f s t(%%): no offset %.3f, 20 ms uncorrected %.3f, estimated %.3f, fixed %.3f\n",
              kDuration, none, uncorrected, estimated, fixed);
  EXPECT_GT(uncorrected, none);
  EXPECT_LT(estimated, uncorrected);
  EXPECT_LT(std::abs(fixed - none), 0.2 * none + 0.02);
}

}  // namespace
}  // namespace lion::test
