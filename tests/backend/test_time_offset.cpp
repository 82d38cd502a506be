// The lidar-IMU time offset (lidar_time_offset_factor.h): the factors' Jacobians (td's
// column included) against central differences, their first-order body motion against the
// analytic trajectory, and the smoother estimating td from lidar poses taken td late.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "jacobian_check.h"
#include "lion/backend/fixed_lag_smoother.h"
#include "lion/backend/lidar_time_offset_factor.h"
#include "synthetic.h"

namespace lion {
namespace {

constexpr BlockShape kPose{BlockType::kPose, 7};
constexpr BlockShape kSb{BlockType::kVector, 9};
constexpr BlockShape kTd{BlockType::kVector, 1};

void randomPose(std::mt19937& rng, double* x) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  poseToParams(makePose(expSO3(2.0 * Vec3(u(rng), u(rng), u(rng))), 3.0 * Vec3(u(rng), u(rng), u(rng))), x);
}

void randomSpeedBias(std::mt19937& rng, double* sb) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 9; ++k) sb[k] = (k < 3 ? 2.0 : 0.1) * u(rng);
}

KeyframeClock randomClock(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return {0.03 * u(rng), 1.5 * Vec3(u(rng), u(rng), u(rng))};
}

Mat6 randomInformation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 6, 6> A;
  for (int k = 0; k < 36; ++k) A.data()[k] = u(rng);
  return A * A.transpose() + Mat6::Identity();
}

TEST(LidarTimeOffsetFactor, JacobiansMatchNumerical) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    double pi[7], pj[7], sbi[9], sbj[9], ext[7], meas[7], td[1] = {0.05 * u(rng)};
    randomPose(rng, pi);
    randomPose(rng, pj);
    randomPose(rng, ext);
    randomPose(rng, meas);
    randomSpeedBias(rng, sbi);
    randomSpeedBias(rng, sbj);
    const auto rel = makeLidarFactorWithTimeOffset(paramsToPose(meas), randomInformation(rng), randomClock(rng),
                                                   randomClock(rng));
    const FactorRef fr{rel.get(), {pi, sbi, pj, sbj, ext, td}, {kPose, kSb, kPose, kSb, kPose, kTd}};
    EXPECT_LT(test::maxJacobianError(fr), 1e-6) << "relative, trial " << trial;
    const auto map = makeLidarMapFactorWithTimeOffset(paramsToPose(meas), randomInformation(rng), randomClock(rng));
    const FactorRef fm{map.get(), {pj, sbj, ext, td}, {kPose, kSb, kPose, kTd}};
    EXPECT_LT(test::maxJacobianError(fm), 1e-6) << "map, trial " << trial;
  }
}

// td's Jacobian at td = the offset applied (dt = 0, where the factor is linearized in
// practice): the body moves with [omega; v], so d(residual)/d(td) is the whitened twist.
TEST(LidarTimeOffsetFactor, TimeOffsetJacobianIsTheBodyTwistAtZeroShift) {
  const Pose T_W_B = makePose(expSO3(Vec3(0.1, -0.2, 0.7)), Vec3(1.0, 2.0, 0.5));
  const Vec3 v_W(0.8, -0.3, 0.1), gyro(0.2, -0.4, 1.1), b_g(0.01, 0.02, -0.01);
  double pose[7], sb[9], ext[7], td[1] = {0.012};
  poseToParams(T_W_B, pose);
  poseToParams(Pose::Identity(), ext);
  Eigen::Map<Eigen::Matrix<double, 9, 1>>(sb) << v_W, Vec3::Zero(), b_g;
  const auto cost = makeLidarMapFactorWithTimeOffset(T_W_B, Mat6::Identity(), {0.012, gyro});
  const double* params[] = {pose, sb, ext, td};
  Vec6 r;
  double J_pose[42], J_sb[54], J_ext[42], J_td[6];
  double* jac[] = {J_pose, J_sb, J_ext, J_td};
  ASSERT_TRUE(cost->Evaluate(params, r.data(), jac));
  EXPECT_LT(r.norm(), 1e-12);
  Vec6 expected;
  expected << gyro - b_g, T_W_B.linear().transpose() * v_W;  // [rot; trans] of T_meas^-1 T_pred, in L = B
  EXPECT_LT((Eigen::Map<const Vec6>(J_td) - expected).cwiseAbs().maxCoeff(), 1e-9);
}

