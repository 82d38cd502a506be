#pragma once
// The measured pose and the whitening shared by the lidar factors (lidar_factor.h):
// residual = S [Log(dR); dt] with dT = T_meas^-1 T_pred.
#include <ceres/rotation.h>

#include "lion/core/se3.h"

namespace lion {

/// The measured pose and the whitening of both lidar factors: residual = S [Log(dR); dt]
/// with dT = T_meas^-1 T_pred.
struct PoseErrorWhitening {
  PoseErrorWhitening(const Pose& T_meas, const Mat6& sqrt_info)
      : q_meas_inv(Quat(T_meas.linear()).normalized().conjugate()),
        t_meas(T_meas.translation()),
        sqrt_info(sqrt_info) {}

  template <typename T>
  void residual(const Eigen::Quaternion<T>& q_pred, const Eigen::Matrix<T, 3, 1>& t_pred, T* residual) const {
    using Q = Eigen::Quaternion<T>;
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Q q_m_inv = q_meas_inv.cast<T>();
    const Q q_err = q_m_inv * q_pred;
    const V3 t_err = q_m_inv * (t_pred - t_meas.cast<T>());

    T q_wxyz[4] = {q_err.w(), q_err.x(), q_err.y(), q_err.z()};
    if (q_wxyz[0] < T(0)) {
      for (T& c : q_wxyz) c = -c;
    }
    Eigen::Matrix<T, 6, 1> e;
    ceres::QuaternionToAngleAxis(q_wxyz, e.data());
    e.template tail<3>() = t_err;
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = sqrt_info.cast<T>() * e;
  }

  Quat q_meas_inv;
  Vec3 t_meas;
  Mat6 sqrt_info;
};

}  // namespace lion
