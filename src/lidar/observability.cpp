#include "lion/lidar/observability.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lion {

ObservabilityResult computeObservability(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                         const ObservabilityConfig& config) {
  if (points.size() != normals.size()) throw std::invalid_argument("observability: points and normals differ in size");
  ObservabilityResult out;
  out.schur = config.metric == ObservabilityMetric::kSchur;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& n = normals[i];
    if (!(n.squaredNorm() > 0.0) || !n.allFinite() || !points[i].allFinite()) continue;
    Vec6 h;
    h.head<3>() = -points[i].cross(n);
    h.tail<3>() = -n;
    out.A.selfadjointView<Eigen::Lower>().rankUpdate(h);
    ++out.num_points;
  }
  out.A = out.A.selfadjointView<Eigen::Lower>();
  return observabilityFromInformation(out.A, out.num_points, config);
}

ObservabilityResult observabilityFromInformation(const Mat6& A, std::size_t num_points, const ObservabilityConfig& config) {
  ObservabilityResult out;
  out.A = A;
  out.num_points = num_points;
  out.schur = config.metric == ObservabilityMetric::kSchur;
  const Mat3 A_rr = out.A.topLeftCorner<3, 3>();
  const Mat3 A_rt = out.A.topRightCorner<3, 3>();
  const Mat3 A_tt = out.A.bottomRightCorner<3, 3>();
  if (out.schur) {
    // A_rr^-1 through a pseudo-inverse-safe eigen solve: a singular A_rr (e.g. a single
    // plane) leaves the unconstrained rotation directions out of the complement.
    Eigen::SelfAdjointEigenSolver<Mat3> es(A_rr);
    const Vec3 ev = es.eigenvalues();
    const double tol = 1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff());
    Vec3 inv_ev;
    for (int k = 0; k < 3; ++k) inv_ev[k] = ev[k] > tol ? 1.0 / ev[k] : 0.0;
    const Mat3 A_rr_pinv = es.eigenvectors() * inv_ev.asDiagonal() * es.eigenvectors().transpose();
    out.A_t = A_tt - A_rt.transpose() * A_rr_pinv * A_rt;
    out.A_t = 0.5 * (out.A_t + out.A_t.transpose()).eval();
  } else {
    out.A_t = A_tt;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> es(out.A_t);
  out.eigenvalues = es.eigenvalues();
  out.eigenvectors = es.eigenvectors();
  const double lmin = out.eigenvalues.cwiseAbs().minCoeff();
  const double lmax = out.eigenvalues.cwiseAbs().maxCoeff();
  // Relative to the largest eigenvalue, anything below 1e-12 is rounding: unobservable.
  out.kappa = (lmax > 0.0 && lmin > 1e-12 * lmax) ? lmax / lmin : std::numeric_limits<double>::infinity();
  out.degenerate = out.kappa > config.kappa_threshold;
  return out;
}

ObservabilityResult computeObservability(const PreprocessedCloud& cloud, const ObservabilityConfig& config) {
  return computeObservability(cloud.points(), cloud.normals(), config);
}

ObservabilityResult computeMapObservability(const PreprocessedCloud& scan_L, const LocalMap& map,
                                            const std::vector<GicpCorrespondence>& matches, const Pose& T_W_L,
                                            const ObservabilityConfig& config) {
  std::vector<Vec3> points, normals;
  points.reserve(matches.size());
  normals.reserve(matches.size());
  const Mat3 R_L_W = T_W_L.linear().transpose();
  for (const GicpCorrespondence& m : matches) {
    points.push_back(scan_L.points()[m.source]);
    normals.push_back(R_L_W * map.normal(m.target));
  }
  return computeObservability(points, normals, config);
}

}  // namespace lion
