#include "lion/lidar/local_map.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

#include "lidar/synthetic_scene.h"
#include "lion/config/field.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/observability.h"
#include "lion/lidar/voxel_grid.h"

namespace lion {
namespace {

PreprocessedCloud makeCloud(const std::vector<Vec3>& pts, double voxel = 0.2) {
  return PreprocessedCloud(voxelGridDownsample(pts, voxel).points, 10, 1e-3);
}

/// Oracle: brute-force nearest map point within sqrt(max_d2).
bool bruteNearest(const LocalMap& map, const Vec3& q, double max_d2, double* best) {
  bool found = false;
  *best = max_d2;
  for (const Vec3& p : map.points()) {
    const double d2 = (p - q).squaredNorm();
    if (d2 < *best) {
      *best = d2;
      found = true;
    }
  }
  return found;
}

TEST(LocalMap, NearestMatchesBruteForceForRadiiBelowAndAboveTheVoxelSize) {
  for (const double voxel : {0.3, 1.0}) {
    LocalMapConfig cfg;
    cfg.voxel_size = voxel;
    cfg.min_point_distance = 0.05;
    LocalMap map(cfg);
    const PreprocessedCloud cloud = makeCloud(test::samplePoints(test::structuredRoom(), 20000, 3, 0.01), 0.1);
    map.insert(cloud, makePose(expSO3(Vec3(0.1, -0.2, 0.3)), Vec3(0.5, -0.3, 0.2)));
    ASSERT_GT(map.size(), 1000u);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-7.0, 7.0);
    for (int k = 0; k < 2000; ++k) {
      const Vec3 q(u(rng), 0.6 * u(rng), 0.3 * u(rng));
      const double r = (k % 3 == 0) ? 0.2 : (k % 3 == 1) ? 1.0 : 2.5;
      double expected = 0.0, got = 0.0;
      std::size_t j = 0;
      const bool want = bruteNearest(map, q, r * r, &expected);
      ASSERT_EQ(map.nearest(q, r * r, &j, &got), want) << "voxel " << voxel << " query " << k;
      if (want) {
        EXPECT_DOUBLE_EQ(got, expected);
        EXPECT_DOUBLE_EQ((map.point(j) - q).squaredNorm(), got);
      }
    }
  }
}

TEST(LocalMap, InsertPlacesPointsCovariancesAndNormalsInTheWorld) {
  LocalMapConfig cfg;
  cfg.min_point_distance = 0.0;
  LocalMap map(cfg);
  const PreprocessedCloud cloud = makeCloud(test::samplePoints(test::structuredRoom(), 3000, 5), 0.5);
  const Pose T_W_L = makePose(expSO3(Vec3(0.0, 0.0, 0.7)), Vec3(10.0, 2.0, 0.5));
  const LocalMapInsertStats s = map.insert(cloud, T_W_L);
  EXPECT_EQ(s.inserted + s.skipped_full, cloud.size());
  for (std::size_t i = 0; i < cloud.size(); i += 37) {
    std::size_t j = 0;
    double d2 = 0.0;
    const Vec3 p_W = T_W_L * cloud.points()[i];
    ASSERT_TRUE(map.nearest(p_W, 1e-6, &j, &d2));
    if (d2 > 0.0) continue;  // a different point at the same place (the voxel was full)
    const Mat3 R = T_W_L.linear();
    EXPECT_TRUE(map.covariance(j).isApprox(R * cloud.covariances()[i] * R.transpose(), 1e-12));
    EXPECT_TRUE(map.normal(j).isApprox(R * cloud.normals()[i], 1e-12));
  }
}

TEST(LocalMap, KeepsAtMostMaxPointsPerVoxelAndNoTwoCloserThanTheMinimumDistance) {
  LocalMapConfig cfg;
  cfg.voxel_size = 1.0;
  cfg.max_points_per_voxel = 5;
  cfg.min_point_distance = 0.3;
  LocalMap map(cfg);
  const auto pts = test::samplePoints(test::structuredRoom(), 20000, 9, 0.0);
  map.insert(makeCloud(pts, 0.05), Pose::Identity());
  const std::vector<Vec3> mp = map.points();
  std::map<std::tuple<int, int, int>, int> per_voxel;
  for (const Vec3& p : mp) {
    const Eigen::Vector3i k = voxelIndex(p, 1.0);
    ++per_voxel[{k.x(), k.y(), k.z()}];
  }
  for (const auto& [key, n] : per_voxel) EXPECT_LE(n, 5);
  for (std::size_t a = 0; a < mp.size(); ++a) {
    for (std::size_t b = a + 1; b < mp.size(); ++b) {
      if (voxelIndex(mp[a], 1.0) == voxelIndex(mp[b], 1.0)) {
        ASSERT_GE((mp[a] - mp[b]).norm(), 0.3);
      }
    }
  }
  EXPECT_EQ(map.numVoxels(), per_voxel.size());
}

TEST(LocalMap, RadiusAndBudgetBoundTheMapAndMemoryStaysFlatAlongALongCorridor) {
  LocalMapConfig cfg;
  cfg.radius = 30.0;
  cfg.max_points = 4000;
  LocalMap map(cfg);
  // A 3 x 3 m corridor, 20 m of it seen per keyframe, the sensor moving 2 m per keyframe.
  const auto corridor = test::boxFaces(Vec3(-10, -1.5, -1.5), Vec3(10, 1.5, 1.5));
  std::size_t bytes_at_100 = 0;
  for (int k = 0; k < 400; ++k) {
    const PreprocessedCloud cloud = makeCloud(test::samplePoints(corridor, 4000, 100 + k, 0.01), 0.3);
    const Pose T_W_L = makePose(Mat3::Identity(), Vec3(2.0 * k, 0.0, 0.0));
    map.insert(cloud, T_W_L);
    ASSERT_LE(map.size(), 4000u);
    for (const Vec3& p : map.points()) ASSERT_LE((p - T_W_L.translation()).norm(), 30.0 + 1.0);
    if (k == 100) bytes_at_100 = map.memoryBytes();
  }
  EXPECT_GT(bytes_at_100, 0u);
  EXPECT_LE(map.memoryBytes(), bytes_at_100 * 11 / 10) << "storage grew after the map reached its bounds";
  map.clear();
  EXPECT_TRUE(map.empty());
  std::size_t j = 0;
  double d2 = 0.0;
  EXPECT_FALSE(map.nearest(Vec3::Zero(), 100.0, &j, &d2));
}

TEST(LocalMap, IgnoresNonFiniteAndOutOfGridPoints) {
  LocalMap map(LocalMapConfig{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PreprocessedCloud cloud({Vec3(1, 2, 3), Vec3(nan, 0, 0), Vec3(1e12, 0, 0), Vec3(2, 2, 3), Vec3(3, 2, 3),
                                 Vec3(1, 3, 3), Vec3(1, 2, 4), Vec3(2, 3, 4)},
                                5, 1e-3);
  const LocalMapInsertStats s = map.insert(cloud, Pose::Identity());
  EXPECT_EQ(s.skipped_out_of_grid, 2u);
  EXPECT_EQ(map.size(), 6u);
  std::size_t j = 0;
  double d2 = 0.0;
  EXPECT_FALSE(map.nearest(Vec3(nan, 0, 0), 1.0, &j, &d2));
  EXPECT_FALSE(map.nearest(Vec3(1e300, 0, 0), 1.0, &j, &d2));
}

TEST(LocalMap, RejectsAnInvalidConfig) {
  LocalMapConfig cfg;
  cfg.voxel_size = 0.0;
  EXPECT_THROW(LocalMap{cfg}, ConfigError);
  cfg = LocalMapConfig{};
  cfg.max_points_per_voxel = LocalMap::kMaxPointsPerVoxel + 1;
  EXPECT_THROW(LocalMap{cfg}, ConfigError);
}

TEST(LocalMap, GicpAgainstTheMapRecoversTheScanPoseInTheWorld) {
  const auto room = test::structuredRoom();
  LocalMapConfig cfg;
  cfg.min_point_distance = 0.1;
  LocalMap map(cfg);
  // The map from two keyframes seen at known poses.
  const Pose T_W_L0 = makePose(expSO3(Vec3(0.0, 0.0, 0.3)), Vec3(1.0, 0.5, 0.0));
  const Pose T_W_L1 = makePose(expSO3(Vec3(0.02, 0.0, -0.2)), Vec3(-0.5, 0.2, 0.1));
  for (const auto& [T, seed] : {std::pair{T_W_L0, 11u}, std::pair{T_W_L1, 12u}}) {
    map.insert(makeCloud(test::transformPoints(T.inverse(), test::samplePoints(room, 40000, seed, 0.002))), T);
  }
  const Gicp gicp(GicpConfig{});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    const Pose T_true = makePose(expSO3(Vec3(0.05 * u(rng), 0.05 * u(rng), 0.5 * u(rng))), Vec3(u(rng), u(rng), 0.2 * u(rng)));
    const PreprocessedCloud scan = makeCloud(test::transformPoints(T_true.inverse(), test::samplePoints(room, 40000, 50 + trial, 0.002)));
    const Pose guess = T_true * makePose(expSO3(Vec3(0.0, 0.01, 0.05)), Vec3(0.2, -0.15, 0.05));
    const GicpResult r = gicp.align(map, scan, guess);
    EXPECT_TRUE(r.converged) << trial;
    EXPECT_LT(test::translationError(r.T_target_source, T_true), 0.01) << trial;
    EXPECT_LT(test::rotationErrorDeg(r.T_target_source, T_true), 0.1) << trial;
    EXPECT_GT(r.num_inliers, scan.size() * 9 / 10) << trial;
  }
}

TEST(LocalMap, MapObservabilityOfAScanAgainstItselfIsTheScansOwn) {
  // Oracle: a map made of one scan at T_W_L, matched at T_W_L: every point finds itself,
  // with its own normal rotated there and back, so A is the scan's A.
  const PreprocessedCloud scan = makeCloud(test::samplePoints(test::structuredRoom(), 20000, 21, 0.005), 0.3);
  LocalMapConfig cfg;
  cfg.min_point_distance = 0.0;
  cfg.voxel_size = 0.3;  // one downsampled point per voxel: every point is kept
  LocalMap map(cfg);
  const Pose T_W_L = makePose(expSO3(Vec3(0.3, -0.1, 1.2)), Vec3(4.0, -2.0, 1.0));
  map.insert(scan, T_W_L);
  GicpConfig gc;
  gc.max_correspondence_distance = 0.05;
  const Gicp gicp(gc);
  const auto matches = gicp.correspondences(map, scan, T_W_L);
  const ObservabilityConfig oc;
  const ObservabilityResult own = computeObservability(scan, oc);
  const ObservabilityResult on_map = computeMapObservability(scan, map, matches, T_W_L, oc);
  ASSERT_EQ(matches.size(), scan.size());
  EXPECT_EQ(on_map.num_points, own.num_points);
  EXPECT_TRUE(on_map.A.isApprox(own.A, 1e-9));
  EXPECT_NEAR(on_map.kappa, own.kappa, 1e-6 * own.kappa);
}

TEST(LocalMap, MapObservabilityFlagsACorridorAndNotARoom) {
  const ObservabilityConfig oc;
  const Gicp gicp(GicpConfig{});
  for (const bool corridor : {true, false}) {
    const auto rects = corridor ? test::boxFaces(Vec3(-40, -1.5, -1.5), Vec3(40, 1.5, 1.5)) : test::structuredRoom();
    LocalMap map(LocalMapConfig{});
    map.insert(makeCloud(test::samplePoints(rects, 40000, 31, 0.002), 0.3), Pose::Identity());
    const PreprocessedCloud scan = makeCloud(test::samplePoints(rects, 40000, 32, 0.002), 0.3);
    const auto matches = gicp.correspondences(map, scan, Pose::Identity());
    const ObservabilityResult o = computeMapObservability(scan, map, matches, Pose::Identity(), oc);
    EXPECT_EQ(o.degenerate, corridor) << "kappa " << o.kappa;
  }
}

}  // namespace
}  // namespace lion
