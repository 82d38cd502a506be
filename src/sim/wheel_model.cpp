#include "lion/sim/wheel_model.h"

#include <algorithm>
#include <cmath>

namespace lion::sim {

WheelModel::WheelModel(const WheelModelConfig& config, double track, std::uint64_t seed)
    : config_(config), track_(track), rng_(deriveSeed(seed, "wheel")) {
  speed_scale_ = rng_.normal(config_.speed_scale_sigma);
  yaw_scale_ = rng_.normal(config_.yaw_scale_sigma);
  asymmetry_ = rng_.normal(config_.wheel_asymmetry_sigma);
  yaw_slip_ = rng_.normal(config_.yaw_slip_sigma);
}

WheelSample WheelModel::measure(const SplineTrajectory& trajectory, double t) {
  const TrajectoryState s = trajectory.evaluate(t);
  const Vec3 v_B = s.T_W_B.linear().transpose() * s.v_W;
  const double v = v_B.x();
  const double w = s.omega_B.z();
  WheelSample out;
  out.t = t;
  out.var_v_forward = std::max(config_.speed_noise * config_.speed_noise, 1e-6);
  out.var_yaw_rate = std::max(config_.yaw_rate_noise * config_.yaw_rate_noise, 1e-6);
  if (config_.noiseless) {
    out.v_forward = v;
    out.yaw_rate = w;
    return out;
  }
  const double dt = first_ ? 0.0 : std::max(0.0, t - last_t_);
  first_ = false;
  last_t_ = t;
  const double ds = std::abs(v) * dt;

  // Yaw slip: Ornstein-Uhlenbeck over distance driven.
  if (ds > 0.0) {
    const double a = ds / config_.yaw_slip_correlation;
    yaw_slip_ += -a * yaw_slip_ + config_.yaw_slip_sigma * std::sqrt(2.0 * a) * rng_.normal();
  }
  // Slip patches: Poisson over distance.
  if (patch_left_ > 0.0) {
    patch_left_ -= ds;
  } else if (ds > 0.0 && rng_.bernoulli(config_.slip_patch_rate * ds)) {
    patch_left_ = rng_.uniform(config_.slip_patch_min_length, config_.slip_patch_max_length);
    patch_slip_ = rng_.uniform(0.0, config_.slip_patch_max);
    patch_yaw_ = rng_.normal(config_.slip_patch_yaw_rate);
  }
  const bool in_patch = patch_left_ > 0.0;
  const double slip = in_patch ? patch_slip_ : 0.0;
  // Encoders read zero at rest: the noise fades out when the wheels stop.
  const double moving = std::min(1.0, (std::abs(v) + 0.5 * track_ * std::abs(w)) / 0.1);
  out.v_forward = v * (1.0 + speed_scale_) * (1.0 + slip) + moving * rng_.normal(config_.speed_noise);
  out.yaw_rate = w * (1.0 + yaw_scale_ - std::abs(yaw_slip_)) + 2.0 * v * asymmetry_ / track_ +
                 (in_patch ? patch_yaw_ * std::min(1.0, std::abs(v)) : 0.0) + moving * rng_.normal(config_.yaw_rate_noise);
  return out;
}

}  // namespace lion::sim
