// Static initialization: a tilted, yawed body at rest with noise and gyro bias; moving starts
// (vibration, rotation); too little data; wrong accelerometer scale; NaN samples.
#include <gtest/gtest.h>

#include <random>

#include "analytic_trajectory.h"
#include "lion/imu/static_init.h"

namespace lion {
namespace {

constexpr double kG = 9.81;

Mat3 rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

/// 200 Hz readings of a body at rest with attitude R_W_B plus white noise (std per sample).
std::vector<ImuSample> restingSamples(const Mat3& R_W_B, const Vec3& gyro_bias, double duration, double acc_std,
                                      double gyro_std, unsigned seed, double t0 = 10.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01;
  std::vector<ImuSample> out;
  const Vec3 f_B = R_W_B.transpose() * Vec3(0, 0, kG);
  for (int k = 0; k * 0.005 <= duration + 1e-12; ++k) {
    out.push_back(ImuSample{t0 + k * 0.005, f_B + acc_std * Vec3(n01(rng), n01(rng), n01(rng)),
                            gyro_bias + gyro_std * Vec3(n01(rng), n01(rng), n01(rng))});
  }
  return out;
}

TEST(StaticInit, RecoversTiltedGravityDirectionAndGyroBias) {
  const Mat3 R_true = rpy(0.25, -0.4, 1.1);
  const Vec3 bg(0.01, -0.02, 0.005);
  // Per-sample noise of the default densities at 200 Hz (density * sqrt(200)).
  const auto samples = restingSamples(R_true, bg, 1.2, 0.002 * std::sqrt(200.0), 0.0002 * std::sqrt(200.0), 1);
  const StaticInitResult r = estimateStaticInit(samples, InitConfig{}, kG);
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_TRUE(r.is_static);
  EXPECT_TRUE(r.accel_magnitude_ok);
  EXPECT_TRUE(r.message.empty()) << r.message;
  EXPECT_EQ(r.num_samples, samples.size());
  EXPECT_DOUBLE_EQ(r.t, samples.back().t);
  // Gravity direction: R_est^T e_z equals R_true^T e_z (the yaw of the truth is unobservable).
  const Vec3 up_est = r.R_W_B.transpose() * Vec3::UnitZ(), up_true = R_true.transpose() * Vec3::UnitZ();
  EXPECT_LT(std::acos(std::min(1.0, up_est.dot(up_true))), 1e-3);
  EXPECT_LT((r.gravity_B + kG * up_true).norm(), 1e-2);
  // Yaw 0, and roll/pitch those of the truth.
  EXPECT_NEAR(std::atan2(r.R_W_B(1, 0), r.R_W_B(0, 0)), 0.0, 1e-12);
  const Mat3 R_expected = rpy(0.25, -0.4, 0.0);
  EXPECT_LT(rotationAngleBetween(r.R_W_B, R_expected), 1e-3);
  // Gyro bias within a few standard errors (0.0028 / sqrt(241) = 1.8e-4 rad/s).
  EXPECT_LT((r.bias.gyro - bg).norm(), 6e-4);
  EXPECT_EQ(r.bias.acc, Vec3::Zero());
  EXPECT_EQ(r.state().t, r.t);
  EXPECT_TRUE(r.state().T_W_B.linear().isApprox(r.R_W_B));
}

TEST(StaticInit, GravityAlignedRotationCoversLargeTilts) {
  for (double roll : {-3.0, -1.5, 0.0, 0.7, 2.9}) {
    for (double pitch : {-1.5, -0.5, 0.0, 1.2}) {
      const Mat3 R = rpy(roll, pitch, 0.0);
      const Mat3 est = gravityAlignedRotation(R.transpose() * Vec3(0, 0, kG));
      EXPECT_LT(rotationAngleBetween(est, R), 1e-9) << roll << " " << pitch;
    }
  }
}

TEST(StaticInit, FlagsAMovingStartAndKeepsABestEffortGravity) {
  // Vibration along x: 1.5 m/s^2 at 2 Hz over whole periods, no rotation; tilted body.
  const Mat3 R = rpy(0.1, 0.2, 0.0);
  std::vector<ImuSample> shaking;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 0.005;
    const Vec3 a_W(1.5 * std::sin(2 * M_PI * 2.0 * t), 0.0, 0.0);
    shaking.push_back(ImuSample{t, R.transpose() * (a_W + Vec3(0, 0, kG)), Vec3::Zero()});
  }
  const StaticInitResult r = estimateStaticInit(shaking, InitConfig{}, kG);
  ASSERT_TRUE(r.valid);
  EXPECT_FALSE(r.is_static);
  EXPECT_GT(r.accel_std, 0.2);
  EXPECT_NE(r.message.find("moving start"), std::string::npos);
  EXPECT_LT(rotationAngleBetween(r.R_W_B, R), 0.02);  // best effort, still close here
  EXPECT_EQ(r.bias.gyro, Vec3::Zero());

