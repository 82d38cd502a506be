// SO(3)/SE(3): Exp/Log round trips, edge cases near 0 and pi, Jacobians vs numerical derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lion/core/se3.h"
#include "lion/core/so3.h"

namespace lion {
namespace {

std::vector<Vec3> testRotationVectors() {
  std::vector<Vec3> v = {Vec3::Zero(), Vec3(1e-9, -2e-9, 3e-9), Vec3(1e-6, 0, 0), Vec3(0.3, -0.2, 0.1),
                         Vec3(1.0, 2.0, -0.5).normalized() * 2.5, Vec3(0, 0, M_PI - 1e-6),
                         Vec3(1, 1, 0).normalized() * (M_PI - 1e-3)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 20; ++i) v.emplace_back(u(rng), u(rng), u(rng));
  return v;
}

TEST(SO3, HatVee) {
  const Vec3 a(1, 2, 3), b(-0.5, 0.2, 4);
  EXPECT_TRUE((hat(a) * b).isApprox(a.cross(b)));
  EXPECT_TRUE(vee(hat(a)).isApprox(a));
}

TEST(SO3, ExpLogRoundTrip) {
  for (const Vec3& phi : testRotationVectors()) {
    const Mat3 R = expSO3(phi);
    EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    const Vec3 back = logSO3(R);
    EXPECT_LT((back - phi).norm(), 1e-9 * std::max(1.0, phi.norm()) + 1e-12) << phi.transpose();
    EXPECT_TRUE(expQuat(phi).toRotationMatrix().isApprox(R, 1e-12));
  }
}

TEST(SO3, LogNearPiIsWellDefined) {
  const Vec3 axis = Vec3(0.2, -0.7, 0.3).normalized();
  const Mat3 R = expSO3(axis * M_PI);
  const Vec3 phi = logSO3(R);
  EXPECT_NEAR(phi.norm(), M_PI, 1e-9);
  EXPECT_TRUE(expSO3(phi).isApprox(R, 1e-9));
}

// d/dd Log(Exp(phi)^-1 Exp(phi + d)) at d = 0 must be Jr(phi).
TEST(SO3, RightJacobianMatchesNumerical) {
  const double h = 1e-6;
  for (const Vec3& phi : testRotationVectors()) {
    if (phi.norm() > 3.0) continue;  // near pi, Log of the perturbed rotation wraps
    Mat3 J;
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = Vec3::Unit(k) * h;
      J.col(k) = (logSO3(expSO3(phi).transpose() * expSO3(phi + d)) -
                  logSO3(expSO3(phi).transpose() * expSO3(phi - d))) / (2 * h);
    }
    EXPECT_LT((J - rightJacobianSO3(phi)).norm(), 1e-6) << phi.transpose();
    EXPECT_LT((rightJacobianSO3(phi) * rightJacobianInvSO3(phi) - Mat3::Identity()).norm(), 1e-9);
  }
}

TEST(SO3, LeftJacobianMatchesNumerical) {
  const double h = 1e-6;
  for (const Vec3& phi : testRotationVectors()) {
    if (phi.norm() > 3.0) continue;
    Mat3 J;
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = Vec3::Unit(k) * h;
      J.col(k) = (logSO3(expSO3(phi + d) * expSO3(phi).transpose()) -
                  logSO3(expSO3(phi - d) * expSO3(phi).transpose())) / (2 * h);
    }
    EXPECT_LT((J - leftJacobianSO3(phi)).norm(), 1e-6);
    EXPECT_LT((leftJacobianSO3(phi) * leftJacobianInvSO3(phi) - Mat3::Identity()).norm(), 1e-9);
  }
}

// d Log(R) for R = Exp(phi) Exp(d): Jr^-1(phi).
TEST(SO3, LogJacobianIsRightJacobianInverse) {
  const double h = 1e-6;
  for (const Vec3& phi : testRotationVectors()) {
    if (phi.norm() > 3.0) continue;
    Mat3 J;
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = Vec3::Unit(k) * h;
      J.col(k) = (logSO3(expSO3(phi) * expSO3(d)) - logSO3(expSO3(phi) * expSO3(-d))) / (2 * h);
    }
    EXPECT_LT((J - rightJacobianInvSO3(phi)).norm(), 1e-5);
  }
}

TEST(SO3, OrthonormalizeAndInterpolate) {
  Mat3 R = expSO3(Vec3(0.1, 0.2, 0.3));
  Mat3 noisy = R;
  noisy(0, 1) += 1e-4;
  EXPECT_LT((orthonormalize(noisy) - R).norm(), 2e-4);
  const Mat3 R1 = expSO3(Vec3(0.0, 0.0, 1.0));
  EXPECT_TRUE(interpolateSO3(Mat3::Identity(), R1, 0.5).isApprox(expSO3(Vec3(0, 0, 0.5)), 1e-12));
  EXPECT_NEAR(rotationAngleBetween(Mat3::Identity(), R1), 1.0, 1e-12);
}

TEST(SE3, ExpLogRoundTrip) {
  for (const Vec3& phi : testRotationVectors()) {
    Vec6 xi;
    xi << phi, Vec3(0.5, -1.0, 2.0);
    const Vec6 back = logSE3(expSE3(xi));
    EXPECT_LT((back - xi).norm(), 1e-8) << xi.transpose();
  }
}

TEST(SE3, ExpMatchesMatrixExponentialSeries) {
  Vec6 xi;
  xi << 0.3, -0.1, 0.2, 1.0, 2.0, -0.5;
  Mat4 X = Mat4::Zero();
  X.topLeftCorner<3, 3>() = hat(xi.head<3>());
  X.topRightCorner<3, 1>() = xi.tail<3>();
  Mat4 E = Mat4::Identity(), term = Mat4::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * X / k;
    E += term;
  }
  EXPECT_LT((expSE3(xi).matrix() - E).norm(), 1e-12);
}

TEST(SE3, AdjointIdentity) {
  const Pose T = makePose(expSO3(Vec3(0.3, 0.2, -0.4)), Vec3(1, -2, 3));
  Vec6 xi;
  xi << 0.01, -0.02, 0.03, 0.1, 0.2, -0.3;
  const Pose lhs = T * expSE3(xi) * T.inverse();
  const Pose rhs = expSE3(adjointSE3(T) * xi);
  EXPECT_LT((lhs.matrix() - rhs.matrix()).norm(), 1e-12);
}

TEST(SE3, BoxPlusMinusAndInterpolation) {
  const Pose A = makePose(expSO3(Vec3(0.0, 0.0, 0.2)), Vec3(1, 2, 3));
  Vec6 xi;
  xi << 0.05, 0.1, -0.2, 0.3, 0.0, -0.4;
  EXPECT_LT((boxMinus(A, boxPlus(A, xi)) - xi).norm(), 1e-12);
  const Pose B = makePose(expSO3(Vec3(0.0, 0.0, 0.6)), Vec3(3, 2, 3));
  const Pose mid = interpolatePose(A, B, 0.5);
  EXPECT_TRUE(mid.translation().isApprox(Vec3(2, 2, 3)));
  EXPECT_NEAR(rotationAngleBetween(A.linear(), mid.linear()), 0.2, 1e-9);
}

}  // namespace
}  // namespace lion
