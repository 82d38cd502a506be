#include "lion/lidar/covariance.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace lion {

Mat3 regularizePlaneCovariance(const Mat3& raw, double epsilon, Vec3* normal) {
  if (!raw.allFinite() || raw.squaredNorm() <= 0.0) {
    if (normal) normal->setZero();
    return Mat3::Identity();
  }
  // Scale-free: the closed-form solver is accurate enough for the plane structure and
  // several times faster than the iterative one.
  const double scale = raw.cwiseAbs().maxCoeff();
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(raw / scale);
  const Mat3& U = es.eigenvectors();  // columns, ascending eigenvalues
  if (normal) *normal = U.col(0);
  const Vec3 d(epsilon, 1.0, 1.0);
  return U * d.asDiagonal() * U.transpose();
}

PointCovariances estimateCovariances(const std::vector<Vec3>& points, const KdTree& tree, int k, double epsilon) {
  PointCovariances out;
  const std::size_t n = points.size();
  out.covariances.assign(n, Mat3::Identity());
  out.normals.assign(n, Vec3::Zero());
  const std::size_t kk = static_cast<std::size_t>(std::max(k, 3));
  std::vector<std::size_t> idx(kk);
  std::vector<double> d2(kk);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t found = tree.knn(points[i], kk, idx.data(), d2.data());
    if (found < 3) continue;
    Vec3 sum = Vec3::Zero();
    Mat3 sum2 = Mat3::Zero();
    for (std::size_t j = 0; j < found; ++j) {
      const Vec3& p = points[idx[j]];
      sum += p;
      sum2.noalias() += p * p.transpose();
    }
    const double inv = 1.0 / static_cast<double>(found);
    const Vec3 mean = sum * inv;
    const Mat3 raw = sum2 * inv - mean * mean.transpose();
    Vec3 nrm;
    out.covariances[i] = regularizePlaneCovariance(raw, epsilon, &nrm);
    if (nrm.dot(points[i]) > 0.0) nrm = -nrm;  // face the sensor at the origin
    out.normals[i] = nrm;
  }
  return out;
}

}  // namespace lion
