#include "lion/lidar/voxel_map_accumulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lion {
namespace {

constexpr double kGridLimit = 1 << 20;

std::uint64_t axisKey(double x) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x)) + (1 << 20)); }

}  // namespace

VoxelMapAccumulator::VoxelMapAccumulator(double leaf_size) : leaf_size_(leaf_size) {
  if (!(leaf_size > 0.0) || !std::isfinite(leaf_size)) {
    throw std::invalid_argument("map voxel size must be positive and finite");
  }
}

void VoxelMapAccumulator::add(const std::vector<Vec3>& points_W) {
  for (const Vec3& p : points_W) {
    const Vec3 s = p / leaf_size_;
    if (!s.allFinite() || (s.array().abs() >= kGridLimit - 1).any()) continue;
    const std::uint64_t key = (axisKey(s.x()) << 42) | (axisKey(s.y()) << 21) | axisKey(s.z());
    Sum& v = voxels_[key];
    v.sum += p;
    ++v.count;
  }
}

std::vector<Vec3> VoxelMapAccumulator::centroids() const {
  std::vector<std::pair<std::uint64_t, Vec3>> keyed;
  keyed.reserve(voxels_.size());
  for (const auto& [key, v] : voxels_) keyed.emplace_back(key, v.sum / static_cast<double>(v.count));
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec3> out;
  out.reserve(keyed.size());
  for (const auto& kv : keyed) out.push_back(kv.second);
  return out;
}

}  // namespace lion
