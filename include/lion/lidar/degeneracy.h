#pragma once
/// Degeneracy-aware lidar information (beyond the paper; in the spirit of
/// Zhang et al. 2016 and Hinduja et al. 2019). The information H of a GICP relative pose
/// ([rot; trans], as the GICP Hessian) is examined in translation, with rotation
/// eliminated (Schur complement S = H_tt - H_tr H_rr^-1 H_rt, so rotation-translation
/// coupling is accounted for). A translation direction d (unit eigenvector of S) with
/// lambda_max / lambda_d > ratio is degenerate: the scene does not constrain it, and what
/// GICP says along it is mostly its prior and noise (lidar slip). The information along
/// it is scaled by `weight` (0 removes it): H' = P^T H P with the translation part of P =
/// I - (1 - sqrt(weight)) sum d d^T; the other directions keep their information.
#include <vector>

#include "lion/core/se3.h"

namespace lion {

struct DegeneracyResult {
  Mat6 information = Mat6::Zero();   ///< H'
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  ///< of S, ascending
  Eigen::Matrix3d eigenvectors = Eigen::Matrix3d::Identity();  ///< columns
  std::vector<Vec3> degenerate_directions;  ///< in the frame of H's translation
};

/// ratio >= 1, weight in [0, 1]. A non-finite or singular rotation block leaves H unchanged.
DegeneracyResult removeDegenerateInformation(const Mat6& H, double ratio, double weight);

}  // namespace lion
