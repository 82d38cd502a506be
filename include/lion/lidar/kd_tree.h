#pragma once
/// k-d tree over 3D points (nanoflann, built once). The tree keeps a pointer to the
/// point buffer it was built on: that buffer must outlive the tree and must not be
/// reallocated (PreprocessedCloud guarantees both).
#include <cstddef>
#include <memory>
#include <vector>

#include "lion/core/so3.h"

namespace lion {

class KdTree {
 public:
  /// Builds over points[0 .. num_points). Empty input gives a tree that finds nothing.
  KdTree(const Vec3* points, std::size_t num_points);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  std::size_t size() const;

  /// Up to k nearest neighbours of q, closest first; returns how many were found.
  /// indices and sq_dists [m^2] must have room for k entries.
  std::size_t knn(const Vec3& q, std::size_t k, std::size_t* indices, double* sq_dists) const;

  /// The nearest neighbour closer than sqrt(max_sq_dist); false when there is none.
  bool nearest(const Vec3& q, double max_sq_dist, std::size_t* index, double* sq_dist) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion
