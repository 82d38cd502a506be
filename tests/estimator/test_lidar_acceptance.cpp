// The acceptance checks on a GICP result and the health texts, against hand-made inputs.
#include <gtest/gtest.h>

#include <limits>

#include "lion/estimator/lidar_acceptance.h"

namespace lion {
namespace {

LidarAcceptanceConfig acceptanceConfig() {
  LidarAcceptanceConfig o;
  o.min_inliers = 50;
  o.min_inlier_ratio = 0.3;
  o.max_guess_deviation_translation = 0.5;
  o.max_guess_deviation_rotation = 0.2;
  return o;
}

GicpResult result(std::size_t inliers, const Pose& T) {
  GicpResult r;
  r.num_inliers = inliers;
  r.T_target_source = T;
  r.H = Mat6::Identity() * 100.0;
  r.H(0, 1) = 3.0;  // not symmetric: the measurement symmetrizes it
  return r;
}

TEST(LidarAcceptance, RejectsTooFewInliersByCountAndByRatio) {
  const LidarAcceptance a(acceptanceConfig(), DegeneracyConfig{});
  const LidarCheck few = a.check(result(49, Pose::Identity()), Pose::Identity(), 100);
  EXPECT_FALSE(few.measurement);
  EXPECT_EQ(few.rejection, LidarRejection::kTooFewInliers);
  EXPECT_EQ(few.describe(), "too few GICP inliers (49)");
  // 60 inliers of 1000 points: above min_inliers, below the 0.3 ratio.
  const LidarCheck ratio = a.check(result(60, Pose::Identity()), Pose::Identity(), 1000);
  EXPECT_EQ(ratio.rejection, LidarRejection::kTooFewInliers);
  EXPECT_EQ(ratio.inliers, 60u);
  // 300 of 1000: exactly the ratio, accepted.
  EXPECT_TRUE(a.check(result(300, Pose::Identity()), Pose::Identity(), 1000).measurement);
}

TEST(LidarAcceptance, RejectsResultsFarFromTheGuess) {
  const LidarAcceptance a(acceptanceConfig(), DegeneracyConfig{});
  const Pose guess = makePose(Mat3::Identity(), Vec3(1.0, 0.0, 0.0));
  const LidarCheck far_t = a.check(result(100, makePose(Mat3::Identity(), Vec3(1.6, 0.0, 0.0))), guess, 100);
  EXPECT_EQ(far_t.rejection, LidarRejection::kFarFromGuess);
  EXPECT_EQ(far_t.describe(), "GICP result far from the IMU guess");
  const LidarCheck near_t = a.check(result(100, makePose(Mat3::Identity(), Vec3(1.4, 0.0, 0.0))), guess, 100);
  EXPECT_TRUE(near_t.measurement);
  const Pose turned = makePose(expSO3(Vec3(0.0, 0.0, 0.25)), Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ(a.check(result(100, turned), guess, 100).rejection, LidarRejection::kFarFromGuess);
}

TEST(LidarAcceptance, RejectsANonFiniteHessian) {
  const LidarAcceptance a(acceptanceConfig(), DegeneracyConfig{});
  GicpResult r = result(100, Pose::Identity());
  r.H(2, 2) = std::numeric_limits<double>::quiet_NaN();
  const LidarCheck c = a.check(r, Pose::Identity(), 100);
  EXPECT_EQ(c.rejection, LidarRejection::kHessianNotFinite);
  EXPECT_EQ(c.describe(), "GICP Hessian not finite");
}

TEST(LidarAcceptance, AcceptedMeasurementIsTheResultWithTheSymmetrizedHessian) {
  const LidarAcceptance a(acceptanceConfig(), DegeneracyConfig{});
  const Pose T = makePose(expSO3(Vec3(0.01, 0.02, 0.03)), Vec3(0.1, 0.2, 0.3));
  const LidarCheck c = a.check(result(100, T), T, 100);
  ASSERT_TRUE(c.measurement);
  EXPECT_EQ(c.rejection, LidarRejection::kNone);
  EXPECT_EQ(c.describe(), "");
  EXPECT_FALSE(c.degenerate_removed);
  EXPECT_TRUE(c.measurement->T_Lprev_Lcurr.isApprox(T, 0.0));
  EXPECT_DOUBLE_EQ(c.measurement->information(0, 1), 1.5);
  EXPECT_DOUBLE_EQ(c.measurement->information(1, 0), 1.5);
  EXPECT_DOUBLE_EQ(c.measurement->information(3, 3), 100.0);
}

TEST(LidarAcceptance, DegeneracyAwareRemovesAnUnobservedTranslation) {
  DegeneracyConfig d;
  d.enabled = true;
  d.ratio = 10.0;
  d.weight = 0.0;
  const LidarAcceptance a(acceptanceConfig(), d);
  GicpResult r = result(100, Pose::Identity());
  r.H = Mat6::Identity() * 100.0;
  r.H(3, 3) = 1.0;  // x translation 100 times weaker than y and z: degenerate
  const LidarCheck c = a.check(r, Pose::Identity(), 100);
  ASSERT_TRUE(c.measurement);
  EXPECT_TRUE(c.degenerate_removed);
  EXPECT_NEAR(c.measurement->information(3, 3), 0.0, 1e-9);
  EXPECT_NEAR(c.measurement->information(4, 4), 100.0, 1e-9);
  // Well observed in every direction: unchanged.
  const LidarCheck well = a.check(result(100, Pose::Identity()), Pose::Identity(), 100);
  EXPECT_FALSE(well.degenerate_removed);
}

TEST(HealthEvent, TextsAsInHealthCsv) {
  EXPECT_EQ(healthReason(HealthEvent::kNone), "");
  EXPECT_EQ(healthReason(HealthEvent::kWaitingForImu), "waiting for static IMU data");
  EXPECT_EQ(healthReason(HealthEvent::kInitializationFailed, "too few samples"), "initialization failed: too few samples");
  EXPECT_EQ(healthReason(HealthEvent::kInitializedWhileMoving), "initialized while moving");
  EXPECT_EQ(healthReason(HealthEvent::kImuSaturated), "IMU saturated");
  EXPECT_EQ(healthReason(HealthEvent::kImuGap), "IMU gap");
  EXPECT_EQ(healthReason(HealthEvent::kEmptyLidarScan), "empty lidar scan");
  EXPECT_EQ(healthReason(HealthEvent::kImuBehindLidar), "IMU does not cover the lidar data");
  EXPECT_EQ(healthReason(HealthEvent::kLidarRejected, describe(LidarRejection::kTooFewInliers, 7)),
            "lidar measurement rejected: too few GICP inliers (7)");
  EXPECT_EQ(healthReason(HealthEvent::kLidarRejected, describe(LidarRejection::kEmptyScan, 0)),
            "lidar measurement rejected: empty scan after preprocessing");
  EXPECT_EQ(healthReason(HealthEvent::kLidarGap), "lidar gap before this scan");
  EXPECT_EQ(healthReason(HealthEvent::kLowObservability), "low observability (kappa above threshold)");
  EXPECT_EQ(healthReason(HealthEvent::kSmootherReinitialized), "smoother re-initialized");
  EXPECT_EQ(healthReason(HealthEvent::kScanToScanGicpRejected), "GICP rejected: constant-velocity/IMU guess used");
}

}  // namespace
}  // namespace lion
