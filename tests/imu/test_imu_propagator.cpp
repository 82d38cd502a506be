// ImuPropagator: noiseless output vs the analytic trajectory at every sample, the start-state
// Jacobian vs numerical derivatives, the covariance vs a Monte-Carlo run, replay and bad input.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "analytic_trajectory.h"
#include "lion/imu/imu_propagator.h"

namespace lion {
namespace {

using test::AnalyticTrajectory;

struct MaxErrors {
  double rot = 0, vel = 0, pos = 0;
};

MaxErrors runAgainstTruth(const AnalyticTrajectory& traj, double rate, bool interpolate, double duration) {
  ImuPropagatorOptions opt;
  opt.g_W = AnalyticTrajectory::gravity();
  opt.interpolate = interpolate;
  ImuPropagator prop(opt);
  const double t0 = 0.25, dt = 1.0 / rate;
  const auto samples = traj.samples(t0, t0 + duration, dt);
  prop.reset(traj.state(t0), ImuBias{}, Mat9::Zero(), samples.front());
  MaxErrors e;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    EXPECT_EQ(prop.propagate(samples[k]), PropagateStatus::kOk);
    const NavState truth = traj.state(samples[k].t);
    const OdometryOutput out = prop.output();
    EXPECT_DOUBLE_EQ(out.t, samples[k].t);  // one output per sample, at the sample time
    e.rot = std::max(e.rot, rotationAngleBetween(out.T_W_B.linear(), truth.T_W_B.linear()));
    e.vel = std::max(e.vel, (out.v_W - truth.v_W).norm());
    e.pos = std::max(e.pos, (out.T_W_B.translation() - truth.T_W_B.translation()).norm());
  }
  return e;
}

TEST(ImuPropagator, NoiselessOutputMatchesGroundTruthAtEverySample) {
  const AnalyticTrajectory traj;
  const MaxErrors e = runAgainstTruth(traj, 200.0, true, 2.0);
  std::cout << "propagator, 2 s at 200 Hz, max error: rot " << e.rot << " rad, vel " << e.vel << " m/s, pos " << e.pos
            << " m\n";
  EXPECT_LT(e.rot, 1e-5);
  EXPECT_LT(e.vel, 1e-4);
  EXPECT_LT(e.pos, 1e-4);
  // Second order: doubling the rate divides the error by ~4; holding the newest sample is first order.
  const MaxErrors e400 = runAgainstTruth(traj, 400.0, true, 2.0);
  EXPECT_NEAR(e.vel / e400.vel, 4.0, 0.6);
  EXPECT_NEAR(e.pos / e400.pos, 4.0, 0.6);
  const MaxErrors hold200 = runAgainstTruth(traj, 200.0, false, 2.0);
  const MaxErrors hold400 = runAgainstTruth(traj, 400.0, false, 2.0);
  EXPECT_NEAR(hold200.vel / hold400.vel, 2.0, 0.3);
  EXPECT_GT(hold200.vel, 10.0 * e.vel);
}

// x(t0) perturbed by e0 (native convention) -> x(t1) perturbed by F e0, F from the covariance
// propagation with zero IMU noise.
TEST(ImuPropagator, StartStateJacobianMatchesNumerical) {
  const AnalyticTrajectory traj;
  ImuPropagatorOptions opt;
  opt.g_W = AnalyticTrajectory::gravity();
  const double t0 = 0.5, dt = 1.0 / 200.0;
  const auto samples = traj.samples(t0, t0 + 1.0, dt);
  const NavState x0 = traj.state(t0);
  const ImuBias bias{Vec3(0.02, 0.01, -0.03), Vec3(0.001, -0.002, 0.0015)};
  auto run = [&](const Vec9& e0) {
    ImuPropagator p(opt);
    NavState s = x0;
    s.T_W_B = makePose(x0.T_W_B.linear() * expSO3(e0.segment<3>(0)), x0.T_W_B.translation() + e0.segment<3>(6));
    s.v_W += e0.segment<3>(3);
    p.reset(s, bias, Mat9::Zero(), samples.front());
    for (std::size_t k = 1; k < samples.size(); ++k) p.propagate(samples[k]);
    return p.state();
  };
  const NavState ref = run(Vec9::Zero());
  Mat9 F_num;
  const double h = 1e-6;
  for (int k = 0; k < 9; ++k) {
    Vec9 d = Vec9::Zero();
    d(k) = h;
    const NavState a = run(d), b = run(-d);
    Vec9 ea, eb;
    ea << logSO3(ref.T_W_B.linear().transpose() * a.T_W_B.linear()), a.v_W - ref.v_W,
        a.T_W_B.translation() - ref.T_W_B.translation();
    eb << logSO3(ref.T_W_B.linear().transpose() * b.T_W_B.linear()), b.v_W - ref.v_W,
        b.T_W_B.translation() - ref.T_W_B.translation();
    F_num.col(k) = (ea - eb) / (2 * h);
  }
  // With a tiny IMU noise the propagated covariance of a unit start covariance is F F^T.
  ImuPropagatorOptions quiet = opt;
  quiet.noise.accel_noise_density = 1e-12;
  quiet.noise.gyro_noise_density = 1e-12;
  ImuPropagator p(quiet);
  p.reset(x0, bias, Mat9::Identity(), samples.front());
  for (std::size_t k = 1; k < samples.size(); ++k) p.propagate(samples[k]);
  const Mat9 FFt = F_num * F_num.transpose();
  EXPECT_LT((p.covariance() - FFt).norm(), 1e-5 * FFt.norm());
}

TEST(ImuPropagator, CovarianceMatchesMonteCarlo) {
  const AnalyticTrajectory traj;
  ImuPropagatorOptions opt;
  opt.g_W = AnalyticTrajectory::gravity();
  opt.noise.accel_noise_density = 0.02;
  opt.noise.gyro_noise_density = 0.002;
  const double t0 = 0.3, dt = 1.0 / 200.0;
  const auto samples = traj.samples(t0, t0 + 0.5, dt);
  const NavState x0 = traj.state(t0);
  Vec9 sd0;
  sd0 << 0.01, 0.02, 0.015, 0.05, 0.04, 0.03, 0.1, 0.12, 0.08;
  const Mat9 P0 = sd0.cwiseAbs2().asDiagonal();
  ImuPropagator nominal(opt);
  nominal.reset(x0, ImuBias{}, P0, samples.front());
  for (std::size_t k = 1; k < samples.size(); ++k) nominal.propagate(samples[k]);

  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  const double sa = opt.noise.accel_noise_density / std::sqrt(dt), sg = opt.noise.gyro_noise_density / std::sqrt(dt);
  const int runs = 2000;
  std::vector<Vec9> errs;
  ImuPropagator p(opt);
  for (int r = 0; r < runs; ++r) {
    Vec9 e0;
    for (int k = 0; k < 9; ++k) e0(k) = sd0(k) * n01(rng);
    NavState s = x0;
    s.T_W_B = makePose(x0.T_W_B.linear() * expSO3(e0.segment<3>(0)), x0.T_W_B.translation() + e0.segment<3>(6));
    s.v_W += e0.segment<3>(3);
    std::vector<ImuSample> noisy = samples;
    for (auto& m : noisy) {
      m.acc_B += sa * Vec3(n01(rng), n01(rng), n01(rng));
      m.omega_B += sg * Vec3(n01(rng), n01(rng), n01(rng));
    }
    p.reset(s, ImuBias{}, P0, noisy.front());
    for (std::size_t k = 1; k < noisy.size(); ++k) p.propagate(noisy[k]);
    const NavState& a = p.state();
    const NavState& ref = nominal.state();
    Vec9 e;
    e << logSO3(ref.T_W_B.linear().transpose() * a.T_W_B.linear()), a.v_W - ref.v_W,
        a.T_W_B.translation() - ref.T_W_B.translation();
    errs.push_back(e);
  }
  Mat9 S = Mat9::Zero();
  for (const auto& e : errs) S += e * e.transpose();
  S /= runs;
  const Mat9& P = nominal.covariance();
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(S(k, k) / P(k, k), 1.0, 0.12) << "diagonal " << k;
  EXPECT_LT((S - P).norm() / P.norm(), 0.12);
  const Mat9 Pinv = P.inverse();
  double nees = 0.0;
  for (const auto& e : errs) nees += e.dot(Pinv * e);
  std::cout << "Monte-Carlo (" << runs << " runs): sample/propagated variance ratios " << (S.diagonal().cwiseQuotient(P.diagonal())).transpose()
            << ", relative Frobenius error " << (S - P).norm() / P.norm() << ", NEES " << nees / runs << " (expect 9)\n";
  EXPECT_NEAR(nees / runs, 9.0, 0.6);
  // The SE(3) right-perturbation pose covariance rotates the position block into B.
  const Mat3 R = nominal.state().T_W_B.linear();
  EXPECT_TRUE((nominal.poseCovarianceSE3().block<3, 3>(3, 3)).isApprox(R.transpose() * P.block<3, 3>(6, 6) * R, 1e-12));
  EXPECT_TRUE(nominal.output().covariance.isApprox(nominal.poseCovarianceSE3()));
}

TEST(ImuPropagator, ReplayingABufferAfterResetEqualsResetWithTheSampleBefore) {
  const AnalyticTrajectory traj;
  ImuPropagatorOptions opt;
  opt.g_W = AnalyticTrajectory::gravity();
  const auto samples = traj.samples(0.0, 1.0, 0.005);
  // Reset at a time between two samples (a lidar keyframe time), as the estimator does.
  const double t_kf = 0.4023;
  const NavState x = traj.state(t_kf);
  ImuPropagator a(opt), b(opt);
  a.reset(x, ImuBias{}, Mat9::Identity() * 1e-4);
  for (const auto& s : samples) a.propagate(s);  // the whole buffer, older samples included
  std::optional<ImuSample> before;
  for (const auto& s : samples)
    if (s.t <= t_kf) before = s;
  b.reset(x, ImuBias{}, Mat9::Identity() * 1e-4, before);
  for (const auto& s : samples)
    if (s.t > t_kf) b.propagate(s);
  EXPECT_EQ(a.state().t, b.state().t);
  EXPECT_TRUE(a.state().T_W_B.isApprox(b.state().T_W_B, 1e-15));
  EXPECT_TRUE(a.covariance().isApprox(b.covariance(), 1e-15));
  // And the off-grid start is still accurate against the truth.
  const NavState truth = traj.state(a.state().t);
  EXPECT_LT((a.state().T_W_B.translation() - truth.T_W_B.translation()).norm(), 1e-4);
  EXPECT_LT((a.state().v_W - truth.v_W).norm(), 1e-4);
}

TEST(ImuPropagator, BadInputIsReportedAndIgnored) {
  ImuPropagator p;
  const ImuSample s{1.0, Vec3(0, 0, 9.81), Vec3::Zero()};
  EXPECT_EQ(p.propagate(s), PropagateStatus::kNotInitialized);
  NavState x;
  x.t = 1.0;
  p.reset(x, ImuBias{}, Mat9::Zero());
  EXPECT_EQ(p.propagate(s), PropagateStatus::kBeforeState);  // duplicate of the state time
  ImuSample nan_s{1.005, Vec3(NAN, 0, 9.81), Vec3::Zero()};
  EXPECT_EQ(p.propagate(nan_s), PropagateStatus::kInvalid);
  EXPECT_EQ(p.state().t, 1.0);
  EXPECT_EQ(p.propagate(ImuSample{1.005, Vec3(0, 0, 9.81), Vec3::Zero()}), PropagateStatus::kOk);
  EXPECT_EQ(p.propagate(ImuSample{1.001, Vec3(0, 0, 9.81), Vec3::Zero()}), PropagateStatus::kBeforeState);
  EXPECT_EQ(p.propagate(ImuSample{1.505, Vec3(0, 0, 9.81), Vec3::Zero()}), PropagateStatus::kGap);
  // At rest (specific force = -g) the state stays put.
  EXPECT_NEAR(p.state().T_W_B.translation().norm(), 0.0, 1e-12);
  EXPECT_NEAR(p.state().t, 1.505, 1e-12);
  EXPECT_TRUE(p.covariance().allFinite());
  EXPECT_GT(p.covariance()(6, 6), 0.0);
  ImuPropagatorOptions bad;
  bad.max_dt = 0.0;
  EXPECT_THROW(ImuPropagator{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace lion
