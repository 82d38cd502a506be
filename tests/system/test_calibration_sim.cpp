// Online extrinsic calibration against the simulator's ground truth (issue 20): the ground
// robot's `calibration` run from the identity guess, and the `handheld-calibration` rig swung
// by hand from a guess 10 cm and 5 deg off on every axis; seeds 1-5 in one process, the
// settings of `lion calibrate` (configureCalibrationRun), the verdicts of judgeExtrinsic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lion/core/so3.h"
#include "lion/estimator/extrinsic_verdict.h"
#include "sim_run.h"

namespace lion::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct CalibrationResult {
  Pose truth, estimate;
  Vec6 sigma;
  ExtrinsicVerdict verdict;
  double span = 0.0;  ///< keyframe time covered [s]
};

CalibrationResult calibrate(const sim::Scenario& scenario, double duration, std::uint64_t seed, const Pose& guess) {
  CalibrationResult r;
  const SimRun run = runOnSimulation(
      scenario, duration, PipelineMethod::kLion,
      [&](LionConfig& c) {
        r.truth = c.extrinsics.T_B_L.toPose();  // calibrationConfig: the simulator's truth
        c.extrinsics.T_B_L = PoseConfig::fromPose(guess);
        configureCalibrationRun(c);
      },
      {}, seed);
  EXPECT_FALSE(run.keyframe_outputs.empty());
  if (run.keyframe_outputs.empty()) return r;
  r.estimate = run.summary.T_B_L;
  r.sigma = run.summary.T_B_L_sigma;
  ExtrinsicsConfig ext;
  r.verdict = judgeExtrinsic(guess, r.estimate, r.sigma, ext);
  r.span = run.keyframe_outputs.back().t - run.keyframe_outputs.front().t;
  return r;
}

/// Error of the estimate per translation axis [m] and the rotation error [rad].
Vec3 translationError(const CalibrationResult& r) { return r.estimate.translation() - r.truth.translation(); }
double rotationError(const CalibrationResult& r) { return logSO3(r.truth.linear().transpose() * r.estimate.linear()).norm(); }

void print(const char* name, std::uint64_t seed, const CalibrationResult& r) {
  const Vec3 e = translationError(r);
  std::printf("%s seed %llu (%.1f s of keyframes): error (%.4f, %.4f, %.4f) m, rotation %.3f deg; sigma t (%.4f, %.4f, "
              "%.4f) m, r (%.3f, %.3f, %.3f) deg; observed",
              name, static_cast<unsigned long long>(seed), r.span, e.x(), e.y(), e.z(), rotationError(r) / kDeg,
              r.sigma(3), r.sigma(4), r.sigma(5), r.sigma(0) / kDeg, r.sigma(1) / kDeg, r.sigma(2) / kDeg);
  for (int i = 0; i < 6; ++i) std::printf(" %s:%d", extrinsicAxisNames()[static_cast<std::size_t>(i)], r.verdict.observed[static_cast<std::size_t>(i)] ? 1 : 0);
  std::printf("\n");
}

// Ground robot: the lever arm along gravity (z) is barely excited by the floor's roll and
// pitch; the verdict says so and the calibrated extrinsic keeps z at its guess (0).
TEST(CalibrationSim, GroundRobotObservesXyAndRotationNotZ) {
  const sim::Scenario cal = loadTestScenario("calibration");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CalibrationResult r = calibrate(cal, 24.0, seed, Pose::Identity());
    print("calibration", seed, r);
    ASSERT_TRUE(r.sigma.allFinite()) << "seed " << seed;
    EXPECT_GT(r.span, 20.0);
    const Vec3 e = translationError(r);
    EXPECT_LT(std::abs(e.x()), 0.01) << "seed " << seed;
    EXPECT_LT(std::abs(e.y()), 0.01) << "seed " << seed;
    EXPECT_LT(std::abs(e.z()), 3.0 * r.sigma(5)) << "seed " << seed;
    EXPECT_LT(rotationError(r), 0.3 * kDeg) << "seed " << seed;
    for (int i : {0, 1, 2, 3, 4}) EXPECT_TRUE(r.verdict.observed[static_cast<std::size_t>(i)]) << "seed " << seed << " axis " << i;
    EXPECT_FALSE(r.verdict.observed[5]) << "seed " << seed;
    EXPECT_EQ(r.verdict.calibrated.translation().z(), 0.0);  // z keeps the configured value
    EXPECT_NEAR(r.verdict.calibrated.translation().y(), r.estimate.translation().y(), 1e-12);
  }
}

// Handheld rig swung in roll, pitch, yaw and height: every axis observed, from a guess 10 cm
// and 5 deg off on every axis.
TEST(CalibrationSim, HandheldSwingObservesEveryAxis) {
  const sim::Scenario hc = loadTestScenario("handheld-calibration");
  const Pose truth = hc.T_B_L.toPose();
  Pose guess = truth;
  guess.linear() = truth.linear() * expSO3(Vec3::Constant(5.0 * kDeg));
  guess.translation() += Vec3::Constant(0.1);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CalibrationResult r = calibrate(hc, 25.0, seed, guess);
    print("handheld-calibration", seed, r);
    ASSERT_TRUE(r.sigma.allFinite()) << "seed " << seed;
    EXPECT_GT(r.span, 20.0);
    const Vec3 e = translationError(r);
    for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(e(i)), 0.01) << "seed " << seed << " axis " << i;
    EXPECT_LT(rotationError(r), 0.3 * kDeg) << "seed " << seed;
    EXPECT_TRUE(r.verdict.allObserved()) << "seed " << seed;
    EXPECT_TRUE(r.verdict.calibrated.isApprox(r.estimate, 1e-9));
  }
}

}  // namespace
}  // namespace lion::test