// The first-order motion against the analytic trajectory: a lidar pose taken 20 ms after
// the keyframe time is matched by td = 20 ms to within the second-order term.
TEST(LidarTimeOffsetFactor, FirstOrderMotionMatchesTheTrajectory) {
  const test::AnalyticTrajectory traj;
  const Pose T_B_L = makePose(expSO3(Vec3(0.0, 0.1, 1.5)), Vec3(0.1, 0.2, 0.3));
  const double td_true = 0.02;
  for (double t : {1.0, 2.5, 4.0}) {
    double pose[7], sb[9], ext[7];
    poseToParams(traj.T_W_B(t), pose);
    poseToParams(T_B_L, ext);
    Eigen::Map<Eigen::Matrix<double, 9, 1>>(sb) << traj.v_W(t), Vec3::Zero(), Vec3::Zero();
    Mat6 info = Mat6::Identity();
    const auto cost = makeLidarMapFactorWithTimeOffset(traj.T_W_B(t + td_true) * T_B_L, info, {0.0, traj.omega_B(t)});
    auto residualAt = [&](double td) {
      double tdp[1] = {td};
      const double* params[] = {pose, sb, ext, tdp};
      Vec6 r;
      cost->Evaluate(params, r.data(), nullptr);
      return r.norm();
    };
    EXPECT_LT(residualAt(td_true), 5e-4) << t;  // |a| td^2 / 2 ~ 1e-4 m, |omega_dot| td^2 / 2 ~ 1e-4 rad
    EXPECT_GT(residualAt(0.0), 10.0 * residualAt(td_true)) << t;
  }
}

/// Runs the smoother over the analytic trajectory with lidar poses taken td_true after each
/// keyframe time (scan stamps td_true early: t_imu = t_stamp + td_true), relative or
/// absolute (map) factors; returns the estimate and its sigma after `duration`.
struct TimeOffsetRun {
  double td = 0.0, sigma = 0.0;
  bool sigma_valid = false;
};

TimeOffsetRun estimateTimeOffset(bool map_factors, bool noise, double td_true, double duration = 10.0) {
  test::ImuSimulator imu;
  const Pose T_B_L = makePose(expSO3(Vec3(0.02, -0.03, 1.57)), Vec3(0.15, 0.1, 0.25));
  ExtrinsicsConfig e;
  e.T_B_L = PoseConfig::fromPose(T_B_L);
  e.estimate_time_offset = true;
  e.time_offset_sigma = 0.05;
  SmootherConfig sc;
  FixedLagSmoother s(sc, e, imu.g_W);
  const double sr = 1e-3, st = 2e-3;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  auto perturb = [&](const Pose& T) {
    if (!noise) return T;
    Vec6 xi;
    for (int k = 0; k < 6; ++k) xi[k] = (k < 3 ? sr : st) * n(rng);
    return Pose(T * expSE3(xi));
  };
  Mat6 info = Mat6::Zero();
  info.diagonal() << Vec3::Constant(1.0 / (sr * sr)), Vec3::Constant(1.0 / (st * st));
  auto clockAt = [&](double t) { return KeyframeClock{0.0, imu.traj.omega_B(t)}; };
  s.initialize(imu.traj.state(0.0), ImuBias{}, {}, clockAt(0.0));
  TimeOffsetRun out;
  const double dt = 0.1;
  for (int k = 1; k <= static_cast<int>(std::lround(duration / dt)); ++k) {
    const double t0 = (k - 1) * dt, t1 = k * dt;
    const Preintegration pre = imu.preintegrate(t0, t1, s.latest().bias);
    std::optional<LidarMeasurement> rel;
    std::optional<LidarMapMeasurement> map;
    if (map_factors) {
      map = LidarMapMeasurement{perturb(imu.traj.T_W_B(t1 + td_true) * T_B_L), info};
    } else {
      const Pose T = T_B_L.inverse() * imu.traj.T_W_B(t0 + td_true).inverse() * imu.traj.T_W_B(t1 + td_true) * T_B_L;
      rel = LidarMeasurement{perturb(T), info};
    }
    const SmootherResult r = s.addKeyframe(t1, pre, rel, std::nullopt, {}, map, clockAt(t1));
    EXPECT_TRUE(r.ok) << r.message;
    out.td = r.time_offset;
    if (r.time_offset_sigma_valid) {
      out.sigma = r.time_offset_sigma;
      out.sigma_valid = true;
    }
  }
  std::printf("%s factors, %s: td %.3f ms (true %.1f ms), sigma %.3f ms\n", map_factors ? "map" : "relative",
              noise ? "noisy" : "noiseless", 1e3 * out.td, 1e3 * td_true, 1e3 * out.sigma);
  return out;
}

