// IMU-rate output: propagated causally from the latest smoothed keyframe state
// (imu/imu_propagator.h), restarted at every keyframe and replayed over the IMU samples
// that arrived after the keyframe time.
#include "estimator_impl.h"

namespace lion {

void Estimator::Impl::restartOutput(const NavState& base, const ImuBias& bias, const Mat6& base_cov) {
  // base_cov: SE(3) right perturbation [phi; rho_B]. The propagator's native covariance is
  // [dphi, dv_W, dp_W] with dp_W = R rho_B; velocity uncertainty is not reported by the
  // smoother, a small floor keeps the propagated covariance meaningful.
  const Mat3 R = base.T_W_B.linear();
  Mat9 P = Mat9::Zero();
  P.block<3, 3>(0, 0) = base_cov.topLeftCorner<3, 3>();
  P.block<3, 3>(6, 6) = R * base_cov.bottomRightCorner<3, 3>() * R.transpose();
  P.block<3, 3>(0, 6) = base_cov.topRightCorner<3, 3>() * R.transpose();
  P.block<3, 3>(6, 0) = P.block<3, 3>(0, 6).transpose();
  P.block<3, 3>(3, 3) = Mat3::Identity() * 1e-4;
  std::optional<ImuSample> before;
  for (const ImuSample& s : imu.samples()) {
    if (s.t <= base.t) before = s; else break;
  }
  propagator.reset(base, bias, P, before);
  for (const ImuSample& s : imu.samples()) {
    if (s.t > base.t) propagator.propagate(s);
  }
}

void Estimator::Impl::emitImuOutput(const ImuSample& s) {
  if (method != EstimatorMethod::kLion || !propagator.initialized()) return;
  const PropagateStatus st = propagator.propagate(s);
  if (st == PropagateStatus::kInvalid || st == PropagateStatus::kNotInitialized) return;
  if (monitor.deadReckoning(s.t) && health.event != HealthEvent::kDeadReckoning) {
    // No keyframe with a lidar factor for a while (lidar lost, or none at all): the output
    // is IMU dead reckoning.
    reportDeadReckoning(s.t);
  }
  OdometryOutput o = propagator.output();
  o.t = s.t;
  o.health = health.state;
  ++summary.odometry_outputs;
  if (callbacks.on_odometry) callbacks.on_odometry(o);
}

}  // namespace lion
