// ATE (Umeyama), RPE over a distance and KITTI drift against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures.h"
#include "lion/eval/alignment.h"
#include "lion/eval/eval_error.h"
#include "lion/eval/evaluate.h"

namespace lion {
namespace {

TEST(Ate, UmeyamaRecoversAKnownSE3) {
  const Trajectory gt = testing::circle(300, 0.1, 7.0, 0.2);
  const Pose T_gt_est = makePose(expSO3(Vec3(0.3, -0.2, 1.1)), Vec3(1.0, 2.0, -3.0));
  Trajectory est = gt;
  for (auto& p : est) p.T = T_gt_est.inverse() * p.T;
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  EXPECT_LT((r.ate.T_gt_est.matrix() - T_gt_est.matrix()).norm(), 1e-9);
  EXPECT_LT(r.ate.translation.rmse, 1e-9);
  EXPECT_LT(r.ate.rotation.rmse, 1e-9);
}

TEST(Ate, UmeyamaWithNoiseIsCloseAndBetterThanTruth) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<Vec3> src, dst;
  const Pose T = makePose(expSO3(Vec3(-0.5, 0.1, 0.4)), Vec3(-2.0, 0.5, 4.0));
  for (const auto& p : testing::circle(500, 0.1, 7.0, 0.2)) {
    src.push_back(p.T.translation());
    dst.push_back(T * p.T.translation() + Vec3(noise(rng), noise(rng), noise(rng)));
  }
  const Pose A = alignUmeyamaSE3(src, dst);
  EXPECT_LT(rotationAngleBetween(A.linear(), T.linear()), 0.01);
  EXPECT_LT((A.translation() - T.translation()).norm(), 0.02);
  double cost_fit = 0.0, cost_true = 0.0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    cost_fit += (dst[i] - A * src[i]).squaredNorm();
    cost_true += (dst[i] - T * src[i]).squaredNorm();
  }
  EXPECT_LE(cost_fit, cost_true);  // the least-squares optimum
  EXPECT_THROW(alignUmeyamaSE3({Vec3::Zero(), Vec3::UnitX()}, {Vec3::Zero(), Vec3::UnitX()}), EvalError);
}

// A straight path: positions cannot fix the alignment's rotation about the line. The ATE
// flags it (a circle does not), and the translation stays exact.
TEST(Ate, FlagsAStraightPathWhoseRotationIsNotDetermined) {
  Trajectory gt, est;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.1 * i;
    const Pose T_W_B = makePose(expSO3(Vec3(0.0, 0.0, 0.0)), Vec3(0.5 * t, 0.0, 0.0));
    gt.push_back({t, T_W_B});
    est.push_back({t, makePose(expSO3(Vec3(1e-3 * std::sin(t), 0.0, 0.0)), T_W_B.translation())});
  }
  const EvalResult line = evaluate(gt, est, EvalConfig{});
  EXPECT_FALSE(line.ate.rotation_determined);
  EXPECT_LT(line.ate.path_spread_ratio, 1e-6);
  EXPECT_LT(line.ate.translation.rmse, 1e-9);
  const Trajectory circle = testing::circle(300, 0.1, 7.0, 0.2);
  const EvalResult round = evaluate(circle, circle, EvalConfig{});
  EXPECT_TRUE(round.ate.rotation_determined);
  EXPECT_GT(round.ate.path_spread_ratio, 0.5);
}

TEST(Alignment, Rigid2DRecoversYawAndShift) {
  std::vector<Vec3> src, dst;
  const double yaw = -0.7;
  const Mat3 R = expSO3(Vec3(0, 0, yaw));
  for (const auto& p : testing::circle(100, 0.1, 5.0, 0.3)) {
    src.push_back(p.T.translation());
    Vec3 q = R * p.T.translation() + Vec3(3.0, -1.0, 0.0);
    q.z() = 10.0;  // heights are ignored
    dst.push_back(q);
  }
  const Pose A = alignRigid2D(src, dst);
  EXPECT_NEAR(logSO3(A.linear()).z(), yaw, 1e-9);
  EXPECT_NEAR(A.translation().x(), 3.0, 1e-9);
  EXPECT_NEAR(A.translation().y(), -1.0, 1e-9);
  EXPECT_EQ(A.translation().z(), 0.0);
}

TEST(Rpe, KnownPerStepError) {
  // Estimate increments = ground-truth increments followed by a fixed error E:
  // P_{i+1} = P_i (Q_i^-1 Q_{i+1}) E, so the RPE of consecutive poses is E exactly.
  const Trajectory gt = testing::circle(200, 0.1, 5.0, 0.3);
  const Pose E = makePose(expSO3(Vec3(0.001, -0.002, 0.003)), Vec3(0.01, 0.002, -0.004));
  Trajectory est = gt;
  for (std::size_t i = 1; i < est.size(); ++i) est[i].T = est[i - 1].T * (gt[i - 1].T.inverse() * gt[i].T) * E;
  EvalConfig cfg;
  cfg.rpe_delta = 0.01;  // shorter than one step (0.15 m): every consecutive pair
  const EvalResult r = evaluate(gt, est, cfg);
  EXPECT_EQ(r.rpe.translation.count, 198u);  // evo keeps indices 1..199: 198 consecutive pairs
  EXPECT_NEAR(r.rpe.translation.rmse, E.translation().norm(), 1e-9);
  EXPECT_NEAR(r.rpe.translation.max, E.translation().norm(), 1e-9);
  EXPECT_NEAR(r.rpe.rotation.mean, logSO3(E.linear()).norm(), 1e-9);
}

TEST(Rpe, DistanceDeltaOnAScaledLine) {
  // Scaled by 1.01 along x: every pair 10 m apart has 0.1 m of error.
  const Trajectory gt = testing::straightLine(1001, 0.1, 1.0);  // 0.1 m steps
  Trajectory est = gt;
  for (auto& p : est) p.T.translation().x() *= 1.01;
  EvalConfig cfg;
  cfg.rpe_delta = 10.0;
  const EvalResult r = evaluate(gt, est, cfg);
  // Pairs 10 m (or one step more, by rounding of the summed path) apart.
  EXPECT_GE(r.rpe.translation.count, 8u);
  EXPECT_LE(r.rpe.translation.count, 10u);
  EXPECT_NEAR(r.rpe.translation.mean, 0.1, 0.0011);
  EXPECT_LT(r.rpe.rotation.max, 1e-12);
  // A delta longer than the run: no pairs, reported as such.
  cfg.rpe_delta = 1000.0;
  EXPECT_EQ(evaluate(gt, est, cfg).rpe.translation.count, 0u);
}

TEST(Kitti, ScaledLineHasOnePercentDrift) {
  const Trajectory gt = testing::straightLine(8201, 0.1, 1.0);  // 820 m in 820 s
  Trajectory est = gt;
  for (auto& p : est) p.T.translation().x() *= 1.01;
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  ASSERT_TRUE(r.kitti.valid);
  ASSERT_EQ(r.kitti.per_length.size(), 8u);
  // Segments end one step past L (first pose further than L): error 0.01 (L + 0.1) / L.
  EXPECT_NEAR(r.kitti.t_percent, 1.0, 1.0 * 0.1 / 100.0 + 1e-9);
  EXPECT_LT(r.kitti.r_deg_per_m, 1e-12);
  // One segment start per second; a segment of length L needs L m of path after its start.
  EXPECT_EQ(r.kitti.per_length.front().segments, 720u);
  EXPECT_EQ(r.kitti.per_length.back().segments, 20u);
}

TEST(Kitti, YawDriftPerMetre) {
  // Attitude drifts by k rad per metre travelled, positions exact: r_err = k d / L.
  const double k = 1e-4;
  const Trajectory gt = testing::straightLine(3001, 0.5, 0.5);  // 0.25 m steps, 750 m
  Trajectory est = gt;
  for (auto& p : est) p.T.linear() = expSO3(Vec3(0, 0, k * p.T.translation().x()));
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  ASSERT_TRUE(r.kitti.valid);
  EXPECT_EQ(r.kitti.per_length.size(), 7u);  // 800 m is longer than the run
  EXPECT_NEAR(r.kitti.r_deg_per_m, k * 180.0 / M_PI, k * 180.0 / M_PI * 0.25 / 100.0 + 1e-12);
}

TEST(Kitti, ShortRunIsNotValid) {
  const Trajectory gt = testing::straightLine(500, 0.1, 1.0);  // 50 m
  const EvalResult r = evaluate(gt, gt, EvalConfig{});
  EXPECT_FALSE(r.kitti.valid);
  EXPECT_EQ(r.kitti.segments, 0u);
  const std::string table = formatEvalTable(r);
  EXPECT_NE(table.find("shorter than the shortest segment"), std::string::npos);
}

TEST(Format, JsonAndTableAreDeterministicAndComplete) {
  const Trajectory gt = testing::circle(300, 0.1, 5.0, 0.3);
  Trajectory est = gt;
  for (auto& p : est) p.T.translation().x() += 0.001 * (p.t - 50.0);
  const EvalResult r = evaluate(gt, est, EvalConfig{});
  const std::string json = evalResultToJson(r);
  EXPECT_EQ(json, evalResultToJson(evaluate(gt, est, EvalConfig{})));
  for (const char* key : {"\"t_m\"", "\"t_percent\"", "\"R_rad\"", "\"final_position_error_m\"", "\"ate\"",
                          "\"rpe\"", "\"kitti\"", "\"path_length_m\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  char expect[64];
  std::snprintf(expect, sizeof(expect), "\"t_m\": %.9g", r.paper.t_m);
  EXPECT_NE(json.find(expect), std::string::npos) << json;
  EXPECT_NE(formatEvalTable(r).find("t (drift)"), std::string::npos);
}

}  // namespace
}  // namespace lion
