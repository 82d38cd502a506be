// Analytic Jacobians of Preintegration::residual() against central differences, at states
// away from the optimum (non-zero residual) and biases away from the linearization point.
#include <gtest/gtest.h>

#include <random>

#include "analytic_trajectory.h"
#include "lion/imu/preintegration.h"

namespace lion {
namespace {

using test::AnalyticTrajectory;

struct States {
  NavState i, j;
  ImuBias bi, bj;
};

/// Applies the documented perturbation: 24 = [dphi_i, drho_i, dv_i, dba_i, dbg_i] or the same for j.
void perturb(NavState& x, ImuBias& b, const Eigen::Matrix<double, 15, 1>& d) {
  x.T_W_B = makePose(x.T_W_B.linear() * expSO3(d.segment<3>(0)), x.T_W_B.translation() + d.segment<3>(3));
  x.v_W += d.segment<3>(6);
  b.acc += d.segment<3>(9);
  b.gyro += d.segment<3>(12);
}

Eigen::Matrix<double, 15, 15> numericalJacobian(const Preintegration& pre, const States& s, bool wrt_j,
                                                const Vec3& g) {
  Eigen::Matrix<double, 15, 15> J;
  const double h = 1e-6;
  for (int k = 0; k < 15; ++k) {
    Vec15 r[2];
    for (int sgn = 0; sgn < 2; ++sgn) {
      States p = s;
      Eigen::Matrix<double, 15, 1> d = Eigen::Matrix<double, 15, 1>::Zero();
      d(k) = sgn == 0 ? h : -h;
      if (wrt_j) {
        perturb(p.j, p.bj, d);
      } else {
        perturb(p.i, p.bi, d);
      }
      r[sgn] = pre.residual(p.i, p.bi, p.j, p.bj, g);
    }
    J.col(k) = (r[0] - r[1]) / (2 * h);
  }
  return J;
}

Eigen::Matrix<double, 15, 15> stack(const Eigen::Matrix<double, 15, 6>& pose, const Eigen::Matrix<double, 15, 3>& v,
                                    const Eigen::Matrix<double, 15, 6>& bias) {
  Eigen::Matrix<double, 15, 15> J;
  J << pose, v, bias;
  return J;
}

TEST(PreintegrationResidual, JacobiansMatchNumerical) {
  const AnalyticTrajectory traj;
  const Vec3 g = AnalyticTrajectory::gravity();
  const ImuBias lin{Vec3(0.05, -0.03, 0.08), Vec3(0.004, -0.002, 0.003)};
  Preintegration pre(ImuNoise{}, lin);
  const double t0 = 0.4, dt = 1.0 / 200.0;
  for (int k = 0; k < 160; ++k) {
    const auto x = traj.at(t0 + (k + 0.5) * dt);
    pre.integrate(x.acc_B, x.omega_B, dt);
  }
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  auto randv = [&](double s) { return Vec3(s * n01(rng), s * n01(rng), s * n01(rng)); };
  for (int trial = 0; trial < 6; ++trial) {
    States s{traj.state(t0), traj.state(t0 + pre.deltaTime()), lin, lin};
    // Away from the optimum: rotations off by ~0.1 rad, velocities by 0.3 m/s, ...
    s.i.T_W_B = makePose(s.i.T_W_B.linear() * expSO3(randv(0.1)), s.i.T_W_B.translation() + randv(0.2));
    s.j.T_W_B = makePose(s.j.T_W_B.linear() * expSO3(randv(0.1)), s.j.T_W_B.translation() + randv(0.2));
    s.i.v_W += randv(0.3);
    s.j.v_W += randv(0.3);
    s.bi.acc += randv(0.05);
    s.bi.gyro += randv(0.01);
    s.bj.acc += randv(0.05);
    s.bj.gyro += randv(0.01);
    const Vec15 r = pre.residual(s.i, s.bi, s.j, s.bj, g);
    ASSERT_GT(r.head<3>().norm(), 0.02);
    const ImuResidualJacobians J = pre.residualJacobians(s.i, s.bi, s.j, s.bj, g);
    const auto Ji = stack(J.pose_i, J.v_i, J.bias_i);
    const auto Jj = stack(J.pose_j, J.v_j, J.bias_j);
    const auto Ni = numericalJacobian(pre, s, false, g);
    const auto Nj = numericalJacobian(pre, s, true, g);
    EXPECT_LT((Ji - Ni).norm(), 1e-6 * std::max(1.0, Ni.norm())) << "state i, trial " << trial << "\n" << Ji - Ni;
    EXPECT_LT((Jj - Nj).norm(), 1e-6 * std::max(1.0, Nj.norm())) << "state j, trial " << trial << "\n" << Jj - Nj;
  }
}

}  // namespace
}  // namespace lion
