// Long-baseline links: when a link is due, which keyframe it reaches back to, and GICP
// with the acceptance checks on a synthetic room with a known relative pose.
#include <gtest/gtest.h>

#include <memory>

#include "lidar/synthetic_scene.h"
#include "lion/estimator/long_baseline_links.h"
#include "lion/lidar/voxel_grid.h"

namespace lion {
namespace {

PreprocessedCloudPtr makeCloud(const std::vector<Vec3>& pts) {
  return std::make_shared<const PreprocessedCloud>(voxelGridDownsample(pts, 0.2).points, 10, 1e-3);
}

LongBaselineConfig linkConfig(int keyframes, int every) {
  LongBaselineConfig o;
  o.keyframes = keyframes;
  o.every = every;
  return o;
}

struct Fixture {
  GicpConfig gicp_config;
  Gicp gicp{gicp_config};
  FixedLagSmoother smoother{SmootherConfig{}, ExtrinsicsConfig{}, Vec3(0.0, 0.0, -9.81)};
  LidarAcceptance acceptance{LidarAcceptanceConfig{}, DegeneracyConfig{}};
  const std::vector<test::Rect> room = test::structuredRoom();
  PreprocessedCloudPtr target = makeCloud(test::samplePoints(room, 20000, 1, 0.002));
  /// The true pose of the current scan's lidar in the target's (identity at t_from).
  Pose T_from_curr = makePose(expSO3(Vec3(0.0, 0.02, 0.1)), Vec3(0.6, -0.3, 0.05));
  PreprocessedCloudPtr current = makeCloud(test::transformPoints(T_from_curr.inverse(), test::samplePoints(room, 20000, 2, 0.002)));
  /// The previous keyframe's body pose (in W = the target keyframe's frame).
  Pose T_W_Bprev = makePose(expSO3(Vec3(0.0, 0.0, 0.05)), Vec3(0.3, -0.1, 0.0));

  void startWindowAt(double t) {
    NavState x;
    x.t = t;
    smoother.initialize(x, ImuBias{});
  }
  LongBaselineLinks::Result link(const LongBaselineLinks& links, std::size_t keyframe_number) const {
    // T_Lprev_Lcurr consistent with the truth: the guess is exact.
    const Pose T_prev_curr = T_W_Bprev.inverse() * T_from_curr;
    return links.link(*current, T_prev_curr, keyframe_number, smoother, T_W_Bprev, Pose::Identity(), gicp, acceptance);
  }
};

TEST(LongBaselineLinks, LinksToTheKeyframeThatManyBackWithTheKnownPose) {
  Fixture fx;
  fx.startWindowAt(1.0);
  LongBaselineLinks links(linkConfig(2, 1), 10.0, 5.0);
  links.add(1.0, fx.target);
  EXPECT_FALSE(fx.link(links, 2).link);  // one cloud kept: not yet two keyframes back
  links.add(1.1, fx.current);  // (the previous keyframe's cloud; not aligned against)
  const LongBaselineLinks::Result r = fx.link(links, 3);
  ASSERT_TRUE(r.link);
  EXPECT_FALSE(r.rejected);
  EXPECT_EQ(r.link->t_from, 1.0);
  EXPECT_LT(test::translationError(r.link->measurement.T_Lprev_Lcurr, fx.T_from_curr), 0.01);
  EXPECT_LT(test::rotationErrorDeg(r.link->measurement.T_Lprev_Lcurr, fx.T_from_curr), 0.1);
  // A third cloud pushes the first out: the link would reach t = 1.1, not in the window.
  links.add(1.2, fx.current);
  EXPECT_EQ(links.size(), 2u);
  const LongBaselineLinks::Result gone = fx.link(links, 4);
  EXPECT_FALSE(gone.link);
  EXPECT_FALSE(gone.rejected);
  links.clear();
  EXPECT_EQ(links.size(), 0u);
}

TEST(LongBaselineLinks, OnlyEveryNthKeyframeAndOffBelowTwo) {
  Fixture fx;
  fx.startWindowAt(1.0);
  LongBaselineLinks every2(linkConfig(2, 2), 10.0, 5.0);
  every2.add(1.0, fx.target);
  every2.add(1.1, fx.current);
  EXPECT_FALSE(fx.link(every2, 3).link);
  EXPECT_TRUE(fx.link(every2, 4).link);
  LongBaselineLinks off(linkConfig(1, 1), 10.0, 5.0);
  off.add(1.0, fx.target);
  EXPECT_EQ(off.size(), 1u);
  EXPECT_FALSE(fx.link(off, 2).link);
}

TEST(LongBaselineLinks, AFailedAlignmentIsRejected) {
  Fixture fx;
  fx.startWindowAt(1.0);
  LongBaselineLinks links(linkConfig(2, 1), 10.0, 5.0);
  // A small box 50 m away: no correspondences for the room.
  links.add(1.0, makeCloud(test::samplePoints(test::boxFaces(Vec3(50, 50, 0), Vec3(51, 51, 1)), 5000, 3)));
  links.add(1.1, fx.current);
  const LongBaselineLinks::Result r = fx.link(links, 3);
  EXPECT_FALSE(r.link);
  EXPECT_TRUE(r.rejected);
}

}  // namespace
}  // namespace lion
