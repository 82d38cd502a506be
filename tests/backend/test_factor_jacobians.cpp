// Every factor's Jacobian against central differences through the manifold's Plus.
#include <gtest/gtest.h>

#include <random>

#include "jacobian_check.h"
#include "lion/backend/imu_factor.h"
#include "lion/backend/lidar_factor.h"
#include "lion/backend/linear_prior.h"
#include "lion/backend/wheel_factor.h"
#include "synthetic.h"

namespace lion {
namespace {

constexpr BlockShape kPose{BlockType::kPose, 7};
constexpr BlockShape kSb{BlockType::kVector, 9};

void randomPose(std::mt19937& rng, double* x) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  poseToParams(makePose(expSO3(2.0 * Vec3(u(rng), u(rng), u(rng))), 3.0 * Vec3(u(rng), u(rng), u(rng))), x);
}

TEST(ImuFactor, JacobiansMatchNumerical) {
  test::ImuSimulator sim;
  sim.true_bias.acc = Vec3(0.1, -0.2, 0.05);
  sim.true_bias.gyro = Vec3(0.01, 0.02, -0.015);
  ImuBias lin;
  lin.acc = Vec3(0.05, 0.0, 0.0);
  lin.gyro = Vec3(0.0, 0.01, 0.0);
  const Preintegration pre = sim.preintegrate(1.0, 1.1, lin);
  const ImuFactor factor(pre, sim.g_W);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    double pi[7], pj[7], sbi[9], sbj[9];
    randomPose(rng, pi);
    double d[6];
    for (double& c : d) c = 0.5 * u(rng);
    PoseManifold().Plus(pi, d, pj);  // moderate relative rotation (away from Log's cut at pi)
    for (int k = 0; k < 9; ++k) {
      sbi[k] = (k < 3 ? 2.0 : 0.1) * u(rng);
      sbj[k] = (k < 3 ? 2.0 : 0.1) * u(rng);
    }
    const FactorRef f{&factor, {pi, sbi, pj, sbj}, {kPose, kSb, kPose, kSb}};
    // The whitened residual is large (information ~1e10 on the bias walk): relative check.
    EXPECT_LT(test::maxJacobianError(f, 1e-7), 1e-5) << "trial " << trial;
  }
}

TEST(ImuFactor, ZeroResidualOnExactData) {
  test::ImuSimulator sim;
  const Preintegration pre = sim.preintegrate(2.0, 2.1, ImuBias{});
  const ImuFactor factor(pre, sim.g_W);
  double pi[7], pj[7], sbi[9] = {}, sbj[9] = {};
  poseToParams(sim.traj.T_W_B(2.0), pi);
  poseToParams(sim.traj.T_W_B(2.1), pj);
  Eigen::Map<Vec3> vi(sbi), vj(sbj);
  vi = sim.traj.v_W(2.0);
  vj = sim.traj.v_W(2.1);
  double const* params[] = {pi, sbi, pj, sbj};
  Vec15 r;
  factor.Evaluate(params, r.data(), nullptr);
  // Unwhitened residual small; whitened by sigma ~1e-4 per component.
  const Vec15 raw = factor.sqrtInformation().inverse() * r;
  EXPECT_LT(raw.head<9>().cwiseAbs().maxCoeff(), 1e-6);
}

TEST(LidarFactor, JacobiansMatchNumerical) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    double pi[7], pj[7], ext[7], meas[7];
    randomPose(rng, pi);
    randomPose(rng, pj);
    randomPose(rng, ext);
    Vec6 xi;
    for (int k = 0; k < 6; ++k) xi[k] = 0.5 * u(rng);
    const Pose T_pred = paramsToPose(ext).inverse() * paramsToPose(pi).inverse() * paramsToPose(pj) * paramsToPose(ext);
    poseToParams(T_pred * expSE3(xi), meas);
    Eigen::Matrix<double, 6, 6> A;
    for (int k = 0; k < 36; ++k) A.data()[k] = u(rng);
    const Mat6 info = A * A.transpose() + Mat6::Identity();
    const auto cost = makeLidarFactor(paramsToPose(meas), info);
    const FactorRef f{cost.get(), {pi, pj, ext}, {kPose, kPose, kPose}};
    EXPECT_LT(test::maxJacobianError(f), 1e-6) << "trial " << trial;
  }
}

