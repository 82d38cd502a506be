// RobustRegistration: the adaptive threshold against its closed form, and a retry that
// recovers a scan whose first alignment (from a guess 5 m off) a strict check rejects,
// against the known transform of a synthetic room.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lidar/synthetic_scene.h"
#include "lion/estimator/robust_registration.h"
#include "lion/lidar/voxel_grid.h"

namespace lion {
namespace {

std::unique_ptr<PreprocessedCloud> makeCloud(const std::vector<Vec3>& pts) {
  return std::make_unique<PreprocessedCloud>(voxelGridDownsample(pts, 0.2).points, 10, 1e-3);
}

TEST(RobustRegistration, AdaptiveThresholdIsThreeSigmaOfTheDeviationsClamped) {
  RegistrationConfig c;
  c.adaptive_range = 30.0;
  c.adaptive_max_distance = 4.0;
  RobustRegistration reg(c, 1.0);
  EXPECT_DOUBLE_EQ(reg.threshold(), 1.0);  // nothing seen yet: the floor
  // Translation-only deviations of 0.6 and 0.8 m: sigma = sqrt((0.36 + 0.64) / 2).
  reg.addDeviation(Pose::Identity(), makePose(Mat3::Identity(), Vec3(0.6, 0.0, 0.0)));
  reg.addDeviation(Pose::Identity(), makePose(Mat3::Identity(), Vec3(0.0, 0.8, 0.0)));
  EXPECT_NEAR(reg.threshold(), 3.0 * std::sqrt(0.5), 1e-12);
  // A rotation deviation counts as the chord at adaptive_range: 2 * 30 * sin(0.05 / 2).
  const Pose rot = makePose(Eigen::AngleAxisd(0.05, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero());
  EXPECT_NEAR(reg.modelDeviation(Pose::Identity(), rot), 60.0 * std::sin(0.025), 1e-12);
  // Large deviations hit the ceiling; small ones stay at the floor.
  RobustRegistration big(c, 1.0), small(c, 1.0);
  big.addDeviation(Pose::Identity(), makePose(Mat3::Identity(), Vec3(5.0, 0.0, 0.0)));
  small.addDeviation(Pose::Identity(), makePose(Mat3::Identity(), Vec3(0.05, 0.0, 0.0)));
  EXPECT_DOUBLE_EQ(big.threshold(), 4.0);
  EXPECT_DOUBLE_EQ(small.threshold(), 1.0);
  c.adaptive_threshold = false;
  RobustRegistration fixed(c, 1.0);
  fixed.addDeviation(Pose::Identity(), makePose(Mat3::Identity(), Vec3(5.0, 0.0, 0.0)));
  EXPECT_DOUBLE_EQ(fixed.threshold(), 1.0);
}

struct RoomPair {
  std::unique_ptr<PreprocessedCloud> target, source;
  Pose T_true;
};

RoomPair roomPair() {
  RoomPair p;
  const std::vector<Vec3> p_W = test::samplePoints(test::structuredRoom(), 40000, 3, 0.002);
  p.T_true = makePose(Eigen::AngleAxisd(0.03, Vec3::UnitZ()).toRotationMatrix(), Vec3(0.12, -0.05, 0.0));
  p.target = makeCloud(p_W);
  p.source = makeCloud(test::transformPoints(p.T_true.inverse(), p_W));
  return p;
}

TEST(RobustRegistration, RetryFromTheAlternativeGuessRecoversABadGuess) {
  const RoomPair room = roomPair();
  GicpConfig gc;
  Gicp gicp(gc);
  RegistrationConfig c;
  RobustRegistration reg(c, gc.max_correspondence_distance);
  const auto align = [&](const Pose& g) { return gicp.align(*room.target, *room.source, g); };
  // Strict check: 90 % of the source points must find a correspondence.
  const auto check = [&](const GicpResult& r) {
    LidarCheck lc;
    lc.inliers = r.num_inliers;
    if (static_cast<double>(r.num_inliers) < 0.9 * static_cast<double>(room.source->size())) {
      lc.rejection = LidarRejection::kTooFewInliers;
    } else {
      lc.measurement = LidarMeasurement{r.T_target_source, r.H};
    }
    return lc;
  };
  // A constant-velocity guess 5 m off along the room (the robot stopped): the walls are out
  // of reach of a 1 m threshold, the first alignment keeps only floor and ceiling.
  const Pose bad = room.T_true * makePose(Mat3::Identity(), Vec3(5.0, 0.0, 0.0));
  const GicpResult first = align(bad);
  ASSERT_FALSE(check(first).measurement) << "the first alignment must fail for this test to mean anything";
  const RegistrationResult r = reg.align(gicp, bad, {Pose::Identity()}, align, check);
  ASSERT_EQ(r.outcome, RegistrationOutcome::kRecovered);
  EXPECT_GT(r.attempts, 1);
  EXPECT_LT(boxMinus(room.T_true, r.gicp.T_target_source).tail<3>().norm(), 0.01);
  EXPECT_LT(boxMinus(room.T_true, r.gicp.T_target_source).head<3>().norm(), 0.002);
  // Without retries the same scan fails.
  c.retry = false;
  RobustRegistration no_retry(c, gc.max_correspondence_distance);
  EXPECT_EQ(no_retry.align(gicp, bad, {Pose::Identity()}, align, check).outcome, RegistrationOutcome::kFailed);
}

TEST(RobustRegistration, GoodGuessIsAcceptedAtTheFirstTry) {
  const RoomPair room = roomPair();
  GicpConfig gc;
  Gicp gicp(gc);
  RobustRegistration reg(RegistrationConfig{}, gc.max_correspondence_distance);
  const auto align = [&](const Pose& g) { return gicp.align(*room.target, *room.source, g); };
  const auto check = [&](const GicpResult& r) {
    LidarCheck lc;
    lc.measurement = LidarMeasurement{r.T_target_source, r.H};
    return lc;
  };
  const RegistrationResult r = reg.align(gicp, Pose::Identity(), {}, align, check);
  EXPECT_EQ(r.outcome, RegistrationOutcome::kFirstTry);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_DOUBLE_EQ(r.threshold, gc.max_correspondence_distance);
  EXPECT_LT(boxMinus(room.T_true, r.gicp.T_target_source).tail<3>().norm(), 0.01);
}

}  // namespace
}  // namespace lion
