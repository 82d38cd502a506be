#include "lion/lidar/kd_tree.h"

#include <limits>
#include <nanoflann.hpp>

namespace lion {
namespace {

/// nanoflann dataset adaptor over a contiguous Vec3 buffer.
struct PointBuffer {
  const Vec3* points = nullptr;
  std::size_t count = 0;
  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<Eigen::Index>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointBuffer>, PointBuffer, 3,
                                                 std::size_t>;

/// Result set for one nearest neighbour inside a radius: the radius prunes the search.
struct NearestInRadius {
  double best_sq;
  std::size_t best_index = std::numeric_limits<std::size_t>::max();
  bool addPoint(double d, std::size_t i) {
    if (d < best_sq) {
      best_sq = d;
      best_index = i;
    }
    return true;
  }
  double worstDist() const { return best_sq; }
  bool full() const { return true; }
};

}  // namespace

struct KdTree::Impl {
  PointBuffer buffer;
  Tree tree;
  Impl(const Vec3* p, std::size_t n)
      : buffer{p, n}, tree(3, buffer, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

KdTree::KdTree(const Vec3* points, std::size_t num_points) : impl_(std::make_unique<Impl>(points, num_points)) {}
KdTree::~KdTree() = default;

std::size_t KdTree::size() const { return impl_->buffer.count; }

std::size_t KdTree::knn(const Vec3& q, std::size_t k, std::size_t* indices, double* sq_dists) const {
  if (impl_->buffer.count == 0 || k == 0) return 0;
  return impl_->tree.knnSearch(q.data(), k, indices, sq_dists);
}

bool KdTree::nearest(const Vec3& q, double max_sq_dist, std::size_t* index, double* sq_dist) const {
  if (impl_->buffer.count == 0) return false;
  NearestInRadius rs{max_sq_dist};
  impl_->tree.findNeighbors(rs, q.data(), nanoflann::SearchParams());
  if (rs.best_index == std::numeric_limits<std::size_t>::max()) return false;
  *index = rs.best_index;
  *sq_dist = rs.best_sq;
  return true;
}

}  // namespace lion