TEST(LidarFactor, ResidualIsWhitenedBoxMinusToFirstOrder) {
  const Pose T_W_Bi = makePose(expSO3(Vec3(0.1, 0.2, 0.3)), Vec3(1, 2, 3));
  const Pose T_W_Bj = makePose(expSO3(Vec3(0.15, 0.1, 0.5)), Vec3(1.5, 2.2, 2.9));
  const Pose T_B_L = makePose(expSO3(Vec3(0.0, 0.05, 1.5)), Vec3(0.1, 0.2, 0.3));
  const Pose T_pred = T_B_L.inverse() * T_W_Bi.inverse() * T_W_Bj * T_B_L;
  Vec6 xi;
  xi << 1e-4, -2e-4, 3e-4, 1e-4, 2e-4, -1e-4;
  const Pose T_meas = T_pred * expSE3(-xi);  // so T_meas^-1 T_pred = Exp(xi)
  Mat6 info = Mat6::Zero();
  info.diagonal() << 4, 4, 4, 9, 9, 9;
  const auto cost = makeLidarFactor(T_meas, info);
  double pi[7], pj[7], ext[7];
  poseToParams(T_W_Bi, pi);
  poseToParams(T_W_Bj, pj);
  poseToParams(T_B_L, ext);
  double const* params[] = {pi, pj, ext};
  Vec6 r;
  cost->Evaluate(params, r.data(), nullptr);
  Vec6 expected;
  expected << 2 * xi.head<3>(), 3 * xi.tail<3>();
  // Equal up to second order in xi (|xi|^2 ~ 1e-7 here, times the whitening weights).
  EXPECT_LT((r - expected).cwiseAbs().maxCoeff(), 5e-7);
  // Exact measurement: zero residual.
  const auto exact = makeLidarFactor(T_pred, info);
  exact->Evaluate(params, r.data(), nullptr);
  EXPECT_LT(r.norm(), 1e-12);
}

TEST(LidarMapFactor, JacobiansMatchNumerical) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    double pj[7], ext[7], meas[7];
    randomPose(rng, pj);
    randomPose(rng, ext);
    Vec6 xi;
    for (int k = 0; k < 6; ++k) xi[k] = 0.5 * u(rng);
    poseToParams(paramsToPose(pj) * paramsToPose(ext) * expSE3(xi), meas);
    Eigen::Matrix<double, 6, 6> A;
    for (int k = 0; k < 36; ++k) A.data()[k] = u(rng);
    const Mat6 info = A * A.transpose() + Mat6::Identity();
    const auto cost = makeLidarMapFactor(paramsToPose(meas), info);
    const FactorRef f{cost.get(), {pj, ext}, {kPose, kPose}};
    EXPECT_LT(test::maxJacobianError(f), 1e-6) << "trial " << trial;
  }
}

TEST(LidarMapFactor, ResidualIsWhitenedBoxMinusToFirstOrder) {
  const Pose T_W_Bj = makePose(expSO3(Vec3(0.15, 0.1, 0.5)), Vec3(1.5, 2.2, 2.9));
  const Pose T_B_L = makePose(expSO3(Vec3(0.0, 0.05, 1.5)), Vec3(0.1, 0.2, 0.3));
  const Pose T_pred = T_W_Bj * T_B_L;
  Vec6 xi;
  xi << 1e-4, -2e-4, 3e-4, 1e-4, 2e-4, -1e-4;
  const Pose T_meas = T_pred * expSE3(-xi);  // so T_meas^-1 T_pred = Exp(xi)
  Mat6 info = Mat6::Zero();
  info.diagonal() << 4, 4, 4, 9, 9, 9;
  const auto cost = makeLidarMapFactor(T_meas, info);
  double pj[7], ext[7];
  poseToParams(T_W_Bj, pj);
  poseToParams(T_B_L, ext);
  double const* params[] = {pj, ext};
  Vec6 r;
  cost->Evaluate(params, r.data(), nullptr);
  Vec6 expected;
  expected << 2 * xi.head<3>(), 3 * xi.tail<3>();
  EXPECT_LT((r - expected).cwiseAbs().maxCoeff(), 5e-7);
  const auto exact = makeLidarMapFactor(T_pred, info);
  exact->Evaluate(params, r.data(), nullptr);
  EXPECT_LT(r.norm(), 1e-12);
}

TEST(LinearPrior, JacobiansMatchNumericalAwayFromLinearizationPoint) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double pose0[7], pose[7], vec[9];
  randomPose(rng, pose0);
  // Current pose: x0 boxplus a sizeable delta, so Jr^-1 matters.
  double delta[6] = {0.4, -0.3, 0.5, 1.0, -2.0, 0.5};
  PoseManifold().Plus(pose0, delta, pose);
  Eigen::VectorXd vec0(9);
  for (int k = 0; k < 9; ++k) {
    vec0[k] = u(rng);
    vec[k] = vec0[k] + 0.3 * u(rng);
  }
  Eigen::MatrixXd J = Eigen::MatrixXd::Random(12, 15);
  Eigen::VectorXd r0 = Eigen::VectorXd::Random(12);
  const LinearPriorFactor prior({kPose, kSb}, {Eigen::Map<Eigen::VectorXd>(pose0, 7), vec0}, J, r0);
  const FactorRef f{&prior, {pose, vec}, {kPose, kSb}};
  EXPECT_LT(test::maxJacobianError(f), 1e-7);

  // At the linearization point the residual is r0.
  double const* params[] = {pose0, vec0.data()};
  Eigen::VectorXd r(12);
  prior.Evaluate(params, r.data(), nullptr);
  EXPECT_LT((r - r0).norm(), 1e-12);
}

TEST(LinearPrior, RejectsMismatchedDimensions) {
  EXPECT_THROW(LinearPriorFactor({kSb}, {Eigen::VectorXd::Zero(9)}, Eigen::MatrixXd::Zero(3, 8),
                                 Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  EXPECT_THROW(LinearPriorFactor({kSb}, {Eigen::VectorXd::Zero(8)}, Eigen::MatrixXd::Zero(3, 9),
                                 Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

TEST(SqrtInformation, SquaresBackAndClampsNegative) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(6, 6);
  A = A * A.transpose();
  const Eigen::MatrixXd S = sqrtInformation(A);
  EXPECT_LT((S.transpose() * S - A).norm(), 1e-10 * A.norm());
  Eigen::MatrixXd B = Eigen::MatrixXd::Identity(3, 3);
  B(2, 2) = -1e-12;
  const Eigen::MatrixXd SB = sqrtInformation(B);
  EXPECT_TRUE(SB.allFinite());
}

}  // namespace
}  // namespace lion

namespace lion {
namespace {

TEST(WheelFactor, JacobiansMatchNumerical) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    double p[7], sb[9];
    randomPose(rng, p);
    for (double& c : sb) c = 2.0 * u(rng);
    const Mat3 R_B_O = expSO3(Vec3(0.1 * u(rng), 0.1 * u(rng), 0.3 * u(rng)));
    const auto factor = makeWheelFactor(makeWheelVelocity(1.2 * u(rng), R_B_O, 0.05, 0.1, 0.2));
    const FactorRef f{factor.get(), {p, sb}, {kPose, kSb}};
    EXPECT_LT(test::maxJacobianError(f), 1e-6) << "trial " << trial;
  }
}

TEST(WheelFactor, ResidualIsTheWhitenedBodyVelocityError) {
  // Robot yawed 90 deg, moving along W's y at 1 m/s: body velocity (1, 0, 0).
  const Pose T = makePose(Mat3(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ())), Vec3(3, 4, 0));
  double p[7], sb[9] = {0.0, 1.0, 0.0, 0, 0, 0, 0, 0, 0};
  poseToParams(T, p);
  const double* params[] = {p, sb};
  Vec3 r;
  makeWheelFactor(makeWheelVelocity(1.0, Mat3::Identity(), 0.05, 0.1, 0.2))->Evaluate(params, r.data(), nullptr);
  EXPECT_LT(r.norm(), 1e-12);
  // Wheels say 0.9 m/s: forward error 0.1 m/s over sigma 0.05 = 2.
  makeWheelFactor(makeWheelVelocity(0.9, Mat3::Identity(), 0.05, 0.1, 0.2))->Evaluate(params, r.data(), nullptr);
  EXPECT_NEAR(std::abs(r[0]), 2.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  // A lateral velocity of 0.1 m/s (sigma 0.1) gives a residual of 1 on the lateral axis.
  sb[0] = -0.1;
  makeWheelFactor(makeWheelVelocity(1.0, Mat3::Identity(), 0.05, 0.1, 0.2))->Evaluate(params, r.data(), nullptr);
  EXPECT_NEAR(std::abs(r[1]), 1.0, 1e-9);
}

}  // namespace
}  // namespace lion
