#include "lion/backend/lidar_factor.h"

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Eigenvalues>

#include "pose_error_whitening.h"

namespace lion {
namespace {

/// Relative: T_pred = T_Li_Lj = T_B_L^-1 T_W_Bi^-1 T_W_Bj T_B_L.
struct LidarRelativePoseResidual {
  LidarRelativePoseResidual(const Pose& T_meas, const Mat6& sqrt_info) : whitening(T_meas, sqrt_info) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, const T* ext, T* residual) const {
    using Q = Eigen::Quaternion<T>;
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Q> q_i(pose_i), q_j(pose_j), q_e(ext);
    const Eigen::Map<const V3> t_i(pose_i + 4), t_j(pose_j + 4), t_e(ext + 4);

    // T_Bi_Bj = T_W_Bi^-1 T_W_Bj.
    const Q q_i_inv = q_i.conjugate();
    const Q q_ij = q_i_inv * q_j;
    const V3 t_ij = q_i_inv * (t_j - t_i);
    // T_Li_Lj = T_B_L^-1 T_Bi_Bj T_B_L.
    const Q q_e_inv = q_e.conjugate();
    const Q q_pred = q_e_inv * q_ij * q_e;
    const V3 t_pred = q_e_inv * (q_ij * t_e + t_ij - t_e);
    whitening.residual(q_pred, t_pred, residual);
    return true;
  }

  PoseErrorWhitening whitening;
};

/// Absolute (map): T_pred = T_W_Lj = T_W_Bj T_B_L.
struct LidarMapPoseResidual {
  LidarMapPoseResidual(const Pose& T_meas, const Mat6& sqrt_info) : whitening(T_meas, sqrt_info) {}

  template <typename T>
  bool operator()(const T* pose_j, const T* ext, T* residual) const {
    using Q = Eigen::Quaternion<T>;
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Q> q_j(pose_j), q_e(ext);
    const Eigen::Map<const V3> t_j(pose_j + 4), t_e(ext + 4);
    const Q q_pred = q_j * q_e;
    const V3 t_pred = q_j * t_e + t_j;
    whitening.residual(q_pred, t_pred, residual);
    return true;
  }

  PoseErrorWhitening whitening;
};

}  // namespace

Eigen::MatrixXd sqrtInformation(const Eigen::MatrixXd& A) {
  const Eigen::MatrixXd sym = 0.5 * (A + A.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sym);
  const Eigen::VectorXd s = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return s.asDiagonal() * es.eigenvectors().transpose();
}

std::unique_ptr<ceres::CostFunction> makeLidarFactor(const Pose& T_Lprev_Lcurr, const Mat6& information) {
  const Mat6 S = sqrtInformation(information);
  return std::make_unique<ceres::AutoDiffCostFunction<LidarRelativePoseResidual, 6, 7, 7, 7>>(
      new LidarRelativePoseResidual(T_Lprev_Lcurr, S));
}

std::unique_ptr<ceres::CostFunction> makeLidarMapFactor(const Pose& T_W_L, const Mat6& information) {
  const Mat6 S = sqrtInformation(information);
  return std::make_unique<ceres::AutoDiffCostFunction<LidarMapPoseResidual, 6, 7, 7>>(new LidarMapPoseResidual(T_W_L, S));
}

}  // namespace lion
