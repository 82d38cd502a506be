#include "lion/backend/pose_manifold.h"

#include <Eigen/Core>

namespace lion {
namespace {
using RowMat76 = Eigen::Matrix<double, 7, 6, Eigen::RowMajor>;
using RowMat67 = Eigen::Matrix<double, 6, 7, Eigen::RowMajor>;

/// Quaternion from 4 Eigen-ordered coefficients (x, y, z, w), not normalized.
Quat quatFrom(const double* c) { return Quat(c[3], c[0], c[1], c[2]); }
}  // namespace

bool PoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Quat q = quatFrom(x);
  const Eigen::Map<const Vec3> phi(delta);
  const Quat q_new = (q * expQuat(phi)).normalized();
  x_plus_delta[0] = q_new.x();
  x_plus_delta[1] = q_new.y();
  x_plus_delta[2] = q_new.z();
  x_plus_delta[3] = q_new.w();
  for (int k = 0; k < 3; ++k) x_plus_delta[4 + k] = x[4 + k] + delta[3 + k];
  return true;
}

bool PoseManifold::PlusJacobian(const double* x, double* jacobian) const {
  // d(q * [1, phi/2]) / d phi_k = q * (0, e_k / 2).
  const Quat q = quatFrom(x);
  Eigen::Map<RowMat76> J(jacobian);
  J.setZero();
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();  // (x, y, z, w)
    e[k] = 0.5;
    const Quat dq = q * Quat(e[3], e[0], e[1], e[2]);
    J(0, k) = dq.x();
    J(1, k) = dq.y();
    J(2, k) = dq.z();
    J(3, k) = dq.w();
  }
  J.bottomRightCorner<3, 3>().setIdentity();
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  const Quat qx = quatFrom(x).normalized();
  const Quat qy = quatFrom(y).normalized();
  const Vec3 phi = logQuat(qx.conjugate() * qy);
  for (int k = 0; k < 3; ++k) {
    y_minus_x[k] = phi[k];
    y_minus_x[3 + k] = y[4 + k] - x[4 + k];
  }
  return true;
}

bool PoseManifold::MinusJacobian(const double* x, double* jacobian) const {
  // Log(qx^-1 qy) ~= 2 vec(qx^-1 qy) near qy = qx: d/d qy_m = 2 vec(qx^-1 e_m).
  const Quat qx_inv = quatFrom(x).normalized().conjugate();
  Eigen::Map<RowMat67> J(jacobian);
  J.setZero();
  for (int m = 0; m < 4; ++m) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[m] = 1.0;
    const Quat d = qx_inv * Quat(e[3], e[0], e[1], e[2]);
    J(0, m) = 2.0 * d.x();
    J(1, m) = 2.0 * d.y();
    J(2, m) = 2.0 * d.z();
  }
  J.bottomRightCorner<3, 3>().setIdentity();
  return true;
}

void poseToParams(const Pose& T, double* params) {
  const Quat q = Quat(T.linear()).normalized();
  params[0] = q.x();
  params[1] = q.y();
  params[2] = q.z();
  params[3] = q.w();
  for (int k = 0; k < 3; ++k) params[4 + k] = T.translation()[k];
}

Pose paramsToPose(const double* params) {
  return makePose(quatFrom(params), Vec3(params[4], params[5], params[6]));
}

void poseTangentToAmbient(const double* x, const double* tangent_rowmajor, int rows, double* ambient_rowmajor) {
  RowMat67 M;
  PoseManifold().MinusJacobian(x, M.data());
  using RowMatX6 = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
  using RowMatX7 = Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>;
  const Eigen::Map<const RowMatX6> Jt(tangent_rowmajor, rows, 6);
  Eigen::Map<RowMatX7> Ja(ambient_rowmajor, rows, 7);
  Ja.noalias() = Jt * M;
}

}  // namespace lion
