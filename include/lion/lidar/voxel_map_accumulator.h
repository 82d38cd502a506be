#pragma once
/// The map of a whole run: points in W accumulated into voxels of `leaf_size`, one centroid
/// per voxel (what `lion run --map` writes). Unbounded by design (it keeps the whole run);
/// memory grows with the explored volume, not with time: revisiting a place adds nothing.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lion/core/so3.h"

namespace lion {

class VoxelMapAccumulator {
 public:
  /// leaf_size > 0 [m]; throws std::invalid_argument otherwise.
  explicit VoxelMapAccumulator(double leaf_size);

  /// Adds points (non-finite ones and those beyond +-2^20 voxels are skipped).
  void add(const std::vector<Vec3>& points_W);
  std::size_t numVoxels() const { return voxels_.size(); }
  /// The voxel centroids, sorted by voxel key (deterministic).
  std::vector<Vec3> centroids() const;

 private:
  struct Sum {
    Vec3 sum = Vec3::Zero();
    std::size_t count = 0;
  };
  double leaf_size_;
  std::unordered_map<std::uint64_t, Sum> voxels_;
};

}  // namespace lion
