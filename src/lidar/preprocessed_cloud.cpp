#include "lion/lidar/preprocessed_cloud.h"

#include "lion/lidar/covariance.h"

namespace lion {

PreprocessedCloud::PreprocessedCloud(std::vector<Vec3> points_L, int num_neighbors, double covariance_epsilon)
    : points_(std::move(points_L)) {
  tree_ = std::make_unique<KdTree>(points_.data(), points_.size());
  PointCovariances c = estimateCovariances(points_, *tree_, num_neighbors, covariance_epsilon);
  covariances_ = std::move(c.covariances);
  normals_ = std::move(c.normals);
}

}  // namespace lion
