// Pre-integration against the analytic trajectory (noiseless reproduction, convergence order),
// its Jacobians against numerical derivatives, and its covariance against a Monte-Carlo run.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "analytic_trajectory.h"
#include "lion/imu/preintegration.h"
#include "lion/imu/preintegration_step.h"

namespace lion {
namespace {

using test::AnalyticTrajectory;

/// Integrates [t0, t1] at rate 1/dt with the exact reading at the middle of each interval.
Preintegration integrateMidpoint(const AnalyticTrajectory& traj, double t0, double t1, double dt,
                                 const ImuNoise& noise = {}, const ImuBias& bias_lin = {},
                                 const ImuBias& true_bias = {}) {
  Preintegration pre(noise, bias_lin);
  const int n = static_cast<int>(std::lround((t1 - t0) / dt));
  for (int k = 0; k < n; ++k) {
    const test::TrajectoryPoint x = traj.at(t0 + (k + 0.5) * dt);
    pre.integrate(x.acc_B + true_bias.acc, x.omega_B + true_bias.gyro, dt);
  }
  return pre;
}

struct DeltaErrors {
  double rot, vel, pos;
};

DeltaErrors errorsAgainstTruth(const AnalyticTrajectory& traj, const Preintegration& pre, double t0, double t1) {
  const NavState i = traj.state(t0), j = traj.state(t1);
  const Mat3 Ri = i.T_W_B.linear();
  const double T = t1 - t0;
  const Vec3 g = AnalyticTrajectory::gravity();
  const Mat3 dR_true = Ri.transpose() * j.T_W_B.linear();
  const Vec3 dV_true = Ri.transpose() * (j.v_W - i.v_W - g * T);
  const Vec3 dP_true = Ri.transpose() * (j.T_W_B.translation() - i.T_W_B.translation() - i.v_W * T - 0.5 * g * T * T);
  return {rotationAngleBetween(dR_true, pre.deltaR()), (dV_true - pre.deltaV()).norm(),
          (dP_true - pre.deltaP()).norm()};
}

TEST(Preintegration, NoiselessReproducesTrueRelativeMotion) {
  const AnalyticTrajectory traj;
  const double t0 = 0.3, t1 = 1.3, dt = 1.0 / 200.0;
  const Preintegration pre = integrateMidpoint(traj, t0, t1, dt);
  EXPECT_NEAR(pre.deltaTime(), 1.0, 1e-12);
  const DeltaErrors e = errorsAgainstTruth(traj, pre, t0, t1);
  std::cout << "noiseless 1 s at 200 Hz: |dR err| " << e.rot << " rad, |dV err| " << e.vel << " m/s, |dP err| " << e.pos
            << " m\n";
  EXPECT_LT(e.rot, 2e-6);   // [rad]
  EXPECT_LT(e.vel, 2e-5);   // [m/s]
  EXPECT_LT(e.pos, 1e-5);   // [m]
  // The relative motion is not trivial: the test would notice a missing term.
  EXPECT_GT(rotationAngleBetween(Mat3::Identity(), pre.deltaR()), 0.2);
  EXPECT_GT(pre.deltaV().norm(), 5.0);

  // predict() from the true start state lands on the true end state; residual() is ~0 there.
  const NavState i = traj.state(t0), j = traj.state(t1);
  const NavState pred = pre.predict(i, ImuBias{}, AnalyticTrajectory::gravity());
  EXPECT_NEAR(pred.t, t1, 1e-12);
  EXPECT_LT(rotationAngleBetween(pred.T_W_B.linear(), j.T_W_B.linear()), 2e-6);
  EXPECT_LT((pred.v_W - j.v_W).norm(), 2e-5);
  EXPECT_LT((pred.T_W_B.translation() - j.T_W_B.translation()).norm(), 1e-5);
  const Vec15 r = pre.residual(i, ImuBias{}, j, ImuBias{}, AnalyticTrajectory::gravity());
  EXPECT_LT(r.norm(), 3e-5);
  // and is clearly non-zero for a wrong end state.
  NavState j_bad = j;
  j_bad.v_W.x() += 0.1;
  EXPECT_NEAR(pre.residual(i, ImuBias{}, j_bad, ImuBias{}, AnalyticTrajectory::gravity()).segment<3>(3).norm(), 0.1,
              1e-4);
}

TEST(Preintegration, MidpointDiscretizationIsSecondOrder) {
  const AnalyticTrajectory traj(1.5);
  const DeltaErrors e200 = errorsAgainstTruth(traj, integrateMidpoint(traj, 0.0, 2.0, 1.0 / 200.0), 0.0, 2.0);
  const DeltaErrors e400 = errorsAgainstTruth(traj, integrateMidpoint(traj, 0.0, 2.0, 1.0 / 400.0), 0.0, 2.0);
  EXPECT_NEAR(e200.rot / e400.rot, 4.0, 0.4);
  EXPECT_NEAR(e200.vel / e400.vel, 4.0, 0.4);
  EXPECT_NEAR(e200.pos / e400.pos, 4.0, 0.4);
}

// ---- Jacobians of one step --------------------------------------------------------------
Vec9 stepError(const DeltaState& ref, const DeltaState& d) {
  Vec9 e;
  e << logSO3(ref.R.transpose() * d.R), d.v - ref.v, d.p - ref.p;
  return e;
}

TEST(PreintegrationStep, JacobiansMatchNumerical) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  auto randv = [&](double s) { return Vec3(s * n01(rng), s * n01(rng), s * n01(rng)); };
  for (int trial = 0; trial < 5; ++trial) {
    DeltaState d0{expSO3(randv(1.0)), randv(2.0), randv(3.0)};
    const Vec3 a = randv(5.0), w = randv(2.0);
    const double dt = 0.05;
    const PreintegrationStepJacobians J = preintegrationStepJacobians(d0.R, a, w, dt);
    DeltaState ref = d0;
    preintegrationStep(ref, a, w, dt);
    const double h = 1e-6;
    Mat9 A_num;
    for (int k = 0; k < 9; ++k) {
      Vec9 e[2];
      for (int s = 0; s < 2; ++s) {
        const double sign = s == 0 ? 1.0 : -1.0;
        Vec9 delta = Vec9::Zero();
        delta(k) = sign * h;
        DeltaState d{d0.R * expSO3(delta.segment<3>(0)), d0.v + delta.segment<3>(3), d0.p + delta.segment<3>(6)};
        preintegrationStep(d, a, w, dt);
        e[s] = stepError(ref, d);
      }
      A_num.col(k) = (e[0] - e[1]) / (2 * h);
    }
    EXPECT_LT((A_num - J.A).norm(), 1e-6) << "A, trial " << trial;
    Mat93 Ba_num, Bg_num;
    for (int k = 0; k < 3; ++k) {
      const Vec3 dk = Vec3::Unit(k) * h;
      DeltaState ap = d0, am = d0, gp = d0, gm = d0;
      preintegrationStep(ap, a + dk, w, dt);
      preintegrationStep(am, a - dk, w, dt);
      preintegrationStep(gp, a, w + dk, dt);
      preintegrationStep(gm, a, w - dk, dt);
      Ba_num.col(k) = (stepError(ref, ap) - stepError(ref, am)) / (2 * h);
      Bg_num.col(k) = (stepError(ref, gp) - stepError(ref, gm)) / (2 * h);
    }
    EXPECT_LT((Ba_num - J.B_acc).norm(), 1e-7) << "B_acc, trial " << trial;
    EXPECT_LT((Bg_num - J.B_gyro).norm(), 1e-7) << "B_gyro, trial " << trial;
  }
}

// ---- bias Jacobians and bias correction ---------------------------------------------------
const ImuBias kBiasLin{Vec3(0.05, -0.03, 0.08), Vec3(0.004, -0.002, 0.003)};

TEST(Preintegration, BiasJacobiansMatchNumerical) {
  const AnalyticTrajectory traj;
  const double t0 = 0.5, t1 = 1.5, dt = 1.0 / 200.0;
  const Preintegration pre = integrateMidpoint(traj, t0, t1, dt, {}, kBiasLin);
  const double h = 1e-5;
  Mat3 R_bg, V_ba, V_bg, P_ba, P_bg;
  for (int k = 0; k < 3; ++k) {
    const Vec3 dk = Vec3::Unit(k) * h;
    ImuBias ap = kBiasLin, am = kBiasLin, gp = kBiasLin, gm = kBiasLin;
    ap.acc += dk;
    am.acc -= dk;
    gp.gyro += dk;
    gm.gyro -= dk;
    const Preintegration pap = integrateMidpoint(traj, t0, t1, dt, {}, ap);
    const Preintegration pam = integrateMidpoint(traj, t0, t1, dt, {}, am);
    const Preintegration pgp = integrateMidpoint(traj, t0, t1, dt, {}, gp);
    const Preintegration pgm = integrateMidpoint(traj, t0, t1, dt, {}, gm);
    R_bg.col(k) = (logSO3(pre.deltaR().transpose() * pgp.deltaR()) - logSO3(pre.deltaR().transpose() * pgm.deltaR())) /
                  (2 * h);
    V_ba.col(k) = (pap.deltaV() - pam.deltaV()) / (2 * h);
    V_bg.col(k) = (pgp.deltaV() - pgm.deltaV()) / (2 * h);
    P_ba.col(k) = (pap.deltaP() - pam.deltaP()) / (2 * h);
    P_bg.col(k) = (pgp.deltaP() - pgm.deltaP()) / (2 * h);
    // The accelerometer bias does not change the rotation.
    EXPECT_LT(rotationAngleBetween(pap.deltaR(), pre.deltaR()), 1e-12);
  }
  EXPECT_LT((R_bg - pre.dR_dbg()).norm(), 1e-6);
  EXPECT_LT((V_ba - pre.dV_dba()).norm(), 1e-6);
  EXPECT_LT((V_bg - pre.dV_dbg()).norm(), 1e-5);
  EXPECT_LT((P_ba - pre.dP_dba()).norm(), 1e-6);
  EXPECT_LT((P_bg - pre.dP_dbg()).norm(), 1e-5);
  EXPECT_GT(pre.dV_dbg().norm(), 0.1);  // non-trivial
}

TEST(Preintegration, BiasCorrectionAgreesWithReintegrationToFirstOrder) {
  const AnalyticTrajectory traj;
  const double t0 = 0.5, t1 = 1.5, dt = 1.0 / 200.0;
  const Preintegration pre = integrateMidpoint(traj, t0, t1, dt, {}, kBiasLin);
  const ImuBias step{Vec3(0.04, -0.05, 0.03), Vec3(0.006, 0.004, -0.005)};
  double err[2][3];
  for (int s = 0; s < 2; ++s) {
    const double f = s == 0 ? 1.0 : 0.5;
    ImuBias b = kBiasLin;
    b.acc += f * step.acc;
    b.gyro += f * step.gyro;
    const Preintegration re = integrateMidpoint(traj, t0, t1, dt, {}, b);
    err[s][0] = rotationAngleBetween(pre.deltaR(b), re.deltaR());
    err[s][1] = (pre.deltaV(b) - re.deltaV()).norm();
    err[s][2] = (pre.deltaP(b) - re.deltaP()).norm();
    if (s == 0) {
      // The correction removes almost all of the change the bias step causes.
      EXPECT_LT(err[s][0], 1e-3 * rotationAngleBetween(pre.deltaR(), re.deltaR()) + 1e-12);
      EXPECT_LT(err[s][1], 2e-2 * (pre.deltaV() - re.deltaV()).norm());
      EXPECT_LT(err[s][2], 2e-2 * (pre.deltaP() - re.deltaP()).norm());
    }
  }
  // The remaining error is second order: halving the bias step quarters it.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(err[0][c] / err[1][c], 4.0, 0.5) << "component " << c;
  // At the linearization bias the corrected deltas are the deltas themselves.
  EXPECT_TRUE(pre.deltaR(kBiasLin).isApprox(pre.deltaR(), 1e-15));
  EXPECT_TRUE(pre.deltaV(kBiasLin).isApprox(pre.deltaV(), 1e-15));
}

// ---- covariance -------------------------------------------------------------------------
TEST(Preintegration, CovarianceMatchesMonteCarlo) {
  const AnalyticTrajectory traj;
  ImuNoise noise;
  noise.accel_noise_density = 0.02;
  noise.gyro_noise_density = 0.002;
  const double t0 = 0.2, dt = 1.0 / 200.0;
  const int n = 200, runs = 2000;
  std::vector<test::TrajectoryPoint> x;
  for (int k = 0; k < n; ++k) x.push_back(traj.at(t0 + (k + 0.5) * dt));
  Preintegration nominal(noise, {});
  for (const auto& p : x) nominal.integrate(p.acc_B, p.omega_B, dt);

  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01;
  const double sa = noise.accel_noise_density / std::sqrt(dt), sg = noise.gyro_noise_density / std::sqrt(dt);
  std::vector<Vec9> errs;
  Preintegration pre(noise, {});
  for (int r = 0; r < runs; ++r) {
    pre.reset({});
    for (const auto& p : x) {
      const Vec3 na(n01(rng), n01(rng), n01(rng)), ng(n01(rng), n01(rng), n01(rng));
      pre.integrate(p.acc_B + sa * na, p.omega_B + sg * ng, dt);
    }
    Vec9 e;
    e << logSO3(nominal.deltaR().transpose() * pre.deltaR()), pre.deltaV() - nominal.deltaV(),
        pre.deltaP() - nominal.deltaP();
    errs.push_back(e);
  }
  Vec9 mean = Vec9::Zero();
  for (const auto& e : errs) mean += e;
  mean /= runs;
  Mat9 S = Mat9::Zero();
  for (const auto& e : errs) S += (e - mean) * (e - mean).transpose();
  S /= (runs - 1);
  const Mat9 P = nominal.covariance().topLeftCorner<9, 9>();
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(S(k, k) / P(k, k), 1.0, 0.1) << "diagonal " << k;
  EXPECT_LT((S - P).norm() / P.norm(), 0.1);
  // Normalized estimation error squared: mean e^T P^-1 e ~ 9 (chi-square, 9 dof).
  const Mat9 Pinv = P.inverse();
  double nees = 0.0;
  for (const auto& e : errs) nees += e.dot(Pinv * e);
  std::cout << "Monte-Carlo (" << runs << " runs): sample/propagated variance ratios " << (S.diagonal().cwiseQuotient(P.diagonal())).transpose()
            << ", relative Frobenius error " << (S - P).norm() / P.norm() << ", NEES " << nees / runs << " (expect 9)\n";
  EXPECT_NEAR(nees / runs, 9.0, 0.5);
  // Bias random walk over the interval on the bias block, uncorrelated with the deltas.
  const double T = nominal.deltaTime();
  const Mat15& C = nominal.covariance();
  EXPECT_NEAR(C(9, 9), noise.accel_random_walk * noise.accel_random_walk * T, 1e-18);
  EXPECT_NEAR(C(14, 14), noise.gyro_random_walk * noise.gyro_random_walk * T, 1e-18);
  EXPECT_EQ((C.block<9, 6>(0, 9).norm()), 0.0);
  EXPECT_LT((C - C.transpose()).norm(), 1e-15 * C.norm());
}

TEST(Preintegration, InvalidIntervalsAreIgnoredAndResetRestarts) {
  Preintegration pre(ImuNoise{}, {});
  pre.integrate(Vec3(0, 0, 9.81), Vec3(0.1, 0, 0), 0.005);
  const Vec3 v = pre.deltaV();
  const double T = pre.deltaTime();
  pre.integrate(Vec3(0, 0, 9.81), Vec3(0.1, 0, 0), 0.0);
  pre.integrate(Vec3(0, 0, 9.81), Vec3(0.1, 0, 0), -0.01);
  pre.integrate(Vec3(NAN, 0, 9.81), Vec3(0.1, 0, 0), 0.005);
  pre.integrate(Vec3(0, 0, 9.81), Vec3(0.1, INFINITY, 0), 0.005);
  pre.integrate(Vec3(0, 0, 9.81), Vec3(0.1, 0, 0), NAN);
  EXPECT_EQ(pre.deltaV(), v);
  EXPECT_EQ(pre.deltaTime(), T);
  EXPECT_TRUE(pre.covariance().allFinite());
  pre.reset(kBiasLin);
  EXPECT_EQ(pre.deltaTime(), 0.0);
  EXPECT_EQ(pre.deltaV(), Vec3::Zero());
  EXPECT_EQ(pre.covariance(), Mat15::Zero());
  EXPECT_EQ(pre.biasLinearization().acc, kBiasLin.acc);
}

}  // namespace
}  // namespace lion

