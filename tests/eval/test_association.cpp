// Association by timestamp: tolerance, interpolation, gaps, unsorted input, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fixtures.h"
#include "lion/eval/association.h"
#include "lion/eval/eval_error.h"

namespace lion {
namespace {

Trajectory shifted(const Trajectory& tr, double dt) {
  Trajectory out = tr;
  for (auto& p : out) p.t += dt;
  return out;
}

TEST(Association, NearestWithinTolerance) {
  const Trajectory gt = testing::straightLine(50, 0.1, 1.0);
  EvalConfig cfg;
  cfg.interpolate = false;
  cfg.max_time_difference = 0.01;
  // 5 ms late: every estimate pose pairs with the ground-truth pose 5 ms before it.
  const Association a = associate(gt, shifted(gt, 0.005), cfg);
  ASSERT_EQ(a.pairs.size(), 50u);
  EXPECT_EQ(a.interpolated, 0u);
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    EXPECT_NEAR(a.pairs[i].T_W_gt.translation().x(), gt[i].T.translation().x(), 1e-12);
  }
  // 20 ms late is beyond the 10 ms tolerance: nothing associates, a clear error.
  try {
    associate(gt, shifted(gt, 0.02), cfg);
    FAIL() << "expected EvalError";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("within"), std::string::npos) << e.what();
  }
}

TEST(Association, InterpolatesDenseGroundTruth) {
  const Trajectory gt = testing::circle(100, 0.1, 5.0, 0.3);
  Trajectory est = shifted(gt, 0.05);  // half-way between ground-truth samples
  EvalConfig cfg;
  const Association a = associate(gt, est, cfg);
  EXPECT_EQ(a.pairs.size(), 99u);   // the last estimate is past the ground truth's end
  EXPECT_EQ(a.interpolated, 99u);
  EXPECT_EQ(a.unmatched, 1u);
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    const Pose expected = interpolatePose(gt[i].T, gt[i + 1].T, 0.5);
    EXPECT_LT((a.pairs[i].T_W_gt.translation() - expected.translation()).norm(), 1e-9);
    EXPECT_LT(rotationAngleBetween(a.pairs[i].T_W_gt.linear(), expected.linear()), 1e-9);
    // Closed form for the yaw of the circle: w * (t - t0).
    EXPECT_NEAR(logSO3(a.pairs[i].T_W_gt.linear()).z(), 0.3 * (a.pairs[i].t - 50.0), 1e-9);
  }
}

TEST(Association, NoInterpolationAcrossGaps) {
  Trajectory gt = testing::straightLine(40, 0.1, 1.0);
  gt.erase(gt.begin() + 10, gt.begin() + 30);  // a 2.1 s hole
  const Trajectory est = shifted(testing::straightLine(40, 0.1, 1.0), 0.05);
  EvalConfig cfg;
  cfg.max_interpolation_gap = 0.25;
  const Association a = associate(gt, est, cfg);
  // Interpolated inside both dense parts (9 + 9), the estimates inside the hole and the
  // last one past the end are left out.
  EXPECT_EQ(a.pairs.size(), 18u);
  EXPECT_EQ(a.unmatched, 22u);
  for (const auto& p : a.pairs) EXPECT_NEAR(p.T_W_gt.translation().x(), p.t - 100.0, 1e-9);
}

TEST(Association, UnsortedAndDuplicatedInput) {
  const Trajectory gt = testing::straightLine(30, 0.1, 2.0);
  Trajectory est = shifted(gt, 0.002);
  est.push_back(est[5]);  // a repeated stamp
  std::mt19937 rng(3);
  std::shuffle(est.begin(), est.end(), rng);
  Trajectory gt_shuffled = gt;
  std::shuffle(gt_shuffled.begin(), gt_shuffled.end(), rng);
  const Association a = associate(gt_shuffled, est, EvalConfig{});
  ASSERT_EQ(a.pairs.size(), 30u);
  for (std::size_t i = 1; i < a.pairs.size(); ++i) EXPECT_GT(a.pairs[i].t, a.pairs[i - 1].t);
}

TEST(Association, ClearErrors) {
  const Trajectory gt = testing::straightLine(30, 0.1, 1.0);
  EXPECT_THROW(associate({}, gt, EvalConfig{}), EvalError);
  EXPECT_THROW(associate(gt, {}, EvalConfig{}), EvalError);
  try {
    associate(gt, shifted(gt, 1000.0), EvalConfig{});
    FAIL() << "expected EvalError";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("do not overlap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lion
