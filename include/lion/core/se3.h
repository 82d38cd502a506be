#pragma once
/// SE(3) on Eigen::Isometry3d. Tangent ordering is [phi (rotation); rho (translation)],
/// the same ordering as the GICP Hessian and the observability matrix A.
/// Exp(xi) = [Exp(phi), Jl(phi) rho; 0, 1].
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lion/core/so3.h"

namespace lion {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat4 = Eigen::Matrix4d;
using Pose = Eigen::Isometry3d;

Pose expSE3(const Vec6& xi);
Vec6 logSE3(const Pose& T);

/// Build a pose from rotation and translation.
Pose makePose(const Mat3& R, const Vec3& t);
Pose makePose(const Quat& q, const Vec3& t);

/// 6x6 adjoint in [phi; rho] ordering: Exp(Ad_T xi) = T Exp(xi) T^-1.
Mat6 adjointSE3(const Pose& T);

/// Interpolation on SO(3) x R^3 (slerp for rotation, linear translation), alpha in [0, 1].
/// This is the interpolation used for trajectories sampled in time.
Pose interpolatePose(const Pose& T0, const Pose& T1, double alpha);

/// Right perturbation: T Exp(xi).
Pose boxPlus(const Pose& T, const Vec6& xi);
/// Inverse of boxPlus: Log(Ta^-1 Tb).
Vec6 boxMinus(const Pose& Ta, const Pose& Tb);

}  // namespace lion
