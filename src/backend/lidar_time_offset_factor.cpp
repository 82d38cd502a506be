#include "lion/backend/lidar_time_offset_factor.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include "lion/backend/lidar_factor.h"
#include "lion/core/so3.h"
#include "pose_error_whitening.h"

namespace lion {
namespace {

template <typename T>
using Q = Eigen::Quaternion<T>;
template <typename T>
using V3 = Eigen::Matrix<T, 3, 1>;

/// The body pose at the scan's time (first order, lidar_time_offset_factor.h).
template <typename T>
void bodyAtScanTime(const T* pose, const T* speed_bias, const T* td, const KeyframeClock& clock, Q<T>& q, V3<T>& t) {
  const T dt = td[0] - T(clock.time_offset_applied);
  const Eigen::Map<const V3<T>> v_W(speed_bias), b_g(speed_bias + 6);
  const V3<T> angle = (clock.gyro_B.cast<T>() - b_g) * dt;
  T q_wxyz[4];
  ceres::AngleAxisToQuaternion(angle.data(), q_wxyz);
  const Q<T> dq(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3]);
  q = Eigen::Map<const Q<T>>(pose) * dq;
  t = Eigen::Map<const V3<T>>(pose + 4) + v_W * dt;
}

struct RelativeResidual {
  RelativeResidual(const Pose& T_meas, const Mat6& sqrt_info, const KeyframeClock& ci, const KeyframeClock& cj)
      : whitening(T_meas, sqrt_info), clock_i(ci), clock_j(cj) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* sb_i, const T* pose_j, const T* sb_j, const T* ext, const T* td,
                  T* residual) const {
    Q<T> q_i, q_j;
    V3<T> t_i, t_j;
    bodyAtScanTime(pose_i, sb_i, td, clock_i, q_i, t_i);
    bodyAtScanTime(pose_j, sb_j, td, clock_j, q_j, t_j);
    const Eigen::Map<const Q<T>> q_e(ext);
    const Eigen::Map<const V3<T>> t_e(ext + 4);
    const Q<T> q_i_inv = q_i.conjugate();
    const Q<T> q_ij = q_i_inv * q_j;
    const V3<T> t_ij = q_i_inv * (t_j - t_i);
    const Q<T> q_e_inv = q_e.conjugate();
    whitening.residual(Q<T>(q_e_inv * q_ij * q_e), V3<T>(q_e_inv * (q_ij * t_e + t_ij - t_e)), residual);
    return true;
  }

  PoseErrorWhitening whitening;
  KeyframeClock clock_i, clock_j;
};

struct MapResidual {
  MapResidual(const Pose& T_meas, const Mat6& sqrt_info, const KeyframeClock& cj)
      : whitening(T_meas, sqrt_info), clock_j(cj) {}

  template <typename T>
  bool operator()(const T* pose_j, const T* sb_j, const T* ext, const T* td, T* residual) const {
    Q<T> q_j;
    V3<T> t_j;
    bodyAtScanTime(pose_j, sb_j, td, clock_j, q_j, t_j);
    const Eigen::Map<const Q<T>> q_e(ext);
    const Eigen::Map<const V3<T>> t_e(ext + 4);
    whitening.residual(Q<T>(q_j * q_e), V3<T>(q_j * t_e + t_j), residual);
    return true;
  }

  PoseErrorWhitening whitening;
  KeyframeClock clock_j;
};

}  // namespace

std::unique_ptr<ceres::CostFunction> makeLidarFactorWithTimeOffset(const Pose& T_Li_Lj, const Mat6& information,
                                                                   const KeyframeClock& clock_i,
                                                                   const KeyframeClock& clock_j) {
  const Mat6 S = sqrtInformation(information);
  return std::make_unique<ceres::AutoDiffCostFunction<RelativeResidual, 6, 7, 9, 7, 9, 7, 1>>(
      new RelativeResidual(T_Li_Lj, S, clock_i, clock_j));
}

std::unique_ptr<ceres::CostFunction> makeLidarMapFactorWithTimeOffset(const Pose& T_W_L, const Mat6& information,
                                                                      const KeyframeClock& clock_j) {
  const Mat6 S = sqrtInformation(information);
  return std::make_unique<ceres::AutoDiffCostFunction<MapResidual, 6, 7, 9, 7, 1>>(new MapResidual(T_W_L, S, clock_j));
}

Pose bodyPoseAfter(const Pose& T_W_B, const Vec3& v_W, const Vec3& omega_B, double dt) {
  Pose T = T_W_B;
  T.linear() = T_W_B.linear() * expSO3(omega_B * dt);
  T.translation() = T_W_B.translation() + v_W * dt;
  return T;
}

}  // namespace lion
