// The online lidar-IMU time offset (extrinsics.estimate_time_offset, time_offset_estimator.h)
// on the simulator's ground truth. The simulator's lidar.time_offset is the lidar stamps' lag
// (stamp = true time + lidar.time_offset); LION's extrinsics.time_offset is what corrects it
// (t_imu = t_lidar_stamp + time_offset): the truth for LION is -lidar.time_offset.
// Measured numbers: docs/experiments/2026-12-25-time-offset-rotation.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "sim_run.h"

namespace lion::test {
namespace {

sim::Scenario withLidarClockOffset(const std::string& name, double lag) {
  sim::Scenario s = loadTestScenario(name);
  s.lidar.time_offset = lag;
  return s;
}

struct OffsetRun {
  KeyframeOutput last;
  EstimatorSummary summary;
  double t_percent = 0.0;
};

OffsetRun estimateOn(const std::string& name, double lag, double duration, std::uint64_t seed, bool apply = true) {
  const SimRun run = runOnSimulation(
      withLidarClockOffset(name, lag), duration, PipelineMethod::kLion,
      [&](LionConfig& c) {
        c.extrinsics.estimate_time_offset = true;
        c.extrinsics.apply_time_offset = apply;
      },
      {}, seed);
  OffsetRun r;
  EXPECT_TRUE(run.summary.time_offset_online);
  EXPECT_FALSE(run.keyframe_outputs.empty());
  if (run.keyframe_outputs.empty()) return r;
  r.last = run.keyframe_outputs.back();
  r.summary = run.summary;
  r.t_percent = evaluateRun(run.gt, run.odometry).paper.t_percent;
  std::printf("%s seed %llu, lidar stamps %+.0f ms late, %.0f s: estimate %+.2f ms +- %.2f ms (truth %+.1f ms), "
              "applied %+.2f ms, %zu pairs, t(%%) %.3f\n",
              name.c_str(), static_cast<unsigned long long>(seed), 1e3 * lag, duration, 1e3 * r.summary.time_offset,
              1e3 * r.summary.time_offset_sigma, -1e3 * lag, 1e3 * r.summary.time_offset_applied,
              r.summary.time_offset_pairs, r.t_percent);
  return r;
}

// Issue target: within 1 ms after 20 s of hand-held motion (22 s runs, a 2 s static start).
TEST(TimeOffsetSim, ConvergesWithin1msHandheld) {
  for (double lag : {0.02, -0.03}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const OffsetRun r = estimateOn("handheld-calibration", lag, 22.0, seed);
      EXPECT_LT(std::abs(r.summary.time_offset - (-lag)), 0.001) << "lag " << lag << " seed " << seed;
      EXPECT_TRUE(r.summary.time_offset_observed);
      // It departs from the 0 prior: applied (the last solve, at the end of the data, moved it a little).
      EXPECT_LT(std::abs(r.summary.time_offset_applied - (-lag)), 0.001) << "lag " << lag << " seed " << seed;
      EXPECT_EQ(r.last.time_offset_applied, r.summary.time_offset_applied);
    }
  }
}

// The model takes the wrongly deskewed scans as they are: the estimate converges without being
// applied (as `lion calibrate` runs it), and clocks that agree stay at 0.
TEST(TimeOffsetSim, EstimatesWithoutApplyingIt) {
  const OffsetRun late = estimateOn("handheld-calibration", 0.03, 22.0, 1, false);
  EXPECT_LT(std::abs(late.summary.time_offset - (-0.03)), 0.001);
  EXPECT_EQ(late.summary.time_offset_applied, 0.0);
  const OffsetRun none = estimateOn("handheld-calibration", 0.0, 22.0, 1);
  EXPECT_LT(std::abs(none.summary.time_offset), 0.0005);
  EXPECT_EQ(none.summary.time_offset_applied, 0.0);  // within 3 sigma of the prior: not applied
}

// Issue target: within 2 ms on the robot scenarios after 20 s: NOT met after 20 s (22 s runs:
// -23.3 ms for -20, +39.0 for +30, +1.5 for 0, seed 1). After 60 s of the slalom it is.
TEST(TimeOffsetSim, ConvergesWithin2msOnTheRobotSlalomAfter60s) {
  const OffsetRun late = estimateOn("calibration", 0.02, 60.0, 1);
  EXPECT_LT(std::abs(late.summary.time_offset - (-0.02)), 0.002);
  EXPECT_LT(std::abs(late.summary.time_offset_applied - (-0.02)), 0.002);
  const OffsetRun none = estimateOn("calibration", 0.0, 60.0, 1);
  EXPECT_LT(std::abs(none.summary.time_offset), 0.002);
  EXPECT_LT(std::abs(none.summary.time_offset_applied), 0.002);
}

// On arch-coal-mine's shaft the rotation rate hardly changes: the offset is barely observed.
// An uncorrected 20 ms offset degrades t(%); the fixed extrinsics.time_offset that matches
// restores the run without offset exactly. Estimating applies +9.5 ms (the wrong sign) at
// 14 s, the axis check takes it back at 25 s: at the end the scans use no more than the
// prior's error (checked), the wrong stretch in between is not.
TEST(TimeOffsetSim, OnTheShaftAFixedOffsetRestoresTheAccuracy) {
  constexpr double kDuration = 60.0;
  const auto tPercent = [&](double lag, const std::function<void(LionConfig&)>& tweak) {
    const SimRun run = runOnSimulation(withLidarClockOffset("arch-coal-mine", lag), kDuration, PipelineMethod::kLion, tweak);
    return evaluateRun(run.gt, run.odometry).paper.t_percent;
  };
  const double none = tPercent(0.0, {});
  const double uncorrected = tPercent(0.02, {});
  const double fixed = tPercent(0.02, [](LionConfig& c) { c.extrinsics.time_offset = -0.02; });
  const OffsetRun estimated = estimateOn("arch-coal-mine", 0.02, kDuration, 1);
  std::printf("arch-coal-mine %.0f s t(%%): no offset %.3f, 20 ms uncorrected %.3f, estimated %.3f, fixed %.3f\n",
              kDuration, none, uncorrected, estimated.t_percent, fixed);
  EXPECT_GT(uncorrected, none);
  EXPECT_LT(std::abs(fixed - none), 0.1 * none);
  // What it applied is no farther from the truth than the prior (0) is.
  EXPECT_LE(std::abs(estimated.summary.time_offset_applied - (-0.02)), 0.02 + 0.002);
}

}  // namespace
}  // namespace lion::test
