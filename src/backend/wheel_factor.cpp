#include "lion/backend/wheel_factor.h"

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Cholesky>

namespace lion {
namespace {

struct WheelVelocityResidual {
  WheelVelocityResidual(const Vec3& v_B, const Mat3& sqrt_info) : v_B(v_B), sqrt_info(sqrt_info) {}

  template <typename T>
  bool operator()(const T* pose, const T* speed_bias, T* residual) const {
    using Q = Eigen::Quaternion<T>;
    using V3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Q> q(pose);
    const Eigen::Map<const V3> v_W(speed_bias);
    const V3 e = q.conjugate() * v_W - v_B.cast<T>();
    Eigen::Map<V3> r(residual);
    r = sqrt_info.cast<T>() * e;
    return true;
  }

  Vec3 v_B;
  Mat3 sqrt_info;
};

}  // namespace

WheelVelocityMeasurement makeWheelVelocity(double v_forward, const Mat3& R_B_O, double sigma_forward,
                                           double sigma_lateral, double sigma_vertical) {
  WheelVelocityMeasurement m;
  m.v_B = R_B_O * Vec3(v_forward, 0.0, 0.0);
  const Vec3 w(1.0 / (sigma_forward * sigma_forward), 1.0 / (sigma_lateral * sigma_lateral),
               1.0 / (sigma_vertical * sigma_vertical));
  m.information = R_B_O * w.asDiagonal() * R_B_O.transpose();
  return m;
}

std::unique_ptr<ceres::CostFunction> makeWheelFactor(const WheelVelocityMeasurement& m) {
  // S = L^T with L L^T = information (Cholesky), so S^T S = information.
  const Mat3 S = Eigen::LLT<Mat3>(0.5 * (m.information + m.information.transpose())).matrixU();
  return std::make_unique<ceres::AutoDiffCostFunction<WheelVelocityResidual, 3, 7, 9>>(
      new WheelVelocityResidual(m.v_B, S));
}

}  // namespace lion
