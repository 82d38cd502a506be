#pragma once
/// On-manifold IMU pre-integration (Forster et al., "On-Manifold Preintegration for
/// Real-Time Visual-Inertial Odometry", TRO 2017), with first-order bias Jacobians and the
/// bias random walk in a combined 15-dimensional covariance.
/// Each integrate() step rotates the specific force with the mid-step rotation (second-order
/// quadrature, see preintegration_step.h); bias Jacobians and covariance are those of that
/// scheme. Invalid steps (dt <= 0, NaN/Inf) are logged and ignored.
///
/// Tangent ordering of the 15-vector everywhere: [dphi (0-2), dv (3-5), dp (6-8),
/// dba (9-11), dbg (12-14)].
#include <Eigen/Core>

#include "lion/imu/nav_state.h"

namespace lion {

using Mat15 = Eigen::Matrix<double, 15, 15>;
using Vec15 = Eigen::Matrix<double, 15, 1>;

/// Continuous-time noise densities (same units as the imu config section).
struct ImuNoise {
  double accel_noise_density = 0.002;   ///< [m/s^2/sqrt(Hz)]
  double gyro_noise_density = 0.0002;   ///< [rad/s/sqrt(Hz)]
  double accel_random_walk = 1.0e-4;    ///< [m/s^3/sqrt(Hz)]
  double gyro_random_walk = 1.0e-5;     ///< [rad/s^2/sqrt(Hz)]
};

/// Jacobians of Preintegration::residual() with respect to the states, for the perturbations
///   pose:  R_W_B <- R_W_B Exp(dphi),  p_W <- p_W + drho   (tangent [dphi; drho]: SO(3) x R^3,
///          right perturbation of the rotation, additive translation in W; this is
///          backend/pose_manifold.h; for an SE(3) right perturbation T Exp([dphi; drho])
///          multiply the drho columns by R_W_B)
///   v_W <- v_W + dv,  b_a <- b_a + dba,  b_g <- b_g + dbg.
/// Rows are the residual ordering [rR, rv, rp, rba, rbg]; unwhitened.
struct ImuResidualJacobians {
  Eigen::Matrix<double, 15, 6> pose_i = Eigen::Matrix<double, 15, 6>::Zero();  ///< columns [dphi_i; drho_i]
  Eigen::Matrix<double, 15, 3> v_i = Eigen::Matrix<double, 15, 3>::Zero();
  Eigen::Matrix<double, 15, 6> bias_i = Eigen::Matrix<double, 15, 6>::Zero();  ///< columns [dba_i; dbg_i]
  Eigen::Matrix<double, 15, 6> pose_j = Eigen::Matrix<double, 15, 6>::Zero();
  Eigen::Matrix<double, 15, 3> v_j = Eigen::Matrix<double, 15, 3>::Zero();
  Eigen::Matrix<double, 15, 6> bias_j = Eigen::Matrix<double, 15, 6>::Zero();
};

class Preintegration {
 public:
  Preintegration(const ImuNoise& noise, const ImuBias& bias_linearization);

  /// Adds one IMU interval of length dt [s] (dt > 0) with measurements held constant.
  void integrate(const Vec3& acc_B, const Vec3& omega_B, double dt);
  /// Restarts from zero with a new linearization bias (keeps the noise model).
  void reset(const ImuBias& bias_linearization);

  double deltaTime() const { return dt_; }
  const ImuBias& biasLinearization() const { return bias_lin_; }
  /// Deltas at the linearization bias.
  const Mat3& deltaR() const { return dR_; }
  const Vec3& deltaV() const { return dV_; }
  const Vec3& deltaP() const { return dP_; }
  /// Deltas corrected to another bias to first order (no re-integration).
  Mat3 deltaR(const ImuBias& bias) const;
  Vec3 deltaV(const ImuBias& bias) const;
  Vec3 deltaP(const ImuBias& bias) const;

  /// Bias Jacobians of the deltas.
  const Mat3& dR_dbg() const { return dR_dbg_; }
  const Mat3& dV_dba() const { return dV_dba_; }
  const Mat3& dV_dbg() const { return dV_dbg_; }
  const Mat3& dP_dba() const { return dP_dba_; }
  const Mat3& dP_dbg() const { return dP_dbg_; }

  /// 15x15 covariance of [dphi, dv, dp, dba, dbg]: the 9x9 pre-integration block plus
  /// the bias random walk over deltaTime() on the diagonal of the bias block.
  const Mat15& covariance() const { return cov_; }

  /// State at the end of the interval from the state at its start (gravity g_W, e.g. (0,0,-9.81)).
  NavState predict(const NavState& start, const ImuBias& bias, const Vec3& g_W) const;

  /// Residual of the pre-integrated measurement between states i and j, in the ordering
  /// above ([rR, rv, rp, rba, rbg]; rba = ba_j - ba_i, rbg = bg_j - bg_i).
  Vec15 residual(const NavState& i, const ImuBias& bias_i, const NavState& j, const ImuBias& bias_j,
                 const Vec3& g_W) const;

  /// Analytic Jacobians of residual() at the given states (see ImuResidualJacobians).
  ImuResidualJacobians residualJacobians(const NavState& i, const ImuBias& bias_i, const NavState& j,
                                         const ImuBias& bias_j, const Vec3& g_W) const;

 private:
  ImuNoise noise_;
  ImuBias bias_lin_;
  double dt_ = 0.0;
  Mat3 dR_ = Mat3::Identity();
  Vec3 dV_ = Vec3::Zero();
  Vec3 dP_ = Vec3::Zero();
  Mat3 dR_dbg_ = Mat3::Zero(), dV_dba_ = Mat3::Zero(), dV_dbg_ = Mat3::Zero(), dP_dba_ = Mat3::Zero(),
       dP_dbg_ = Mat3::Zero();
  Mat15 cov_ = Mat15::Zero();
  long steps_ = 0;  ///< integrate() calls since reset (periodic re-orthonormalization of dR_)
};

}  // namespace lion
