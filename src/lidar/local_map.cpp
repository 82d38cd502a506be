#include "lion/lidar/local_map.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lion/config/field.h"
#include "lion/lidar/voxel_grid.h"

namespace lion {
namespace {

constexpr int kGridLimit = 1 << 20;  // voxel indices within +-2^20 (as voxel_grid.h)

bool inGrid(const Eigen::Vector3i& k) {
  return (k.array() > -kGridLimit).all() && (k.array() < kGridLimit).all();
}

/// The voxel of p; false when p is non-finite or outside the grid (checked before the
/// conversion to int, which would overflow).
bool gridKey(const Vec3& p, double size, Eigen::Vector3i* key) {
  const Vec3 scaled = p / size;
  if (!scaled.allFinite() || (scaled.array().abs() >= static_cast<double>(kGridLimit - 1)).any()) return false;
  *key = voxelIndex(p, size);
  return true;
}

/// Squared distance from coordinate x to the interval [lo, lo + size).
inline double axisGap2(double x, double lo, double size) {
  const double d = std::max({0.0, lo - x, x - (lo + size)});
  return d * d;
}

}  // namespace

LocalMap::LocalMap(const LocalMapConfig& config) : config_(config) { validateConfig(config_); }

LocalMap::Key LocalMap::pack(const Eigen::Vector3i& k) {
  const auto u = [](int x) { return static_cast<Key>(static_cast<std::uint32_t>(x + kGridLimit)) & 0x1FFFFF; };
  return (u(k.x()) << 42) | (u(k.y()) << 21) | u(k.z());
}

void LocalMap::clear() {
  index_.clear();
  voxels_.clear();
  free_voxels_.clear();
  points_.clear();
  covariances_.clear();
  normals_.clear();
  free_points_.clear();
  num_points_ = 0;
}

std::size_t LocalMap::memoryBytes() const {
  const std::size_t hash = index_.bucket_count() * sizeof(void*) + index_.size() * (sizeof(Key) + 4 + 2 * sizeof(void*));
  return voxels_.capacity() * sizeof(Voxel) + free_voxels_.capacity() * 4 + points_.capacity() * sizeof(Vec3) +
         covariances_.capacity() * sizeof(Mat3) + normals_.capacity() * sizeof(Vec3) + free_points_.capacity() * 4 +
         hash;
}

LocalMapInsertStats LocalMap::insert(const PreprocessedCloud& cloud_L, const Pose& T_W_L) {
  LocalMapInsertStats stats;
  const Mat3 R = T_W_L.linear();
  const auto& p = cloud_L.points();
  const auto& c = cloud_L.covariances();
  const auto& n = cloud_L.normals();
  for (std::size_t i = 0; i < p.size(); ++i) {
    insertPoint(T_W_L * p[i], R * c[i] * R.transpose(), R * n[i], stats);
  }
  const Vec3 center = T_W_L.translation();
  removeBeyondRadius(center, stats);
  enforceBudget(center, stats);
  return stats;
}

bool LocalMap::insertPoint(const Vec3& p_W, const Mat3& C_W, const Vec3& n_W, LocalMapInsertStats& stats) {
  Eigen::Vector3i key;
  if (!gridKey(p_W, config_.voxel_size, &key)) {
    ++stats.skipped_out_of_grid;
    return false;
  }
  const Key k = pack(key);
  auto it = index_.find(k);
  std::uint32_t v = 0;
  if (it == index_.end()) {
    if (!free_voxels_.empty()) {
      v = free_voxels_.back();
      free_voxels_.pop_back();
      voxels_[v] = Voxel{};
    } else {
      v = static_cast<std::uint32_t>(voxels_.size());
      voxels_.emplace_back();
    }
    voxels_[v].key = key;
    index_.emplace(k, v);
  } else {
    v = it->second;
  }
  Voxel& voxel = voxels_[v];
  if (voxel.count >= config_.max_points_per_voxel) {
    ++stats.skipped_full;
    return false;
  }
  const double min_d2 = config_.min_point_distance * config_.min_point_distance;
  for (int s = 0; s < voxel.count; ++s) {
    if ((points_[voxel.slots[s]] - p_W).squaredNorm() < min_d2) {
      ++stats.skipped_close;
      return false;
    }
  }
  const std::uint32_t j = allocatePoint();
  points_[j] = p_W;
  covariances_[j] = C_W;
  normals_[j] = n_W;
  voxel.slots[voxel.count++] = j;
  ++num_points_;
  ++stats.inserted;
  return true;
}

std::uint32_t LocalMap::allocatePoint() {
  if (!free_points_.empty()) {
    const std::uint32_t j = free_points_.back();
    free_points_.pop_back();
    return j;
  }
  points_.emplace_back();
  covariances_.emplace_back();
  normals_.emplace_back();
  return static_cast<std::uint32_t>(points_.size() - 1);
}

void LocalMap::removeVoxel(std::uint32_t v) {
  Voxel& voxel = voxels_[v];
  for (int s = 0; s < voxel.count; ++s) free_points_.push_back(voxel.slots[s]);
  num_points_ -= static_cast<std::size_t>(voxel.count);
  index_.erase(pack(voxel.key));
  voxel.count = 0;
  free_voxels_.push_back(v);
}

double LocalMap::voxelCenterDistance2(const Voxel& voxel, const Vec3& p) const {
  const Vec3 c = (voxel.key.cast<double>().array() + 0.5).matrix() * config_.voxel_size;
  return (c - p).squaredNorm();
}

void LocalMap::removeBeyondRadius(const Vec3& center, LocalMapInsertStats& stats) {
  const double r2 = config_.radius * config_.radius;
  for (std::uint32_t v = 0; v < voxels_.size(); ++v) {
    if (voxels_[v].count == 0) continue;  // free
    if (voxelCenterDistance2(voxels_[v], center) > r2) {
      stats.removed_far += static_cast<std::size_t>(voxels_[v].count);
      removeVoxel(v);
    }
  }
}

void LocalMap::enforceBudget(const Vec3& center, LocalMapInsertStats& stats) {
  const auto budget = static_cast<std::size_t>(config_.max_points);
  if (num_points_ <= budget) return;
  std::vector<std::pair<double, std::uint32_t>> by_distance;
  by_distance.reserve(index_.size());
  for (std::uint32_t v = 0; v < voxels_.size(); ++v) {
    if (voxels_[v].count > 0) by_distance.emplace_back(voxelCenterDistance2(voxels_[v], center), v);
  }
  std::sort(by_distance.begin(), by_distance.end(), std::greater<>());  // farthest first, ties by index
  for (const auto& [d2, v] : by_distance) {
    if (num_points_ <= budget) break;
    stats.removed_budget += static_cast<std::size_t>(voxels_[v].count);
    removeVoxel(v);
  }
}

bool LocalMap::nearest(const Vec3& q, double max_sq_dist, std::size_t* index, double* sq_dist) const {
  if (num_points_ == 0 || !(max_sq_dist > 0.0) || !std::isfinite(max_sq_dist)) return false;
  const double s = config_.voxel_size;
  Eigen::Vector3i k;
  if (!gridKey(q, s, &k)) return false;
  const int reach = static_cast<int>(std::ceil(std::sqrt(max_sq_dist) / s));
  double best = max_sq_dist;
  std::size_t best_index = 0;
  bool found = false;
  auto visit = [&](const Eigen::Vector3i& key) {
    const auto it = index_.find(pack(key));
    if (it == index_.end()) return;
    const Voxel& voxel = voxels_[it->second];
    for (int i = 0; i < voxel.count; ++i) {
      const std::uint32_t j = voxel.slots[i];
      const double d2 = (points_[j] - q).squaredNorm();
      if (d2 < best) {
        best = d2;
        best_index = j;
        found = true;
      }
    }
  };
  visit(k);  // the query's own voxel first: it usually holds the answer and prunes the rest
  for (int dx = -reach; dx <= reach; ++dx) {
    const double gx = axisGap2(q.x(), (k.x() + dx) * s, s);
    if (gx >= best) continue;
    for (int dy = -reach; dy <= reach; ++dy) {
      const double gxy = gx + axisGap2(q.y(), (k.y() + dy) * s, s);
      if (gxy >= best) continue;
      for (int dz = -reach; dz <= reach; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        if (gxy + axisGap2(q.z(), (k.z() + dz) * s, s) >= best) continue;
        const Eigen::Vector3i key(k.x() + dx, k.y() + dy, k.z() + dz);
        if (inGrid(key)) visit(key);
      }
    }
  }
  if (!found) return false;
  *index = best_index;
  *sq_dist = best;
  return true;
}

std::vector<Vec3> LocalMap::points() const {
  std::vector<Vec3> out;
  out.reserve(num_points_);
  for (const Voxel& voxel : voxels_) {
    for (int i = 0; i < voxel.count; ++i) out.push_back(points_[voxel.slots[i]]);
  }
  return out;
}

}  // namespace lion
