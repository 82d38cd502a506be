#pragma once
/// Ceres manifold of a pose T_A_B stored as 7 doubles [qx, qy, qz, qw, tx, ty, tz]
/// (Eigen quaternion coefficient order, then translation [m]).
///
/// Tangent [phi (rotation, rad); rho (translation, m)], the SE(3) ordering of lion:
///   Plus(x, [phi; rho])  = (q Exp(phi), t + rho)    (right perturbation of the rotation,
///                                                     additive translation in frame A)
///   Minus(y, x)          = (Log(q_x^-1 q_y), t_y - t_x)
/// This is SO(3) x R^3, the perturbation of Forster et al.'s IMU factor; Minus is the exact
/// inverse of Plus (the invariants of ceres/manifold_test_utils.h hold).
#include <ceres/manifold.h>

#include "lion/core/se3.h"

namespace lion {

class PoseManifold final : public ceres::Manifold {
 public:
  static constexpr int kAmbient = 7;
  static constexpr int kTangent = 6;

  int AmbientSize() const override { return kAmbient; }
  int TangentSize() const override { return kTangent; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  /// d Plus(x, delta) / d delta at delta = 0, 7x6 row-major.
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  /// d Minus(y, x) / d y at y = x, 6x7 row-major.
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

/// Pose <-> 7-double parameter block (quaternion normalized on the way in).
void poseToParams(const Pose& T, double* params);
Pose paramsToPose(const double* params);

/// Tangent Jacobian (rows x 6) of a function of a pose block -> ambient Jacobian (rows x 7)
/// such that ambient * PlusJacobian == tangent (uses MinusJacobian, exact on unit q).
/// `ambient` is row-major rows x 7.
void poseTangentToAmbient(const double* x, const double* tangent_rowmajor, int rows, double* ambient_rowmajor);

}  // namespace lion
