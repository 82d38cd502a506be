#pragma once
/// Lidar pose factors through the extrinsic T_B_L: relative, between keyframes i and j
/// (scan-to-scan GICP), and absolute, on keyframe j (scan-to-map GICP against a map in W).
///
/// Relative factor.
/// Parameter blocks: pose T_W_Bi (7), pose T_W_Bj (7), T_B_L (7), all PoseManifold.
///
///   predicted  T_Li_Lj = T_B_L^-1 T_W_Bi^-1 T_W_Bj T_B_L
///   error      dT = T_meas^-1 T_pred,   e = [Log(dR); dt]   (rotation first)
///   residual   r = S e,  S^T S = information (6x6, [rot; trans] like the GICP Hessian)
/// To first order e equals lion::boxMinus(T_meas, T_pred) (right perturbation, se3.h).
///
/// Absolute (map) factor. Parameter blocks: pose T_W_Bj (7), T_B_L (7).
///   predicted  T_W_Lj = T_W_Bj T_B_L
///   error      dT = T_meas^-1 T_pred,   e = [Log(dR); dt],   r = S e  (as above)
/// Jacobians by ceres::AutoDiffCostFunction.
#include <ceres/cost_function.h>

#include <memory>

#include "lion/core/se3.h"

namespace lion {

/// A relative lidar pose measurement (from GICP) and its information.
struct LidarMeasurement {
  Pose T_Lprev_Lcurr = Pose::Identity();
  Mat6 information = Mat6::Identity();  ///< [rot; trans], e.g. the GICP Hessian
};

/// A relative lidar pose from an older keyframe of the window (at t_from) to the new
/// keyframe: a long-baseline lidar factor (LongBaselineConfig::keyframes).
struct LidarLink {
  double t_from = 0.0;                  ///< time of the older keyframe [s] (exactly as added)
  LidarMeasurement measurement;         ///< T_Lfrom_Lcurr and its information
};

/// An absolute lidar pose T_W_L from GICP against a map fixed in W, with its information
/// (right perturbation of T_W_L, [rot; trans]).
struct LidarMapMeasurement {
  Pose T_W_L = Pose::Identity();
  Mat6 information = Mat6::Identity();
};

/// Symmetric PSD square root S (S^T S = A) by eigen-decomposition; negative eigenvalues
/// (numerical noise) are clamped to zero. Works for any size.
Eigen::MatrixXd sqrtInformation(const Eigen::MatrixXd& A);

/// Creates the cost function; `information` must be finite and symmetric.
std::unique_ptr<ceres::CostFunction> makeLidarFactor(const Pose& T_Lprev_Lcurr, const Mat6& information);

/// The absolute factor; `information` must be finite and symmetric.
std::unique_ptr<ceres::CostFunction> makeLidarMapFactor(const Pose& T_W_L, const Mat6& information);

}  // namespace lion
