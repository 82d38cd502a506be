#include "lion/estimator/wheel_aiding.h"

#include <spdlog/spdlog.h>

#include <cmath>

namespace lion {

WheelAiding::WheelAiding(const WheelFactorConfig& o, const Pose& T_B_wheel, double speed_scale)
    : enabled_(o.enabled),
      only_degenerate_(o.only_degenerate),
      sigma_forward_(o.speed_sigma),
      sigma_lateral_(o.lateral_sigma),
      sigma_vertical_(o.vertical_sigma),
      window_(o.window),
      gate_speed_(o.gate_speed),
      gate_max_duration_(o.gate_max_duration),
      T_B_wheel_(T_B_wheel),
      speed_scale_(speed_scale) {}

WheelAid WheelAiding::keyframe(double t, const std::deque<WheelSample>& wheel, const NavState& previous,
                               const NavState& predicted, bool degenerate, bool imu_gap) {
  if (reference_) reference_->imu_dv += forwardSpeed(predicted) - forwardSpeed(previous);
  WheelAid aid;
  aid.speed = speedOver(wheel, t - window_, t + window_);
  if (!aid.speed || (only_degenerate_ && !degenerate)) return aid;
  if (gateAccepts(t, *aid.speed, imu_gap)) {
    aid.velocity = makeWheelVelocity(*aid.speed, T_B_wheel_.linear(), sigma_forward_, sigma_lateral_, sigma_vertical_);
  } else {
    aid.slip = true;
  }
  return aid;
}

std::optional<double> WheelAiding::speedOver(const std::deque<WheelSample>& wheel, double a, double b) const {
  if (!enabled_) return std::nullopt;
  double sum = 0.0;
  std::size_t n = 0;
  for (const WheelSample& w : wheel) {
    if (w.t >= a && w.t <= b) {
      sum += w.v_forward;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return speed_scale_ * sum / static_cast<double>(n);
}

double WheelAiding::forwardSpeed(const NavState& x) const {
  const Vec3 v_B = x.T_W_B.linear().transpose() * x.v_W;
  return (T_B_wheel_.linear().transpose() * v_B).x();
}

bool WheelAiding::gateAccepts(double t, double v_wheel, bool imu_gap) const {
  // No test without a recent reference or across an IMU gap (no prediction to test against).
  if (gate_speed_ <= 0.0 || imu_gap || !reference_ || t - reference_->t > gate_max_duration_) return true;
  const double innovation = (v_wheel - reference_->v_wheel) - reference_->imu_dv;
  if (std::abs(innovation) <= gate_speed_) return true;
  spdlog::debug("wheel factor at t={:.3f} skipped: the wheel speed changed {:.3f} m/s more than the IMU's since t={:.3f}",
                t, innovation, reference_->t);
  return false;
}

}  // namespace lion
