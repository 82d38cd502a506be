#pragma once
/// A registration-ready cloud: points, GICP covariances, surface normals and the k-d tree,
/// all computed once. The estimator aligns scan k to scan k-1, so the cloud built for a
/// scan as GICP source is reused unchanged as the next alignment's target.
#include <cstddef>
#include <memory>
#include <vector>

#include "lion/core/so3.h"
#include "lion/lidar/kd_tree.h"

namespace lion {

class PreprocessedCloud {
 public:
  /// Builds the tree over points_L and the regularized covariances from the
  /// num_neighbors nearest neighbours (see covariance.h). Points are in the cloud's own
  /// frame (for a deskewed scan: the lidar frame at the scan end time).
  PreprocessedCloud(std::vector<Vec3> points_L, int num_neighbors, double covariance_epsilon);

  PreprocessedCloud(const PreprocessedCloud&) = delete;
  PreprocessedCloud& operator=(const PreprocessedCloud&) = delete;

  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const std::vector<Vec3>& points() const { return points_; }
  /// Regularized GICP covariances [m^2] (plane-like: eigenvalues (1, 1, eps)).
  const std::vector<Mat3>& covariances() const { return covariances_; }
  /// Unit normals: eigenvector of the smallest eigenvalue of the raw neighbourhood
  /// covariance (sign: towards the frame origin, i.e. the sensor).
  const std::vector<Vec3>& normals() const { return normals_; }
  const KdTree& tree() const { return *tree_; }

 private:
  std::vector<Vec3> points_;
  std::vector<Mat3> covariances_;
  std::vector<Vec3> normals_;
  std::unique_ptr<KdTree> tree_;
};

using PreprocessedCloudPtr = std::shared_ptr<const PreprocessedCloud>;

}  // namespace lion
