#include "lion/lidar/voxel_map_accumulator.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace lion {
namespace {

TEST(VoxelMapAccumulator, OneCentroidPerVoxelOverEveryAddedCloud) {
  VoxelMapAccumulator map(1.0);
  map.add({Vec3(0.2, 0.2, 0.2), Vec3(0.4, 0.6, 0.8), Vec3(5.5, 0.5, 0.5)});
  map.add({Vec3(0.6, 0.4, 0.2), Vec3(-0.5, -0.5, -0.5)});  // revisits voxel (0,0,0), adds (-1,-1,-1)
  const std::vector<Vec3> c = map.centroids();
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(map.numVoxels(), 3u);
  // Sorted by key: (-1,-1,-1), (0,0,0), (5,0,0).
  EXPECT_TRUE(c[0].isApprox(Vec3(-0.5, -0.5, -0.5)));
  EXPECT_TRUE(c[1].isApprox(Vec3(0.4, 0.4, 0.4)));
  EXPECT_TRUE(c[2].isApprox(Vec3(5.5, 0.5, 0.5)));
}

TEST(VoxelMapAccumulator, SkipsNonFiniteAndFarPointsAndRejectsABadLeaf) {
  VoxelMapAccumulator map(0.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  map.add({Vec3(nan, 0, 0), Vec3(1e12, 0, 0), Vec3(1, 1, 1)});
  EXPECT_EQ(map.numVoxels(), 1u);
  EXPECT_THROW(VoxelMapAccumulator{0.0}, std::invalid_argument);
  EXPECT_THROW(VoxelMapAccumulator{nan}, std::invalid_argument);
}

}  // namespace
}  // namespace lion
