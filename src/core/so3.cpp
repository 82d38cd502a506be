#include "lion/core/so3.h"

#include <Eigen/SVD>
#include <cmath>

namespace lion {
namespace {
constexpr double kSmallAngle = 1e-5;
}

Mat3 hat(const Vec3& a) {
  Mat3 W;
  W << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return W;
}

Vec3 vee(const Mat3& W) {
  return Vec3(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
}

Mat3 expSO3(const Vec3& phi) {
  const double theta2 = phi.squaredNorm();
  const Mat3 W = hat(phi);
  if (theta2 < kSmallAngle * kSmallAngle) {
    // Taylor to second order: I + W + W^2 / 2.
    return Mat3::Identity() + W + 0.5 * W * W;
  }
  const double theta = std::sqrt(theta2);
  return Mat3::Identity() + (std::sin(theta) / theta) * W + ((1.0 - std::cos(theta)) / theta2) * W * W;
}

Quat expQuat(const Vec3& phi) {
  const double theta = phi.norm();
  if (theta < kSmallAngle) {
    Quat q(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z());
    return q.normalized();
  }
  const double half = 0.5 * theta;
  const Vec3 v = (std::sin(half) / theta) * phi;
  return Quat(std::cos(half), v.x(), v.y(), v.z());
}

Vec3 logQuat(const Quat& q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation, angle in [0, pi]
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < kSmallAngle) {
    // theta ~= 2 s, and 2 atan2(s, w) / s ~= 2 / w (1 - s^2 / (3 w^2)).
    const double w = q.w();
    return (2.0 / w) * (1.0 - s * s / (3.0 * w * w)) * v;
  }
  const double theta = 2.0 * std::atan2(s, q.w());
  return (theta / s) * v;
}

Vec3 logSO3(const Mat3& R) {
  // Through the quaternion: well conditioned on the whole group, including near pi.
  return logQuat(Quat(orthonormalize(R)));
}

Mat3 rightJacobianSO3(const Vec3& phi) {
  const double theta2 = phi.squaredNorm();
  const Mat3 W = hat(phi);
  if (theta2 < kSmallAngle * kSmallAngle) {
    return Mat3::Identity() - 0.5 * W + (1.0 / 6.0) * W * W;
  }
  const double theta = std::sqrt(theta2);
  return Mat3::Identity() - ((1.0 - std::cos(theta)) / theta2) * W +
         ((theta - std::sin(theta)) / (theta2 * theta)) * W * W;
}

Mat3 rightJacobianInvSO3(const Vec3& phi) {
  const double theta2 = phi.squaredNorm();
  const Mat3 W = hat(phi);
  if (theta2 < kSmallAngle * kSmallAngle) {
    return Mat3::Identity() + 0.5 * W + (1.0 / 12.0) * W * W;
  }
  const double theta = std::sqrt(theta2);
  const double c = 1.0 / theta2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Mat3::Identity() + 0.5 * W + c * W * W;
}

Mat3 leftJacobianSO3(const Vec3& phi) { return rightJacobianSO3(-phi); }
Mat3 leftJacobianInvSO3(const Vec3& phi) { return rightJacobianInvSO3(-phi); }

Mat3 orthonormalize(const Mat3& R) {
  Eigen::JacobiSVD<Mat3> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  const Mat3 V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0) U.col(2) *= -1.0;
  return U * V.transpose();
}

Mat3 interpolateSO3(const Mat3& R0, const Mat3& R1, double alpha) {
  return R0 * expSO3(alpha * logSO3(R0.transpose() * R1));
}

double rotationAngleBetween(const Mat3& Ra, const Mat3& Rb) { return logSO3(Ra.transpose() * Rb).norm(); }

}  // namespace lion
