#include "lion/core/log_time.h"
#include "lion/core/log_limiter.h"
#include "lion/imu/imu_propagator.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <stdexcept>

#include "lion/imu/sample_interpolation.h"

namespace lion {
namespace {
bool finiteSample(const ImuSample& s) { return std::isfinite(s.t) && s.acc_B.allFinite() && s.omega_B.allFinite(); }
}  // namespace

std::string ImuPropagatorOptions::validate() const {
  if (!(noise.accel_noise_density > 0.0) || !(noise.gyro_noise_density > 0.0)) return "noise densities must be > 0";
  if (!g_W.allFinite()) return "gravity must be finite";
  if (!(max_dt > 0.0)) return "max_dt must be > 0";
  return "";
}

const char* toString(PropagateStatus s) {
  switch (s) {
    case PropagateStatus::kOk: return "ok";
    case PropagateStatus::kGap: return "gap";
    case PropagateStatus::kBeforeState: return "before_state";
    case PropagateStatus::kInvalid: return "invalid";
    case PropagateStatus::kNotInitialized: return "not_initialized";
  }
  return "?";
}

ImuPropagator::ImuPropagator(const ImuPropagatorOptions& options) : options_(options) {
  const std::string msg = options_.validate();
  if (!msg.empty()) throw std::invalid_argument("ImuPropagatorOptions: " + msg);
}

void ImuPropagator::reset(const NavState& state, const ImuBias& bias, const Mat9& covariance,
                          const std::optional<ImuSample>& sample_before) {
  start_t_ = state.t;
  state_ = state;
  bias_ = bias;
  cov_ = 0.5 * (covariance + covariance.transpose());
  steps_ = 0;
  last_.reset();
  if (sample_before && finiteSample(*sample_before) && sample_before->t <= state.t) last_ = sample_before;
  if (last_) omega_B_ = last_->omega_B - bias.gyro;
  initialized_ = true;
}

PropagateStatus ImuPropagator::propagate(const ImuSample& s) {
  if (!initialized_) return PropagateStatus::kNotInitialized;
  if (!finiteSample(s)) return PropagateStatus::kInvalid;
  const double t_a = state_.t;
  if (s.t <= t_a) {
    if (!last_ || s.t >= last_->t) last_ = s;
    return PropagateStatus::kBeforeState;
  }
  const double dt = s.t - t_a;
  Vec3 acc = s.acc_B, omega = s.omega_B;
  if (options_.interpolate && last_ && s.t > last_->t) {
    const ImuSample mid = lerpSample(*last_, s, 0.5 * (t_a + s.t));
    acc = mid.acc_B;
    omega = mid.omega_B;
  }
  const Vec3 a = acc - bias_.acc;
  const Vec3 w = omega - bias_.gyro;
  const Mat3 R = state_.T_W_B.linear();
  const PreintegrationStepTerms terms = preintegrationStepTerms(R, w, dt);
  const double qa = options_.noise.accel_noise_density * options_.noise.accel_noise_density / dt;
  const double qg = options_.noise.gyro_noise_density * options_.noise.gyro_noise_density / dt;
  propagateStepCovariance(cov_, terms, a, dt, qa, qg);
  const Vec3 acc_W = terms.R_mid * a + options_.g_W;
  state_.T_W_B.translation() += dt * state_.v_W + 0.5 * dt * dt * acc_W;
  state_.v_W += dt * acc_W;
  Mat3 R_next = R * terms.dR_inc;
  if (++steps_ % 256 == 0) R_next = Quat(R_next).normalized().toRotationMatrix();
  state_.T_W_B.linear() = R_next;
  state_.t = s.t;

  omega_B_ = s.omega_B - bias_.gyro;
  last_ = s;
  if (ImuGapRule{options_.max_dt}.isGap(dt)) {
    if (gap_log_.allow(s.t)) {
      spdlog::warn("ImuPropagator: {:.3f} s between IMU samples at {} (max {:.3f} s); integrated best-effort{}",
                   dt, sinceStartAndStamp(s.t, 6), options_.max_dt, gap_log_.suppressedNote());
    }
    return PropagateStatus::kGap;
  }
  return PropagateStatus::kOk;
}

Mat6 ImuPropagator::poseCovariance() const {
  Mat6 P;
  P.block<3, 3>(0, 0) = cov_.block<3, 3>(0, 0);
  P.block<3, 3>(0, 3) = cov_.block<3, 3>(0, 6);
  P.block<3, 3>(3, 0) = cov_.block<3, 3>(6, 0);
  P.block<3, 3>(3, 3) = cov_.block<3, 3>(6, 6);
  return P;
}

Mat6 ImuPropagator::poseCovarianceSE3() const {
  Mat6 J = Mat6::Identity();
  J.block<3, 3>(3, 3) = state_.T_W_B.linear().transpose();
  return J * poseCovariance() * J.transpose();
}

OdometryOutput ImuPropagator::output() const {
  OdometryOutput out;
  out.t = state_.t;
  out.T_W_B = state_.T_W_B;
  out.v_W = state_.v_W;
  out.omega_B = omega_B_;
  out.covariance = poseCovarianceSE3();
  out.health = HealthState::kOk;
  return out;
}

}  // namespace lion