  // Rotating: the analytic trajectory (angular rate varying by ~0.2 rad/s within 1 s).
  const test::AnalyticTrajectory traj(3.0);
  const StaticInitResult m = estimateStaticInit(traj.samples(0.0, 1.0, 0.005), InitConfig{}, kG);
  ASSERT_TRUE(m.valid);
  EXPECT_FALSE(m.is_static);
  EXPECT_GT(m.gyro_std, InitConfig{}.static_gyro_threshold);
}

TEST(StaticInit, RejectsTooLittleDataAndFlagsAWrongMagnitude) {
  const auto half = restingSamples(Mat3::Identity(), Vec3::Zero(), 0.5, 0.01, 0.001, 2);
  const StaticInitResult r = estimateStaticInit(half, InitConfig{}, kG);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.message.find("not enough"), std::string::npos);
  EXPECT_FALSE(estimateStaticInit({}, InitConfig{}, kG).valid);

  auto scaled = restingSamples(Mat3::Identity(), Vec3::Zero(), 1.0, 0.01, 0.001, 3);
  for (auto& s : scaled) s.acc_B *= 1.1;  // 10.79 m/s^2
  const StaticInitResult m = estimateStaticInit(scaled, InitConfig{}, kG);
  EXPECT_TRUE(m.valid);
  EXPECT_TRUE(m.is_static);
  EXPECT_FALSE(m.accel_magnitude_ok);
  EXPECT_NEAR(m.accel_mean_norm, 1.1 * kG, 0.01);
}

TEST(StaticInit, SkipsNonFiniteSamples) {
  auto samples = restingSamples(rpy(0.3, 0.1, 0.0), Vec3(0.01, 0, 0), 1.0, 0.01, 0.001, 4);
  samples[10].acc_B.x() = NAN;
  samples[50].omega_B.z() = INFINITY;
  const StaticInitResult r = estimateStaticInit(samples, InitConfig{}, kG);
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.is_static);
  EXPECT_EQ(r.num_rejected, 2u);
  EXPECT_EQ(r.num_samples, samples.size() - 2);
  EXPECT_TRUE(r.R_W_B.allFinite());
}

