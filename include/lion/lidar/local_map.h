#pragma once
/// The local map of the scan-to-map front-end: recent keyframes' deskewed points in the
/// world frame W, each with its GICP covariance and normal (rotated from the keyframe's
/// PreprocessedCloud), in a voxel hash.
///
/// - Insertion: a point goes into the voxel of floor(p_W / voxel_size) unless that voxel
///   already holds max_points_per_voxel points or one closer than min_point_distance (the
///   first observations are kept, as in KISS-ICP and FAST-LIO2's map).
/// - Bounds: after each insertion, voxels farther than `radius` from the lidar position
///   are removed; above `max_points`, the farthest voxels go until the budget holds. Freed
///   storage is reused, so memory stays flat over any run length.
/// - Query: nearest(q, r) is the exact nearest map point within r (it visits the voxels
///   within r of q, closest first, and stops when no closer point can exist). Ties go to
///   the point found first: results are deterministic.
/// A map point's index (for point / covariance / normal) stays valid until its voxel is
/// removed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lion/config/estimator_config.h"
#include "lion/core/se3.h"
#include "lion/lidar/preprocessed_cloud.h"

namespace lion {

/// What one LocalMap::insert did.
struct LocalMapInsertStats {
  std::size_t inserted = 0;
  std::size_t skipped_close = 0;      ///< closer than min_point_distance to a voxel's point
  std::size_t skipped_full = 0;       ///< the voxel held max_points_per_voxel points
  std::size_t skipped_out_of_grid = 0;  ///< non-finite or beyond +-2^20 voxels
  std::size_t removed_far = 0;        ///< points of voxels beyond the radius
  std::size_t removed_budget = 0;     ///< points of voxels removed for the point budget
};

class LocalMap {
 public:
  static constexpr int kMaxPointsPerVoxel = 20;  ///< upper limit of local_map.max_points_per_voxel

  /// Validates the config (throws ConfigError).
  explicit LocalMap(const LocalMapConfig& config);

  /// Adds cloud_L (points, covariances, normals in L) placed at T_W_L, then applies the
  /// radius and the point budget around T_W_L's position.
  LocalMapInsertStats insert(const PreprocessedCloud& cloud_L, const Pose& T_W_L);
  void clear();

  std::size_t size() const { return num_points_; }  ///< map points
  bool empty() const { return num_points_ == 0; }
  std::size_t numVoxels() const { return index_.size(); }
  /// Bytes held by the point and voxel storage and the hash (capacity, not size).
  std::size_t memoryBytes() const;

  const Vec3& point(std::size_t j) const { return points_[j]; }        ///< in W [m]
  const Mat3& covariance(std::size_t j) const { return covariances_[j]; }  ///< in W
  const Vec3& normal(std::size_t j) const { return normals_[j]; }      ///< in W (zero if unknown)

  /// The nearest map point closer than sqrt(max_sq_dist) to q (in W); false when none.
  bool nearest(const Vec3& q, double max_sq_dist, std::size_t* index, double* sq_dist) const;

  /// Every map point (in voxel storage order), e.g. to save or draw the map.
  std::vector<Vec3> points() const;

  const LocalMapConfig& config() const { return config_; }

 private:
  struct Voxel {
    Eigen::Vector3i key = Eigen::Vector3i::Zero();
    int count = 0;
    std::array<std::uint32_t, kMaxPointsPerVoxel> slots{};
  };
  using Key = std::uint64_t;

  static Key pack(const Eigen::Vector3i& k);
  bool insertPoint(const Vec3& p_W, const Mat3& C_W, const Vec3& n_W, LocalMapInsertStats& stats);
  std::uint32_t allocatePoint();
  void removeVoxel(std::uint32_t v);
  void removeBeyondRadius(const Vec3& center, LocalMapInsertStats& stats);
  void enforceBudget(const Vec3& center, LocalMapInsertStats& stats);
  double voxelCenterDistance2(const Voxel& voxel, const Vec3& p) const;

  LocalMapConfig config_;
  std::unordered_map<Key, std::uint32_t> index_;  ///< voxel key -> voxels_ index
  std::vector<Voxel> voxels_;
  std::vector<std::uint32_t> free_voxels_;
  std::vector<Vec3> points_;
  std::vector<Mat3> covariances_;
  std::vector<Vec3> normals_;
  std::vector<std::uint32_t> free_points_;
  std::size_t num_points_ = 0;
};

}  // namespace lion
