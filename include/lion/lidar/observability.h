#pragma once
/// The paper's observability metric (after Gelfand et al. 2003): the point-to-plane ICP
/// information A = sum H_i^T H_i, H_i = [-(p_i x n_i)^T, -n_i^T] (ordering [rot; trans],
/// as se3.h), and the condition number of its translational block,
///   paper: kappa(A_tt) = |lambda_max| / |lambda_min|,
///   schur: kappa(A_tt - A_rt^T A_rr^-1 A_rt) (translation information once rotation is
///          marginalized out, i.e. with the rotation-translation coupling).
/// Points and normals are in the scan's own frame (rotation about the sensor origin).
#include <cstddef>
#include <vector>

#include "lion/config/estimator_config.h"
#include "lion/core/se3.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/local_map.h"
#include "lion/lidar/preprocessed_cloud.h"

namespace lion {

struct ObservabilityResult {
  Mat6 A = Mat6::Zero();
  Mat3 A_t = Mat3::Zero();        ///< the 3x3 translational matrix the metric used
  Vec3 eigenvalues = Vec3::Zero();  ///< of A_t, ascending
  Mat3 eigenvectors = Mat3::Identity();  ///< columns, matching eigenvalues; col(0) least observable
  /// |lambda_max| / |lambda_min|; +infinity when lambda_min is 0 (or no points).
  double kappa = 0.0;
  bool schur = false;             ///< which metric
  bool degenerate = false;        ///< kappa > config.kappa_threshold
  std::size_t num_points = 0;     ///< points with a valid (non-zero) normal
};

/// A and the metric from points and unit normals (zero normals are skipped).
ObservabilityResult computeObservability(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                         const ObservabilityConfig& config);

/// The metric of an information matrix A already summed (e.g. to evaluate both metrics of
/// one scan without a second pass over its points).
ObservabilityResult observabilityFromInformation(const Mat6& A, std::size_t num_points, const ObservabilityConfig& config);

/// Same from a preprocessed (aligned) scan: its points and its GICP-covariance normals.
ObservabilityResult computeObservability(const PreprocessedCloud& cloud, const ObservabilityConfig& config);

/// The same for a scan matched to the local map: each matched scan point (in L) with the
/// normal of its map point rotated into L (the map's surface where the scan saw it), so
/// kappa describes the constraint the scan-to-map match really had.
ObservabilityResult computeMapObservability(const PreprocessedCloud& scan_L, const LocalMap& map,
                                            const std::vector<GicpCorrespondence>& matches, const Pose& T_W_L,
                                            const ObservabilityConfig& config);

}  // namespace lion
