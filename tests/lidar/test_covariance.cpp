#include <gtest/gtest.h>

#include <random>

#include "lion/lidar/covariance.h"
#include "lion/lidar/preprocessed_cloud.h"

namespace lion {
namespace {

TEST(Covariance, PlaneGivesNormalAndPlaneModel) {
  // Points on the tilted plane n . p = d, with a regular in-plane grid.
  const Vec3 n = Vec3(0.2, -0.3, 1.0).normalized();
  const Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  const double d = -2.0;  // the plane passes 2 m from the origin
  std::vector<Vec3> pts;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) pts.push_back(d * n + 0.1 * i * u + 0.1 * j * v);
  const double eps = 1e-3;
  const PreprocessedCloud cloud(pts, 10, eps);
  ASSERT_EQ(cloud.size(), pts.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Mat3& C = cloud.covariances()[i];
    const Vec3& nrm = cloud.normals()[i];
    EXPECT_NEAR(std::abs(nrm.dot(n)), 1.0, 1e-9);
    EXPECT_LT(nrm.dot(pts[i]), 0.0) << "normal must face the origin";
    EXPECT_NEAR((C * n - eps * n).norm(), 0.0, 1e-9);
    EXPECT_NEAR((C * u - u).norm(), 0.0, 1e-9);
    EXPECT_NEAR((C * v - v).norm(), 0.0, 1e-9);
    EXPECT_NEAR((C - C.transpose()).norm(), 0.0, 1e-12);
  }
}

TEST(Covariance, RegularizeKeepsEigenvectors) {
  // A raw covariance with distinct eigenvalues: the regularized one has the same
  // eigenvectors and eigenvalues (eps, 1, 1) in the same order.
  const Mat3 R = expSO3(Vec3(0.3, -0.5, 0.9));
  const Mat3 raw = R * Vec3(0.01, 0.5, 2.0).asDiagonal() * R.transpose();
  Vec3 normal;
  const Mat3 C = regularizePlaneCovariance(raw, 1e-3, &normal);
  EXPECT_NEAR(std::abs(normal.dot(R.col(0))), 1.0, 1e-9);
  EXPECT_NEAR((C - R * Vec3(1e-3, 1.0, 1.0).asDiagonal() * R.transpose()).norm(), 0.0, 1e-9);
  // Degenerate input: identity, zero normal.
  EXPECT_EQ(regularizePlaneCovariance(Mat3::Zero(), 1e-3, &normal), Mat3::Identity());
  EXPECT_EQ(normal, Vec3::Zero());
}

TEST(Covariance, TinyCloudsDoNotCrash) {
  const PreprocessedCloud empty(std::vector<Vec3>{}, 10, 1e-3);
  EXPECT_TRUE(empty.empty());
  const PreprocessedCloud two(std::vector<Vec3>{Vec3(1, 0, 0), Vec3(0, 1, 0)}, 10, 1e-3);
  EXPECT_EQ(two.covariances()[0], Mat3::Identity());  // fewer than 3 neighbours
  EXPECT_EQ(two.normals()[0], Vec3::Zero());
}

}  // namespace
}  // namespace lion
