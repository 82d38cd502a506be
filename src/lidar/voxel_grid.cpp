#include "lion/lidar/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <utility>

namespace lion {
namespace {
constexpr double kHalfRange = 1048576.0;  // 2^20 voxels each side of the origin

bool inGrid(double v) { return v >= -kHalfRange && v < kHalfRange; }

int bitsFor(std::int64_t range) {
  int b = 0;
  while ((std::int64_t{1} << b) <= range) ++b;
  return b;
}

/// LSD radix sort of (key, index) pairs on the low `bits` key bits, 11 bits a pass;
/// stable, so equal keys keep their input order.
void radixSort(std::vector<std::pair<std::uint64_t, std::uint32_t>>& a,
               std::vector<std::pair<std::uint64_t, std::uint32_t>>& tmp, int bits) {
  constexpr int kDigit = 11;
  constexpr std::uint64_t kMask = (1u << kDigit) - 1u;
  tmp.resize(a.size());
  std::uint32_t count[1u << kDigit];
  for (int shift = 0; shift < bits; shift += kDigit) {
    std::fill(std::begin(count), std::end(count), 0u);
    for (const auto& e : a) ++count[(e.first >> shift) & kMask];
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t k = c;
      c = sum;
      sum += k;
    }
    for (const auto& e : a) tmp[count[(e.first >> shift) & kMask]++] = e;
    a.swap(tmp);
  }
}
}  // namespace

Eigen::Vector3i voxelIndex(const Vec3& p, double leaf_size) {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / leaf_size)), static_cast<int>(std::floor(p.y() / leaf_size)),
                         static_cast<int>(std::floor(p.z() / leaf_size)));
}

VoxelGridResult voxelGridDownsample(const std::vector<Vec3>& points, double leaf_size, const Vec3& grid_shift) {
  if (!(leaf_size > 0.0) || !std::isfinite(leaf_size)) {
    throw std::invalid_argument("voxel grid: leaf size must be positive and finite");
  }
  VoxelGridResult out;
  const double inv = 1.0 / leaf_size;
  // Integer voxel indices, then keys relative to the scan's bounding box: the key order is
  // the lexicographic (ix, iy, iz) order, with as few bits (radix passes) as the scan needs.
  thread_local std::vector<Eigen::Matrix<std::int64_t, 3, 1>> index;
  thread_local std::vector<std::uint32_t> source;
  thread_local std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed, tmp;
  index.clear();
  source.clear();
  Eigen::Matrix<std::int64_t, 3, 1> lo = Eigen::Matrix<std::int64_t, 3, 1>::Constant(std::numeric_limits<std::int64_t>::max());
  Eigen::Matrix<std::int64_t, 3, 1> hi = Eigen::Matrix<std::int64_t, 3, 1>::Constant(std::numeric_limits<std::int64_t>::min());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 s = (points[i] + grid_shift) * inv;
    const double fx = std::floor(s.x()), fy = std::floor(s.y()), fz = std::floor(s.z());
    if (!inGrid(fx) || !inGrid(fy) || !inGrid(fz)) {  // also rejects NaN
      ++out.dropped_out_of_grid;
      continue;
    }
    const Eigen::Matrix<std::int64_t, 3, 1> k(static_cast<std::int64_t>(fx), static_cast<std::int64_t>(fy),
                                              static_cast<std::int64_t>(fz));
    lo = lo.cwiseMin(k);
    hi = hi.cwiseMax(k);
    index.push_back(k);
    source.push_back(static_cast<std::uint32_t>(i));
  }
  if (index.empty()) return out;
  const int by = bitsFor(hi.y() - lo.y()), bz = bitsFor(hi.z() - lo.z());
  const int bits = bitsFor(hi.x() - lo.x()) + by + bz;  // <= 63 (21 bits per axis at most)
  keyed.resize(index.size());
  for (std::size_t n = 0; n < index.size(); ++n) {
    const Eigen::Matrix<std::int64_t, 3, 1> d = index[n] - lo;
    keyed[n] = {(static_cast<std::uint64_t>(d.x()) << (by + bz)) | (static_cast<std::uint64_t>(d.y()) << bz) |
                    static_cast<std::uint64_t>(d.z()),
                source[n]};
  }
  radixSort(keyed, tmp, bits);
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