namespace lion {
namespace {

// The structured covariance step equals the dense A P A^T + qa B_acc B_acc^T + qg B_gyro B_gyro^T.
TEST(PreintegrationStep, StructuredCovarianceEqualsDenseFormula) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 5; ++trial) {
    Mat9 L;
    for (int r = 0; r < 9; ++r)
      for (int c = 0; c < 9; ++c) L(r, c) = n01(rng);
    const Mat9 P0 = L * L.transpose();
    const Mat3 R = expSO3(Vec3(n01(rng), n01(rng), n01(rng)));
    const Vec3 a(3 * n01(rng), 3 * n01(rng), 9.81 + n01(rng)), w(n01(rng), n01(rng), n01(rng));
    const double dt = 0.01, qa = 0.3, qg = 0.05;
    const PreintegrationStepJacobians J = preintegrationStepJacobians(R, a, w, dt);
    const Mat9 dense = J.A * P0 * J.A.transpose() + qa * J.B_acc * J.B_acc.transpose() +
                       qg * J.B_gyro * J.B_gyro.transpose();
    Mat9 P = P0;
    propagateStepCovariance(P, preintegrationStepTerms(R, w, dt), a, dt, qa, qg);
    EXPECT_LT((P - dense).norm(), 1e-12 * dense.norm()) << "trial " << trial;
    EXPECT_EQ((P - P.transpose()).norm(), 0.0);
  }
}

}  // namespace
}  // namespace lion
