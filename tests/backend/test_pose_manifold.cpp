// PoseManifold: Ceres manifold invariants and the parameter-block conversions.
#include <ceres/manifold_test_utils.h>
#include <gtest/gtest.h>

#include <random>

#include "lion/backend/pose_manifold.h"

namespace lion {
namespace {

ceres::Vector randomPoseParams(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const Pose T = makePose(expSO3(Vec3(u(rng), u(rng), u(rng)) * 0.9), Vec3(u(rng), u(rng), u(rng)));
  ceres::Vector x(7);
  poseToParams(T, x.data());
  return x;
}

TEST(PoseManifold, InvariantsHold) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const PoseManifold manifold;
  for (int trial = 0; trial < 20; ++trial) {
    const ceres::Vector x = randomPoseParams(rng);
    ceres::Vector y = randomPoseParams(rng);
    // The ambient quaternion double-covers SO(3) and Minus takes the shortest rotation, so
    // Plus(x, Minus(y, x)) returns y up to the quaternion's sign: compare within x's hemisphere.
    if (x.head<4>().dot(y.head<4>()) < 0.0) y.head<4>() *= -1.0;
    ceres::Vector delta(6);
    for (int k = 0; k < 6; ++k) delta[k] = u(rng);
    using namespace ceres;  // the macro names ceres matchers unqualified
    EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, 1e-9);
  }
}

TEST(PoseManifold, PlusIsRightPerturbationAndAdditiveTranslation) {
  const Pose T = makePose(expSO3(Vec3(0.3, -0.2, 0.9)), Vec3(1.0, 2.0, -3.0));
  double x[7], x_plus[7];
  poseToParams(T, x);
  const Vec3 phi(0.1, 0.2, -0.3), rho(0.5, -0.1, 0.2);
  double delta[6] = {phi.x(), phi.y(), phi.z(), rho.x(), rho.y(), rho.z()};
  PoseManifold().Plus(x, delta, x_plus);
  const Pose T_plus = paramsToPose(x_plus);
  EXPECT_LT((T_plus.linear() - T.linear() * expSO3(phi)).norm(), 1e-12);
  EXPECT_LT((T_plus.translation() - (T.translation() + rho)).norm(), 1e-12);
}

TEST(PoseManifold, ParamsRoundTrip) {
  const Pose T = makePose(expSO3(Vec3(-2.0, 0.5, 1.0)), Vec3(0.1, -4.0, 7.0));
  double x[7];
  poseToParams(T, x);
  EXPECT_NEAR(Eigen::Map<const Eigen::Vector4d>(x).norm(), 1.0, 1e-14);
  EXPECT_LT((paramsToPose(x).matrix() - T.matrix()).norm(), 1e-12);
}

}  // namespace
}  // namespace lion
