#pragma once
/// SO(3) on Eigen: hat/vee, Exp/Log, left/right Jacobians and their inverses.
/// Tangent vectors are rotation vectors phi [rad]; Exp(phi) = exp(hat(phi)).
/// Right Jacobian: Exp(phi + d) ~= Exp(phi) Exp(Jr(phi) d). Left: Exp(phi + d) ~= Exp(Jl(phi) d) Exp(phi).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lion {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Skew-symmetric matrix: hat(a) b = a x b.
Mat3 hat(const Vec3& a);
/// Inverse of hat (reads the skew part; the symmetric part is ignored).
Vec3 vee(const Mat3& W);

Mat3 expSO3(const Vec3& phi);
Quat expQuat(const Vec3& phi);
/// Log of a rotation matrix, valid on the whole group (including angles near pi).
/// The input is re-orthonormalized first. The result has norm in [0, pi].
Vec3 logSO3(const Mat3& R);
Vec3 logQuat(const Quat& q);

Mat3 rightJacobianSO3(const Vec3& phi);
Mat3 rightJacobianInvSO3(const Vec3& phi);
Mat3 leftJacobianSO3(const Vec3& phi);
Mat3 leftJacobianInvSO3(const Vec3& phi);

/// Nearest rotation matrix (SVD), for matrices that picked up numerical drift.
Mat3 orthonormalize(const Mat3& R);

/// Geodesic interpolation R0 Exp(alpha Log(R0^T R1)), alpha in [0, 1].
Mat3 interpolateSO3(const Mat3& R0, const Mat3& R1, double alpha);

/// Geodesic distance ||Log(Ra^T Rb)|| [rad].
double rotationAngleBetween(const Mat3& Ra, const Mat3& Rb);

}  // namespace lion
