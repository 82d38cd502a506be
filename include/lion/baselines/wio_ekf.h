#pragma once
/// The error-state EKF behind the wheel-inertial odometry: nominal state {R_W_B, v_W, p_W,
/// b_a, b_g}, 15-dimensional error state in the ordering of the IMU pre-integration
/// [dphi (0-2), dv (3-5), dp (6-8), dba (9-11), dbg (12-14)], with R_W_B perturbed on the
/// right (R Exp(dphi)) and the others additively.
///
/// Prediction: strapdown integration of one IMU interval (measurements held constant).
/// Measurements: the velocity of the wheel frame O expressed in O,
///   v_O = R_B_O^T (R_W_B^T v_W + (omega_B - b_g) x p_B_O),
/// (x: forward speed, y and z: the non-holonomic constraints) and the yaw rate of O,
///   omega_O.z = (R_B_O^T (omega_B - b_g)).z.
#include <Eigen/Core>

#include "lion/core/se3.h"
#include "lion/imu/nav_state.h"
#include "lion/imu/preintegration.h"

namespace lion {

struct WioState {
  Quat q_W_B = Quat::Identity();
  Vec3 v_W = Vec3::Zero();   ///< [m/s]
  Vec3 p_W = Vec3::Zero();   ///< [m]
  ImuBias bias;
};

class WioEkf {
 public:
  static constexpr int kDim = 15;
  using Mat15 = Eigen::Matrix<double, kDim, kDim>;
  using Vec15 = Eigen::Matrix<double, kDim, 1>;
  using Mat3x15 = Eigen::Matrix<double, 3, kDim>;
  using Mat1x15 = Eigen::Matrix<double, 1, kDim>;

  /// g_W gravity in W (e.g. (0, 0, -9.81)) [m/s^2]; T_B_O the wheel frame in the IMU body.
  WioEkf(const ImuNoise& noise, const Vec3& g_W, const Pose& T_B_O);

  void reset(const WioState& state, const Mat15& covariance);

  /// One IMU interval of dt [s] > 0 with specific force acc_B [m/s^2] and rate omega_B [rad/s].
  void predict(const Vec3& acc_B, const Vec3& omega_B, double dt);

  /// Error-state transition and noise input of predict() (exposed for tests).
  Mat15 transition(const Vec3& acc_B, const Vec3& omega_B, double dt) const;

  /// Predicted wheel-frame velocity v_O [m/s] and its Jacobian w.r.t. the error state.
  Vec3 wheelVelocity(const Vec3& omega_B) const;
  Mat3x15 wheelVelocityJacobian(const Vec3& omega_B) const;
  /// Predicted yaw rate of the wheel frame [rad/s] and its Jacobian.
  double wheelYawRate(const Vec3& omega_B) const;
  Mat1x15 wheelYawRateJacobian() const;

  /// EKF update with residual r = z - h(x), Jacobian H = dh/d(error) and measurement
  /// covariance Rm (Joseph form), then injects the correction. Returns the Mahalanobis
  /// distance r^T S^-1 r of the innovation (before the update). With gate > 0 the update is
  /// skipped when that distance exceeds gate; `applied` tells which. With gain_mask, the
  /// masked directions are left out of the measurement model (H * gain_mask: the update
  /// treats them as known) and out of the gain (gain_mask * K); the gate still uses the
  /// full H.
  template <int M>
  double update(const Eigen::Matrix<double, M, 1>& r, const Eigen::Matrix<double, M, kDim>& H,
                const Eigen::Matrix<double, M, M>& Rm, double gate = 0.0, bool* applied = nullptr,
                const Mat15* gain_mask = nullptr);

  /// Gain mask that keeps an update from changing the heading (rotation about W's z) and
  /// the gyro bias: the velocity constraints then correct velocity, roll and pitch only.
  Mat15 headingLockMask(bool lock_gyro_bias = true) const;

  /// Heading-locked mode (the velocity updates then use headingLockMask): the velocity
  /// state is the body-pinned velocity, and the position error grows with the heading
  /// error times the distance driven (in transition()).
  void setHeadingLocked(bool locked) { heading_locked_ = locked; }

  /// Applies an error-state correction to the nominal state.
  void inject(const Vec15& dx);

  const WioState& state() const { return x_; }
  Mat3 R_W_B() const { return x_.q_W_B.toRotationMatrix(); }
  const Mat15& covariance() const { return P_; }
  const Pose& T_B_O() const { return T_B_O_; }
  bool finite() const;

 private:
  ImuNoise noise_;
  Vec3 g_W_;
  Pose T_B_O_;
  WioState x_;
  Mat15 P_ = Mat15::Identity();
  bool heading_locked_ = false;
};

}  // namespace lion
