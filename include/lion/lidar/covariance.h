#pragma once
/// Per-point covariances for GICP (Segal et al. 2009): the covariance of each point's k
/// nearest neighbours, regularized to a plane model: eigenvalues replaced by (1, 1, eps)
/// with the eigenvectors kept, so the covariance says "somewhere on this plane".
#include <cstddef>
#include <vector>

#include "lion/core/so3.h"
#include "lion/lidar/kd_tree.h"

namespace lion {

struct PointCovariances {
  std::vector<Mat3> covariances;  ///< regularized [m^2-free: unit in-plane, eps normal]
  std::vector<Vec3> normals;      ///< smallest-eigenvalue eigenvectors, facing the origin
};

/// Regularizes a raw neighbourhood covariance: R diag(1, 1, eps) R^T with R the
/// eigenvectors (ascending eigenvalue order); also returns the normal (eigenvector of
/// the smallest eigenvalue). A degenerate (all-zero) input gives eps-free identity-like
/// diag(1, 1, 1) and a zero normal.
Mat3 regularizePlaneCovariance(const Mat3& raw, double epsilon, Vec3* normal);

/// Covariances of every point from its k nearest neighbours in tree (built over points).
/// Points with fewer than 3 neighbours get the identity and a zero normal.
PointCovariances estimateCovariances(const std::vector<Vec3>& points, const KdTree& tree, int k, double epsilon);

}  // namespace lion