TEST(StaticInit, GravityAlignedRotationWithAForwardAxis) {
  // W's x along the body axis projected on the horizontal, W's z against gravity.
  const Mat3 R = rpy(0.3, -0.2, 0.8);
  const Vec3 f_B = R.transpose() * Vec3(0, 0, kG);
  const Vec3 forward_B(1.0, 0.0, 0.0);
  const Mat3 est = gravityAlignedRotation(f_B, forward_B);
  EXPECT_LT((est * est.transpose() - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(est.determinant(), 1.0, 1e-12);
  EXPECT_LT((est * f_B.normalized() - Vec3::UnitZ()).norm(), 1e-12);
  const Vec3 fwd_W = est * forward_B;
  EXPECT_NEAR(fwd_W.y(), 0.0, 1e-12);
  EXPECT_GT(fwd_W.x(), 0.0);
  // Roll and pitch as the yaw-0 rotation: the two differ by a rotation about z only.
  const Mat3 D = est * gravityAlignedRotation(f_B).transpose();
  EXPECT_LT((D * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-12);
  // A vertical forward axis: any horizontal x, still a rotation with z up.
  const Mat3 up = gravityAlignedRotation(Vec3(0, 0, kG), Vec3(0, 0, 1));
  EXPECT_LT((up * up.transpose() - Mat3::Identity()).norm(), 1e-12);
  EXPECT_LT((up.row(2).transpose() - Vec3::UnitZ()).norm(), 1e-12);
}

TEST(StaticInit, WindowAverageGyroAtRestAndBiasSigma) {
  const Vec3 bg(0.01, -0.02, 0.005);
  const double sigma = 0.0002 * std::sqrt(200.0);  // default density at 200 Hz
  auto samples = restingSamples(Mat3::Identity(), bg, 1.0, 0.01, sigma, 5, 2.0);
  samples[3].acc_B.y() = NAN;
  const ImuWindowAverage a = averageImuWindow(samples);
  EXPECT_EQ(a.num_samples, samples.size() - 1);
  EXPECT_EQ(a.num_rejected, 1u);
  EXPECT_DOUBLE_EQ(a.t_first, 2.0);
  EXPECT_DOUBLE_EQ(a.t_last, samples.back().t);
  EXPECT_NEAR(a.duration(), 1.0, 1e-9);
  EXPECT_LT((a.gyro_mean - bg).norm(), 6e-4);
  EXPECT_GT(a.gyro_max_deviation, a.gyro_std);  // the largest deviation, not the std
  // Standard error of the mean rate: density / sqrt(duration); the duration floored at 1 ms.
  EXPECT_NEAR(a.gyroBiasSigma(0.0002), 0.0002, 1e-9);
  ImuWindowAverage one;
  one.num_samples = 1;
  EXPECT_NEAR(one.gyroBiasSigma(0.0002), 0.0002 / std::sqrt(1e-3), 1e-12);
  // At rest: |mean| and every deviation below the limit (strictly).
  EXPECT_TRUE(gyroAtRest(a, 0.05));
  EXPECT_FALSE(gyroAtRest(a, a.gyro_max_deviation));
  ImuWindowAverage turning = a;
  turning.gyro_mean = Vec3(0.0, 0.0, 0.06);
  EXPECT_FALSE(gyroAtRest(turning, 0.05));
  EXPECT_EQ(averageImuWindow({}).num_samples, 0u);
  EXPECT_EQ(averageImuWindow({}).duration(), 0.0);
}

TEST(StaticInitializer, WaitsForTheWindowThenReportsOnce) {
  InitConfig cfg;
  cfg.static_duration = 1.0;
  StaticInitializer init(cfg, kG);
  const auto samples = restingSamples(rpy(-0.2, 0.3, 0.0), Vec3(0, 0.01, 0), 3.0, 0.01, 0.001, 5, 100.0);
  std::optional<StaticInitResult> r;
  std::size_t used = 0;
  for (const auto& s : samples) {
    ++used;
    r = init.add(s);
    if (r) break;
  }
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(used, 201u);  // 1.0 s at 200 Hz: samples 0..200
  EXPECT_TRUE(init.done());
  EXPECT_TRUE(r->is_static);
  EXPECT_DOUBLE_EQ(r->t, samples[200].t);
  EXPECT_LT(rotationAngleBetween(r->R_W_B, rpy(-0.2, 0.3, 0.0)), 5e-3);
  // Duplicates and NaN do not disturb it; a completed initializer keeps its result.
  EXPECT_TRUE(init.add(samples[10]).has_value());
  init.reset();
  EXPECT_FALSE(init.done());
  ImuSample bad = samples[0];
  bad.acc_B.y() = NAN;
  EXPECT_FALSE(init.add(bad).has_value());
  EXPECT_FALSE(init.add(samples[0]).has_value());
  EXPECT_FALSE(init.add(samples[0]).has_value());  // duplicate
}

}  // namespace
}  // namespace lion
