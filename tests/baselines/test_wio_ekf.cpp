// WioEkf: measurement and transition Jacobians against numerical derivatives.
#include <gtest/gtest.h>

#include "lion/baselines/wio_ekf.h"

namespace lion {
namespace {

WioState sampleState() {
  WioState x;
  x.q_W_B = expQuat(Vec3(0.2, -0.3, 0.8));
  x.v_W = Vec3(1.2, -0.4, 0.1);
  x.p_W = Vec3(3.0, 2.0, -1.0);
  x.bias.acc = Vec3(0.02, -0.01, 0.03);
  x.bias.gyro = Vec3(0.001, 0.002, -0.003);
  return x;
}

Pose sampleMount() { return makePose(expSO3(Vec3(0.1, 1.4, -0.2)), Vec3(0.3, -0.2, 0.5)); }

WioEkf makeFilter(const WioState& x) {
  WioEkf f(ImuNoise{}, Vec3(0, 0, -9.81), sampleMount());
  f.reset(x, WioEkf::Mat15::Identity());
  return f;
}

WioState perturbed(const WioState& x, const WioEkf::Vec15& dx) {
  WioEkf f = makeFilter(x);
  f.inject(dx);
  return f.state();
}

/// Error state between two states (inverse of inject).
WioEkf::Vec15 difference(const WioState& a, const WioState& b) {
  WioEkf::Vec15 d;
  d.segment<3>(0) = logSO3(a.q_W_B.toRotationMatrix().transpose() * b.q_W_B.toRotationMatrix());
  d.segment<3>(3) = b.v_W - a.v_W;
  d.segment<3>(6) = b.p_W - a.p_W;
  d.segment<3>(9) = b.bias.acc - a.bias.acc;
  d.segment<3>(12) = b.bias.gyro - a.bias.gyro;
  return d;
}

TEST(WioEkf, WheelMeasurementJacobians) {
  const WioState x = sampleState();
  const Vec3 omega(0.3, -0.2, 0.5);
  const WioEkf f = makeFilter(x);
  const auto H = f.wheelVelocityJacobian(omega);
  const auto Hw = f.wheelYawRateJacobian();
  const double h = 1e-6;
  for (int i = 0; i < WioEkf::kDim; ++i) {
    WioEkf::Vec15 dx = WioEkf::Vec15::Zero();
    dx(i) = h;
    const WioEkf fp = makeFilter(perturbed(x, dx));
    dx(i) = -h;
    const WioEkf fm = makeFilter(perturbed(x, dx));
    const Vec3 num = (fp.wheelVelocity(omega) - fm.wheelVelocity(omega)) / (2 * h);
    EXPECT_LT((num - H.col(i)).norm(), 1e-7) << "column " << i;
    const double numw = (fp.wheelYawRate(omega) - fm.wheelYawRate(omega)) / (2 * h);
    EXPECT_NEAR(numw, Hw(0, i), 1e-7) << "column " << i;
  }
}

TEST(WioEkf, TransitionMatchesNumericalDerivative) {
  const WioState x = sampleState();
  const Vec3 acc(0.5, -0.3, 9.7), omega(0.4, 0.1, -0.6);
  const double dt = 0.01;
  WioEkf nominal = makeFilter(x);
  const WioEkf::Mat15 F = nominal.transition(acc, omega, dt);
  nominal.predict(acc, omega, dt);
  const double h = 1e-6;
  for (int i = 0; i < WioEkf::kDim; ++i) {
    WioEkf::Vec15 dx = WioEkf::Vec15::Zero();
    dx(i) = h;
    WioEkf fp = makeFilter(perturbed(x, dx));
    fp.predict(acc, omega, dt);
    dx(i) = -h;
    WioEkf fm = makeFilter(perturbed(x, dx));
    fm.predict(acc, omega, dt);
    const WioEkf::Vec15 num =
        (difference(nominal.state(), fp.state()) - difference(nominal.state(), fm.state())) / (2 * h);
    // First order in dt: the transition drops O(dt^2) terms of the rotation coupling.
    EXPECT_LT((num - F.col(i)).norm(), 1e-5) << "column " << i << "\n" << num.transpose() << "\n"
                                              << F.col(i).transpose();
  }
}

TEST(WioEkf, UpdateMatchesTheLinearKalmanPrediction) {
  WioEkf f(ImuNoise{}, Vec3(0, 0, -9.81), sampleMount());
  f.reset(sampleState(), WioEkf::Mat15::Identity() * 1e-4);
  const Vec3 omega(0.0, 0.0, 0.1);
  const auto H = f.wheelVelocityJacobian(omega);
  const double before = f.wheelVelocity(omega).x();
  const double s = (H.row(0) * f.covariance() * H.row(0).transpose())(0, 0);
  const double var_meas = 1e-4, innovation = 0.01;
  Eigen::Matrix<double, 1, 1> r, Rm;
  r << innovation;
  Rm << var_meas;
  bool applied = false;
  const double d2 = f.update<1>(r, WioEkf::Mat1x15(H.row(0)), Rm, 0.0, &applied);
  EXPECT_TRUE(applied);
  EXPECT_NEAR(d2, innovation * innovation / (s + var_meas), 1e-9);
  // Scalar Kalman update: the measured quantity moves by s / (s + R) of the innovation and
  // its variance becomes s R / (s + R).
  EXPECT_NEAR(f.wheelVelocity(omega).x() - before, innovation * s / (s + var_meas), 1e-3 * innovation);
  const auto H2 = f.wheelVelocityJacobian(omega);
  EXPECT_NEAR((H2.row(0) * f.covariance() * H2.row(0).transpose())(0, 0), s * var_meas / (s + var_meas),
              1e-3 * s * var_meas / (s + var_meas));
  // A gate rejects a wild innovation and leaves the state alone.
  const WioState x = f.state();
  r << 1000.0;
  f.update<1>(r, WioEkf::Mat1x15(H2.row(0)), Rm, 9.0, &applied);
  EXPECT_FALSE(applied);
  EXPECT_EQ(f.state().p_W, x.p_W);
}

}  // namespace
}  // namespace lion
