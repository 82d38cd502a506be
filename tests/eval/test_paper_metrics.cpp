// The paper's t(m), t(%), R(rad) and the final error against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "lion/eval/evaluate.h"

namespace lion {
namespace {

TEST(PaperMetrics, ScaledEstimateGivesAnalyticDrift) {
  // Estimate = ground truth scaled by 1.01 in x: error 0.01 x at every pose.
  const std::size_t n = 1001;
  const Trajectory gt = testing::straightLine(n, 0.1, 1.0);  // 100 m
  Trajectory est = gt;
  for (auto& p : est) p.T.translation().x() *= 1.01;
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  double sum2 = 0.0;
  for (const auto& p : gt) sum2 += std::pow(0.01 * p.T.translation().x(), 2);
  const double t_m = std::sqrt(sum2 / static_cast<double>(n));
  EXPECT_NEAR(r.paper.t_m, t_m, 1e-9);
  EXPECT_NEAR(r.paper.path_length, 100.0, 1e-9);
  EXPECT_NEAR(r.paper.t_percent, 100.0 * t_m / 100.0, 1e-9);
  // Continuum limit: RMSE of 0.01 x over [0, L] is 0.01 L / sqrt(3) -> t(%) = 1/sqrt(3).
  EXPECT_NEAR(r.paper.t_percent, 100.0 / std::sqrt(3.0) / 100.0, 2e-3);
  EXPECT_NEAR(r.paper.final_position_error, 1.0, 1e-9);
  EXPECT_NEAR(r.paper.R_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.paper.duration, 100.0, 1e-9);
}

TEST(PaperMetrics, ConstantOffsetAfterAStep) {
  // The estimate jumps by d at pose k and keeps the offset: error |d| on N - k poses.
  const std::size_t n = 200, k = 50;
  const Trajectory gt = testing::circle(n, 0.1, 10.0, 0.2);
  Trajectory est = gt;
  const Vec3 d(0.3, -0.4, 1.2);  // |d| = 1.3
  for (std::size_t i = k; i < n; ++i) est[i].T.translation() += d;
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  EXPECT_NEAR(r.paper.t_m, 1.3 * std::sqrt(static_cast<double>(n - k) / n), 1e-9);
  EXPECT_NEAR(r.paper.final_position_error, 1.3, 1e-9);
  EXPECT_NEAR(r.paper.R_rad, 0.0, 1e-9);
  EXPECT_EQ(r.paper.position_errors.count, n);
  EXPECT_NEAR(r.paper.position_errors.max, 1.3, 1e-9);
}

TEST(PaperMetrics, InvariantToAGlobalTransformOfTheEstimate) {
  // Same motion expressed in another odometry frame: everything is zero.
  const Trajectory gt = testing::circle(300, 0.1, 8.0, 0.25);
  const Pose T_other_W = makePose(expSO3(Vec3(0.2, -0.1, 2.0)), Vec3(5.0, -3.0, 1.0));
  Trajectory est = gt;
  for (auto& p : est) p.T = T_other_W * p.T;
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  EXPECT_LT(r.paper.t_m, 1e-9);
  EXPECT_LT(r.paper.R_rad, 1e-9);
  EXPECT_LT(r.ate.translation.rmse, 1e-9);
  EXPECT_LT(r.rpe.translation.max, 1e-9);
}

TEST(PaperMetrics, InitialHeadingErrorOfThePositions) {
  // Positions rotated by theta about the start (attitude right): error 2 sin(theta/2) x.
  const double theta = 0.1;
  const std::size_t n = 501;
  const Trajectory gt = testing::straightLine(n, 0.1, 1.0);
  Trajectory est = gt;
  for (auto& p : est) p.T.translation() = expSO3(Vec3(0, 0, theta)) * p.T.translation();
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  double sum2 = 0.0;
  for (const auto& p : gt) sum2 += std::pow(2.0 * std::sin(theta / 2) * p.T.translation().x(), 2);
  EXPECT_NEAR(r.paper.t_m, std::sqrt(sum2 / n), 1e-9);
  EXPECT_NEAR(r.paper.final_position_error, 2.0 * std::sin(theta / 2) * 50.0, 1e-9);
  // Umeyama turns the positions back: no translation error, but now every attitude is off by theta.
  EXPECT_LT(r.ate.translation.rmse, 1e-9);
  EXPECT_NEAR(r.ate.rotation.rmse, theta, 1e-9);
}

TEST(PaperMetrics, KnownAttitudeDrift) {
  // Attitude drifts in yaw at w [rad/s], positions exact: R(rad) = w * RMS(t - t0).
  const double w = 0.002;
  const std::size_t n = 400;
  const Trajectory gt = testing::circle(n, 0.1, 6.0, 0.3);
  Trajectory est = gt;
  double sum2 = 0.0;
  for (auto& p : est) {
    const double s = p.t - gt.front().t;
    p.T.linear() = p.T.linear() * expSO3(Vec3(0, 0, w * s));
    sum2 += (w * s) * (w * s);
  }
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  EXPECT_NEAR(r.paper.R_rad, std::sqrt(sum2 / n), 1e-9);
  EXPECT_LT(r.paper.t_m, 1e-9);
}

TEST(PaperMetrics, PaperTableCheck) {
  // The check of t(%) in docs/modules/eval.md: Track A Run 1, 56.92 m over 685 m is 8.31 %.
  const Trajectory gt = testing::straightLine(686, 1.0, 1.0);  // 685 m
  Trajectory est = gt;
  for (auto& p : est) p.T.translation().y() += (p.t > gt.front().t ? 56.92 : 0.0);
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  EXPECT_NEAR(r.paper.path_length, 685.0, 1e-9);
  EXPECT_NEAR(r.paper.t_m, 56.92 * std::sqrt(685.0 / 686.0), 1e-9);
  EXPECT_NEAR(r.paper.t_percent, 8.31, 0.01);
}

}  // namespace
}  // namespace lion
