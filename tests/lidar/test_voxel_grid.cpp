#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "lion/lidar/voxel_grid.h"

namespace lion {
namespace {

std::vector<Vec3> randomPoints(std::size_t n, unsigned seed, double extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent);
  std::vector<Vec3> pts;
  for (std::size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

TEST(VoxelGrid, MatchesBruteForceCentroidsInKeyOrder) {
  const double leaf = 0.37;
  const std::vector<Vec3> pts = randomPoints(5000, 7, 3.0);
  // Brute force: std::map keyed by the voxel index triple (lexicographic = key order).
  std::map<std::array<long, 3>, std::pair<Vec3, int>> voxels;
  for (const auto& p : pts) {
    const std::array<long, 3> k{static_cast<long>(std::floor(p.x() / leaf)), static_cast<long>(std::floor(p.y() / leaf)),
                                static_cast<long>(std::floor(p.z() / leaf))};
    auto& v = voxels[k];
    if (v.second == 0) v.first.setZero();
    v.first += p;
    ++v.second;
  }
  const VoxelGridResult r = voxelGridDownsample(pts, leaf);
  ASSERT_EQ(r.points.size(), voxels.size());
  EXPECT_EQ(r.dropped_out_of_grid, 0u);
  std::size_t i = 0;
  for (const auto& [k, v] : voxels) {
    const Vec3 c = v.first / v.second;
    EXPECT_NEAR((r.points[i] - c).norm(), 0.0, 1e-12) << "voxel " << i;
    // The centroid lies in its voxel.
    EXPECT_EQ(voxelIndex(r.points[i], leaf), Eigen::Vector3i(int(k[0]), int(k[1]), int(k[2])));
    ++i;
  }
}

TEST(VoxelGrid, DeterministicAndOrderIndependentOfInputShuffleForSingletons) {
  const std::vector<Vec3> pts = randomPoints(2000, 3, 50.0);  // sparse: mostly one point per voxel
  std::vector<Vec3> shuffled = pts;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(11));
  const auto a = voxelGridDownsample(pts, 0.1);
  const auto b = voxelGridDownsample(pts, 0.1);
  const auto c = voxelGridDownsample(shuffled, 0.1);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.points.size(), c.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]);
    if (a.points.size() == pts.size()) {
      EXPECT_EQ(a.points[i], c.points[i]);  // singletons: order by key only
    }
  }
}

TEST(VoxelGrid, DropsNonFiniteAndFarPointsAndRejectsBadLeaf) {
  std::vector<Vec3> pts = {Vec3(0.1, 0.1, 0.1), Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0),
                           Vec3(1e9, 0, 0), Vec3(-0.1, 0.2, 0.05)};
  const auto r = voxelGridDownsample(pts, 0.5);
  EXPECT_EQ(r.dropped_out_of_grid, 2u);
  EXPECT_EQ(r.points.size(), 2u);  // (0.1..) in voxel (0,0,0), (-0.1..) in (-1,0,0)
  EXPECT_THROW(voxelGridDownsample(pts, 0.0), std::invalid_argument);
  EXPECT_THROW(voxelGridDownsample(pts, -1.0), std::invalid_argument);
  EXPECT_TRUE(voxelGridDownsample({}, 0.5).points.empty());
}

}  // namespace
}  // namespace lion
