#include <gtest/gtest.h>

#include <cmath>

#include "lidar/synthetic_scene.h"
#include "lion/lidar/observability.h"
#include "lion/lidar/voxel_grid.h"

namespace lion {
namespace {

/// Points on rectangles with their exact unit normals (pointing into the scene, towards
/// the origin for the room walls: the sign does not matter for A).
void withNormals(const std::vector<test::Rect>& rects, std::size_t n, unsigned seed, std::vector<Vec3>* pts,
                 std::vector<Vec3>* normals) {
  *pts = test::samplePoints(rects, n, seed);
  normals->clear();
  for (const Vec3& p : *pts) {
    // Which face: the coordinate equal to a face value.
    Vec3 nrm = Vec3::Zero();
    for (const auto& r : rects) {
      if (std::abs(p[r.axis] - r.value) < 1e-12) {
        nrm[r.axis] = 1.0;
        break;
      }
    }
    normals->push_back(nrm);
  }
}

ObservabilityConfig metric(ObservabilityMetric m) {
  ObservabilityConfig c;
  c.metric = m;
  return c;
}

TEST(Observability, BoxRoomMatchesClosedFormAndIsWellConditioned) {
  const auto room = test::boxFaces(Vec3(-5, -5, -5), Vec3(5, 5, 5));  // a cube around the sensor
  std::vector<Vec3> pts, nrm;
  withNormals(room, 6000, 1, &pts, &nrm);
  // Closed form: A_tt = sum n n^T = diag(points per axis).
  Vec3 count = Vec3::Zero();
  for (const auto& n : nrm) count += n.cwiseAbs();
  ASSERT_EQ(count.sum(), 6000.0);
  const ObservabilityResult r = computeObservability(pts, nrm, metric(ObservabilityMetric::kPaper));
  EXPECT_EQ(r.num_points, 6000u);
  EXPECT_NEAR((r.A_t - Mat3(count.asDiagonal())).norm(), 0.0, 1e-9);
  Vec3 sorted = count;
  std::sort(sorted.data(), sorted.data() + 3);
  EXPECT_NEAR((r.eigenvalues - sorted).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.kappa, sorted[2] / sorted[0], 1e-9);
  EXPECT_LT(r.kappa, 1.2);
  EXPECT_FALSE(r.degenerate);
  // A itself: H_i = [-(p x n)^T, -n^T] summed by brute force.
  Mat6 A = Mat6::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Vec6 h;
    h << -pts[i].cross(nrm[i]), -nrm[i];
    A += h * h.transpose();
  }
  EXPECT_LT((r.A - A).norm(), 1e-9 * A.norm());
}

TEST(Observability, SchurVariantEqualsMarginalInformation) {
  // An off-centre room with a pillar: rotation and translation are coupled.
  std::vector<test::Rect> rects = test::boxFaces(Vec3(-2, -3, -1), Vec3(9, 4, 2));
  for (const auto& f : test::boxFaces(Vec3(3, 0, -1), Vec3(4, 1, 2))) rects.push_back(f);
  std::vector<Vec3> pts, nrm;
  withNormals(rects, 8000, 2, &pts, &nrm);
  const ObservabilityResult paper = computeObservability(pts, nrm, metric(ObservabilityMetric::kPaper));
  const ObservabilityResult schur = computeObservability(pts, nrm, metric(ObservabilityMetric::kSchur));
  EXPECT_TRUE(schur.schur);
  // Oracle: the Schur complement is the inverse of the translation block of A^-1.
  const Mat6 Ainv = paper.A.inverse();
  const Mat3 marginal = Ainv.bottomRightCorner<3, 3>().inverse();
  EXPECT_LT((schur.A_t - marginal).norm(), 1e-8 * marginal.norm());
  EXPECT_LT((paper.A_t - paper.A.bottomRightCorner<3, 3>()).norm(), 1e-12);
  // Marginalizing rotation can only remove information.
  EXPECT_LE(schur.eigenvalues[0], paper.eigenvalues[0] + 1e-9);
  EXPECT_TRUE(std::isfinite(schur.kappa));
}

TEST(Observability, CorridorIsUnobservableAlongItsAxis) {
  // Two parallel walls and a floor, 60 m long along x.
  const std::vector<test::Rect> corridor = {{1, -1.5, Vec3(-30, -1.5, -1), Vec3(30, -1.5, 2)},
                                            {1, 1.5, Vec3(-30, 1.5, -1), Vec3(30, 1.5, 2)},
                                            {2, -1.0, Vec3(-30, -1.5, -1), Vec3(30, 1.5, -1)}};
  std::vector<Vec3> pts, nrm;
  withNormals(corridor, 6000, 3, &pts, &nrm);
  for (const ObservabilityMetric m : {ObservabilityMetric::kPaper, ObservabilityMetric::kSchur}) {
    const ObservabilityResult r = computeObservability(pts, nrm, metric(m));
    EXPECT_TRUE(std::isinf(r.kappa)) << cfg::enumName(m) << " kappa " << r.kappa;
    EXPECT_TRUE(r.degenerate);
    EXPECT_NEAR(std::abs(r.eigenvectors.col(0).x()), 1.0, 1e-9) << cfg::enumName(m);
    EXPECT_NEAR(r.eigenvalues[0], 0.0, 1e-9) << cfg::enumName(m);
  }
  // With normals estimated from the points' GICP covariances: still huge.
  const PreprocessedCloud cloud(voxelGridDownsample(test::samplePoints(corridor, 40000, 4, 0.002), 0.2).points, 10,
                                1e-3);
  const ObservabilityResult est = computeObservability(cloud, metric(ObservabilityMetric::kPaper));
  EXPECT_GT(est.kappa, 100.0);
  EXPECT_GT(std::abs(est.eigenvectors.col(0).x()), 0.99);
  // The same estimate in a closed room is small.
  const PreprocessedCloud room(
      voxelGridDownsample(test::samplePoints(test::boxFaces(Vec3(-5, -5, -2), Vec3(5, 5, 3)), 40000, 5, 0.002), 0.2).points,
      10, 1e-3);
  EXPECT_LT(computeObservability(room, metric(ObservabilityMetric::kPaper)).kappa, 3.0);
  EXPECT_LT(computeObservability(room, metric(ObservabilityMetric::kSchur)).kappa, 5.0);
}

TEST(Observability, EmptyAndMismatchedInput) {
  const ObservabilityResult r = computeObservability(std::vector<Vec3>{}, std::vector<Vec3>{}, metric(ObservabilityMetric::kPaper));
  EXPECT_EQ(r.num_points, 0u);
  EXPECT_TRUE(std::isinf(r.kappa));
  EXPECT_THROW(computeObservability(std::vector<Vec3>(2), std::vector<Vec3>(1), metric(ObservabilityMetric::kPaper)), std::invalid_argument);
}

}  // namespace
}  // namespace lion
