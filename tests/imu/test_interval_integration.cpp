// integrateInterval: off-grid keyframe intervals against the analytic truth (second order),
// and agreement with the ImuPropagator's reading model.
#include <gtest/gtest.h>

#include <deque>

#include "analytic_trajectory.h"
#include "lion/imu/imu_noise_config.h"
#include "lion/imu/imu_propagator.h"
#include "lion/imu/interval_integration.h"

namespace lion {
namespace {

using test::AnalyticTrajectory;

struct Err {
  double rot, vel, pos;
};

Err intervalError(const AnalyticTrajectory& traj, double rate, double t0, double t1) {
  const auto v = traj.samples(0.0, 2.0, 1.0 / rate);
  const std::deque<ImuSample> samples(v.begin(), v.end());
  Preintegration pre(ImuNoise{}, ImuBias{});
  const std::size_t pieces = integrateInterval(pre, samples.begin(), samples.end(), t0, t1);
  EXPECT_GT(pieces, static_cast<std::size_t>((t1 - t0) * rate) - 1);
  EXPECT_NEAR(pre.deltaTime(), t1 - t0, 1e-12);
  const NavState pred = pre.predict(traj.state(t0), ImuBias{}, AnalyticTrajectory::gravity());
  const NavState truth = traj.state(t1);
  return {rotationAngleBetween(pred.T_W_B.linear(), truth.T_W_B.linear()), (pred.v_W - truth.v_W).norm(),
          (pred.T_W_B.translation() - truth.T_W_B.translation()).norm()};
}

TEST(IntervalIntegration, OffGridIntervalReproducesTruthToSecondOrder) {
  const AnalyticTrajectory traj(1.5);
  const double t0 = 0.30231, t1 = 1.28717;  // not on the sample grid
  const Err e = intervalError(traj, 200.0, t0, t1);
  EXPECT_LT(e.rot, 1e-5);
  EXPECT_LT(e.vel, 1e-4);
  EXPECT_LT(e.pos, 5e-5);
  const Err e400 = intervalError(traj, 400.0, t0, t1);
  EXPECT_GT(e.vel / e400.vel, 3.0);
  EXPECT_GT(e.pos / e400.pos, 3.0);
}

TEST(IntervalIntegration, MatchesThePropagator) {
  const AnalyticTrajectory traj;
  const auto samples = traj.samples(0.0, 1.0, 0.005);
  const double t0 = 0.2017;
  const double t1 = samples[150].t;
  Preintegration pre(ImuNoise{}, ImuBias{});
  integrateInterval(pre, samples.begin(), samples.end(), t0, t1);
  ImuPropagatorOptions opt;
  opt.g_W = AnalyticTrajectory::gravity();
  ImuPropagator prop(opt);
  prop.reset(traj.state(t0), ImuBias{}, Mat9::Zero());
  for (std::size_t k = 0; k <= 150; ++k) prop.propagate(samples[k]);
  const NavState a = pre.predict(traj.state(t0), ImuBias{}, opt.g_W);
  EXPECT_NEAR(prop.state().t, t1, 1e-12);
  EXPECT_LT((a.T_W_B.translation() - prop.state().T_W_B.translation()).norm(), 1e-12);
  EXPECT_LT((a.v_W - prop.state().v_W).norm(), 1e-12);
  // Zero start covariance: the propagator's covariance is the pre-integration's, rotated into W.
  Mat9 G = Mat9::Identity();
  G.block<3, 3>(3, 3) = G.block<3, 3>(6, 6) = traj.state(t0).T_W_B.linear();
  const Mat9 P_pre = G * pre.covariance().topLeftCorner<9, 9>() * G.transpose();
  EXPECT_LT((P_pre - prop.covariance()).norm(), 1e-12 * prop.covariance().norm());
  EXPECT_GT(prop.covariance().norm(), 0.0);
}

TEST(IntervalIntegration, EdgesAndEmptyInput) {
  const std::vector<ImuSample> none;
  Preintegration pre(ImuNoise{}, ImuBias{});
  EXPECT_EQ(integrateInterval(pre, none.begin(), none.end(), 0.0, 1.0), 0u);
  const std::vector<ImuSample> one{ImuSample{0.5, Vec3(0, 0, 9.81), Vec3(0, 0, 0.1)}};
  EXPECT_EQ(integrateInterval(pre, one.begin(), one.end(), 1.0, 0.5), 0u);
  // A single sample is held over the whole interval (split at its time).
  EXPECT_EQ(integrateInterval(pre, one.begin(), one.end(), 0.0, 1.0), 2u);
  EXPECT_NEAR(pre.deltaTime(), 1.0, 1e-15);
  EXPECT_LT(rotationAngleBetween(pre.deltaR(), expSO3(Vec3(0, 0, 0.1))), 1e-12);
  ImuConfig cfg;
  cfg.gyro_noise_density = 0.01;
  EXPECT_DOUBLE_EQ(imuNoiseFromConfig(cfg).gyro_noise_density, 0.01);
  EXPECT_DOUBLE_EQ(imuNoiseFromConfig(cfg).accel_random_walk, cfg.accel_random_walk);
}

}  // namespace
}  // namespace lion

namespace lion {
namespace {

TEST(IntervalIntegration, DuplicateAndOutOfOrderSamplesNeverIntegrateBackwards) {
  const test::AnalyticTrajectory traj;
  auto samples = traj.samples(0.0, 1.0, 0.005);
  Preintegration clean(ImuNoise{}, ImuBias{});
  integrateInterval(clean, samples.begin(), samples.end(), 0.1013, 0.9021);
  samples.insert(samples.begin() + 50, samples[50]);  // duplicate at t = 0.25
  ImuSample late = samples[80];
  late.t = 0.3;  // out of order, between t = 0.395 and 0.4
  samples.insert(samples.begin() + 81, late);
  Preintegration pre(ImuNoise{}, ImuBias{});
  integrateInterval(pre, samples.begin(), samples.end(), 0.1013, 0.9021);
  EXPECT_NEAR(pre.deltaTime(), 0.9021 - 0.1013, 1e-12);
  EXPECT_TRUE(pre.deltaP().allFinite() && pre.covariance().allFinite());
  // The duplicate changes nothing; the stray sample only perturbs its neighbourhood.
  EXPECT_LT((pre.deltaV() - clean.deltaV()).norm(), 1e-3);
}

TEST(ImuPropagatorLongRun, RotationStaysOrthonormalAndMatchesTheClosedForm) {
  // Constant rate about a fixed axis for 10 minutes at 200 Hz: R(T) = Exp(w T) exactly.
  ImuPropagator prop;
  NavState x;
  prop.reset(x, ImuBias{}, Mat9::Zero());
  const Vec3 w(0.3, -0.2, 0.5);
  const int n = 120000;
  for (int k = 1; k <= n; ++k) {
    const Vec3 f = Vec3(0, 0, 9.81);  // any specific force: the rotation does not depend on it
    prop.propagate(ImuSample{k * 0.005, f, w});
  }
  const Mat3 R = prop.state().T_W_B.linear();
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-13);
  EXPECT_LT(rotationAngleBetween(R, expSO3(w * (n * 0.005))), 1e-9);
  EXPECT_TRUE(prop.covariance().allFinite());
  EXPECT_NEAR(prop.horizon(), n * 0.005, 1e-9);
}

}  // namespace
}  // namespace lion
