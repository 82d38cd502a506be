#include "lion/lidar/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace lion {
namespace {
constexpr std::int64_t kHalfRange = std::int64_t{1} << 20;  // 21 bits per axis

/// Packs three voxel indices (each in [-2^20, 2^20)) into one key whose order is the
/// lexicographic order of (ix, iy, iz).
std::uint64_t packKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return (static_cast<std::uint64_t>(ix + kHalfRange) << 42) | (static_cast<std::uint64_t>(iy + kHalfRange) << 21) |
         static_cast<std::uint64_t>(iz + kHalfRange);
}

bool inGrid(double v) { return v >= -static_cast<double>(kHalfRange) && v < static_cast<double>(kHalfRange); }

/// LSD radix sort of (key, index) pairs on the 63 key bits, 16 bits a pass; stable, so
/// equal keys keep their input order.
void radixSort(std::vector<std::pair<std::uint64_t, std::uint32_t>>& a) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> tmp(a.size());
  std::vector<std::uint32_t> count(1u << 16);
  for (int shift = 0; shift < 64; shift += 16) {
    std::fill(count.begin(), count.end(), 0u);
    for (const auto& e : a) ++count[(e.first >> shift) & 0xFFFFu];
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t k = c;
      c = sum;
      sum += k;
    }
    for (const auto& e : a) tmp[count[(e.first >> shift) & 0xFFFFu]++] = e;
    a.swap(tmp);
  }
}
}  // namespace

Eigen::Vector3i voxelIndex(const Vec3& p, double leaf_size) {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / leaf_size)), static_cast<int>(std::floor(p.y() / leaf_size)),
                         static_cast<int>(std::floor(p.z() / leaf_size)));
}

VoxelGridResult voxelGridDownsample(const std::vector<Vec3>& points, double leaf_size) {
  if (!(leaf_size > 0.0) || !std::isfinite(leaf_size)) {
    throw std::invalid_argument("voxel grid: leaf size must be positive and finite");
  }
  VoxelGridResult out;
  const double inv = 1.0 / leaf_size;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  keyed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 s = points[i] * inv;
    const double fx = std::floor(s.x()), fy = std::floor(s.y()), fz = std::floor(s.z());
    if (!inGrid(fx) || !inGrid(fy) || !inGrid(fz)) {  // also rejects NaN
      ++out.dropped_out_of_grid;
      continue;
    }
    keyed.emplace_back(packKey(static_cast<std::int64_t>(fx), static_cast<std::int64_t>(fy), static_cast<std::int64_t>(fz)),
                       static_cast<std::uint32_t>(i));
  }
  radixSort(keyed);
  for (std::size_t b = 0; b < keyed.size();) {
    std::size_t e = b;
    Vec3 sum = Vec3::Zero();
    while (e < keyed.size() && keyed[e].first == keyed[b].first) sum += points[keyed[e++].second];
    out.points.push_back(sum / static_cast<double>(e - b));
    b = e;
  }
  return out;
}

}  // namespace lion
