#pragma once
/// Voxel-grid downsampling: one point per occupied voxel, the centroid of its points.
/// Deterministic: voxels are output sorted by voxel key (x, then y, then z index) and
/// each centroid sums its points in input order.
#include <cstddef>
#include <vector>

#include "lion/core/so3.h"

namespace lion {

struct VoxelGridResult {
  std::vector<Vec3> points;          ///< centroids, sorted by voxel key
  std::size_t dropped_out_of_grid = 0;  ///< points beyond +-2^20 voxels of the origin (or non-finite)
};

/// leaf_size > 0 [m]; throws std::invalid_argument otherwise. grid_shift moves the grid:
/// a point p falls in the voxel of p + grid_shift (its centroid stays in p's frame), so a
/// caller can anchor the grid in the world instead of the sensor (see preprocess.h).
VoxelGridResult voxelGridDownsample(const std::vector<Vec3>& points, double leaf_size,
                                    const Vec3& grid_shift = Vec3::Zero());

/// The integer voxel index of p along each axis: floor(p / leaf_size).
Eigen::Vector3i voxelIndex(const Vec3& p, double leaf_size);

}  // namespace lion
