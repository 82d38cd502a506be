#include "lion/core/log_time.h"
#include "lion/estimator/wheel_aiding.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace lion {

WheelTrust::WheelTrust(double window, int min_samples) : window_(std::max(1.0, window)), min_samples_(min_samples) {}

void WheelTrust::learn(double v_wheel, double v_forward, double v_lateral) {
  ++samples_;
  // Plain means until the window is full, exponential weights after.
  const double a = 1.0 / std::min(static_cast<double>(samples_), window_);
  ww_ += a * (v_wheel * v_wheel - ww_);
  we_ += a * (v_wheel * v_forward - we_);
  ee_ += a * (v_forward * v_forward - ee_);
  ll_ += a * (v_lateral * v_lateral - ll_);
}

double WheelTrust::scale() const {
  if (!ready() || ww_ <= 0.0) return 1.0;
  return std::clamp(we_ / ww_, 0.5, 2.0);
}

double WheelTrust::forwardResidual() const {
  if (!ready()) return 0.0;
  const double s = scale();
  return std::sqrt(std::max(0.0, ee_ - 2.0 * s * we_ + s * s * ww_));
}

double WheelTrust::lateralResidual() const { return ready() ? std::sqrt(std::max(0.0, ll_)) : 0.0; }

WheelAiding::WheelAiding(const WheelFactorConfig& o, const Pose& T_B_wheel, double speed_scale)
    : enabled_(o.enabled),
      only_degenerate_(o.only_degenerate),
      sigma_forward_(o.speed_sigma),
      sigma_lateral_(o.lateral_sigma),
      sigma_vertical_(o.vertical_sigma),
      window_(o.window),
      gate_speed_(o.gate_speed),
      gate_max_duration_(o.gate_max_duration),
      learn_(o.learn),
      learn_min_speed_(o.learn_min_speed),
      trust_(o.learn_keyframes, o.learn_min_samples),
      T_B_wheel_(T_B_wheel),
      speed_scale_(speed_scale) {}

WheelAid WheelAiding::keyframe(double t, const std::deque<WheelSample>& wheel, const NavState& previous,
                               const NavState& predicted, bool degenerate, bool imu_gap) {
  if (reference_) reference_->imu_dv += forwardSpeed(predicted) - forwardSpeed(previous);
  WheelAid aid;
  aid.raw_speed = speedOver(wheel, t - window_, t + window_);
  if (!aid.raw_speed) return aid;
  aid.speed = *aid.raw_speed * trust_.scale();
  if (only_degenerate_ && !degenerate) return aid;
  if (gateAccepts(t, *aid.speed, imu_gap)) {
    const double sigma_forward = std::hypot(sigma_forward_, trust_.forwardResidual());
    const double sigma_lateral = std::hypot(sigma_lateral_, trust_.lateralResidual());
    aid.velocity = makeWheelVelocity(*aid.speed, T_B_wheel_.linear(), sigma_forward, sigma_lateral, sigma_vertical_);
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

void WheelAiding::learn(double raw_wheel_speed, const NavState& smoothed) {
  if (!learn_) return;
  const Vec3 v_wheel_frame = T_B_wheel_.linear().transpose() * (smoothed.T_W_B.linear().transpose() * smoothed.v_W);
  if (std::abs(v_wheel_frame.x()) < learn_min_speed_) return;
  trust_.learn(raw_wheel_speed, v_wheel_frame.x(), v_wheel_frame.y());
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
  spdlog::debug("wheel factor at {} skipped: the wheel speed changed {:.3f} m/s more than the IMU's since {}",
                sinceStartAndStamp(t), innovation, sinceStart(reference_->t));
  return false;
}

}  // namespace lion