// Relative poses see td only through the change of the body twist over a keyframe
// interval (T_Li_Lj over [t_i + td, t_j + td] against the IMU over [t_i, t_j]), absolute
// (map) poses through the twist itself: td is far weaker observed, the estimate stays
// consistent with its sigma.
TEST(Smoother, RelativeFactorsObserveTheTimeOffsetWeakly) {
  for (double td : {0.02, -0.03}) {
    const TimeOffsetRun rel = estimateTimeOffset(false, true, td);
    const TimeOffsetRun map = estimateTimeOffset(true, true, td);
    ASSERT_TRUE(rel.sigma_valid);
    ASSERT_TRUE(map.sigma_valid);
    EXPECT_LT(std::abs(rel.td - td), 3.0 * rel.sigma);
    EXPECT_LT(rel.sigma, 0.05);             // below the prior
    EXPECT_LT(map.sigma, 0.2 * rel.sigma);  // measured 3.2 against 32 ms
  }
}

TEST(Smoother, EstimatesTheTimeOffsetFromMapFactors) {
  for (double td : {0.02, -0.03}) {
    const TimeOffsetRun a = estimateTimeOffset(true, false, td);
    EXPECT_NEAR(a.td, td, 2e-4);
    const TimeOffsetRun b = estimateTimeOffset(true, true, td);
    EXPECT_NEAR(b.td, td, 1e-3);
    ASSERT_TRUE(b.sigma_valid);
    EXPECT_LT(std::abs(b.td - td), 4.0 * b.sigma);
  }
}

// Not estimated: no state, the configured value reported, and the lidar factors without td
// (the same result whatever time_offset_sigma says).
TEST(Smoother, FixedTimeOffsetIsNotEstimated) {
  test::ImuSimulator imu;
  auto run = [&](double sigma) {
    ExtrinsicsConfig e;
    e.time_offset = 0.004;
    e.time_offset_sigma = sigma;
    FixedLagSmoother s(SmootherConfig{}, e, imu.g_W);
    s.initialize(imu.traj.state(0.0), ImuBias{});
    SmootherResult r;
    for (int k = 1; k <= 20; ++k) {
      const double t0 = (k - 1) * 0.1, t1 = k * 0.1;
      r = s.addKeyframe(t1, imu.preintegrate(t0, t1, s.latest().bias),
                        test::relativeLidar(imu.traj, Pose::Identity(), t0, t1, 1e-3, 2e-3, nullptr));
    }
    return r;
  };
  const SmootherResult a = run(0.02), b = run(0.001);
  EXPECT_EQ(a.time_offset, 0.004);
  EXPECT_FALSE(a.time_offset_sigma_valid);
  EXPECT_TRUE(a.latest.state.T_W_B.matrix() == b.latest.state.T_W_B.matrix());
}

}  // namespace
}  // namespace lion
