#pragma once
/// One discrete step of on-manifold IMU pre-integration (Forster et al. TRO 2017, Sec. V-A
/// and App. A-B), shared by Preintegration and ImuPropagator and exposed so that its
/// Jacobians can be tested on their own.
///
/// With bias-corrected measurements a [m/s^2] and w [rad/s] held constant over dt [s]:
///   Rm  = dR Exp(w dt / 2)                 (rotation at the middle of the step)
///   dP+ = dP + dV dt + 1/2 Rm a dt^2
///   dV+ = dV + Rm a dt
///   dR+ = dR Exp(w dt)
/// Forster's paper rotates a with dR (the rotation at the start of the step); that is a
/// first-order quadrature whose velocity error grows as 1/2 |w x a| dt per second (7 mm/s
/// per s at 200 Hz for 0.3 rad/s against gravity). The mid-step rotation makes the scheme
/// second order (tested); the Jacobians below are those of this scheme.
///
/// Error state (9): [dphi, dv, dp] with R_true = R Exp(dphi) (right perturbation),
/// v_true = v + dv, p_true = p + dp. To first order
///   e+ = A e + B_acc n_a + B_gyro n_g
/// where n_a, n_g are additive errors on the measurements a, w.
#include <Eigen/Core>

#include "lion/core/so3.h"

namespace lion {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat93 = Eigen::Matrix<double, 9, 3>;

/// Rotation, velocity and position accumulated over an interval.
struct DeltaState {
  Mat3 R = Mat3::Identity();
  Vec3 v = Vec3::Zero();
  Vec3 p = Vec3::Zero();
};

struct PreintegrationStepJacobians {
  Mat9 A = Mat9::Identity();       ///< d e+ / d e
  Mat93 B_acc = Mat93::Zero();     ///< d e+ / d n_a
  Mat93 B_gyro = Mat93::Zero();    ///< d e+ / d n_g
  Mat3 dR_inc = Mat3::Identity();  ///< Exp(w dt)
  Mat3 Jr_inc = Mat3::Identity();  ///< Jr(w dt)
  Mat3 R_mid = Mat3::Identity();   ///< Rm = R Exp(w dt / 2)
  Mat3 dR_half = Mat3::Identity(); ///< Exp(w dt / 2)
  Mat3 Jr_half = Mat3::Identity(); ///< Jr(w dt / 2)
};

/// The rotations of one step from rotation R with rate omega over dt (shared by the update,
/// its Jacobians and the covariance propagation).
struct PreintegrationStepTerms {
  Mat3 dR_inc, Jr_inc;    ///< Exp(w dt), Jr(w dt)
  Mat3 dR_half, Jr_half;  ///< Exp(w dt/2), Jr(w dt/2)
  Mat3 R_mid;             ///< R Exp(w dt/2)
};
PreintegrationStepTerms preintegrationStepTerms(const Mat3& R, const Vec3& omega, double dt);

/// P <- A P A^T + qa B_acc B_acc^T + qg B_gyro B_gyro^T for the step (qa, qg: discrete
/// measurement variances, density^2 / dt), exploiting the block structure of A and B
/// (about 1/5 of the dense cost); symmetric result.
void propagateStepCovariance(Mat9& P, const PreintegrationStepTerms& terms, const Vec3& acc, double dt, double qa,
                             double qg);

/// Applies one step in place (the update equations above).
void preintegrationStep(DeltaState& d, const Vec3& acc, const Vec3& omega, double dt);

/// Jacobians of the step taken from rotation R (the rotation before the step).
PreintegrationStepJacobians preintegrationStepJacobians(const Mat3& R, const Vec3& acc, const Vec3& omega,
                                                        double dt);

}  // namespace lion
