#include "lion/core/log_time.h"
#include "lion/baselines/wio.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "lion/imu/imu_limits.h"
#include "lion/imu/imu_noise_config.h"
#include "lion/imu/static_init.h"

namespace lion {
namespace {

constexpr std::size_t kMaxPendingWheel = 1000;

/// Log the first few occurrences of a problem, then every 100th.
bool shouldLog(std::size_t count) { return count <= 5 || count % 100 == 0; }

bool finiteSample(const ImuSample& s) { return std::isfinite(s.t) && s.acc_B.allFinite() && s.omega_B.allFinite(); }
bool finiteSample(const WheelSample& s) {
  return std::isfinite(s.t) && std::isfinite(s.v_forward) && std::isfinite(s.yaw_rate) &&
         std::isfinite(s.var_v_forward) && std::isfinite(s.var_yaw_rate);
}

}  // namespace

WheelInertialOdometry::WheelInertialOdometry(const WioConfig& config, const ImuConfig& imu, const WheelConfig& wheel)
    : config_(config),
      imu_config_(imu),
      imu_gap_(ImuGapRule::fromConfig(imu)),
      wheel_speed_scale_(wheel.speed_scale),
      T_B_O_(wheel.T_B_wheel.toPose()),
      ekf_(imuNoiseFromConfig(imu), Vec3(0.0, 0.0, -imu.gravity), T_B_O_) {
  validateConfig(config_);
  validateConfig(imu_config_);
  WheelConfig wheel_config = wheel;
  validateConfig(wheel_config);
  ekf_.setHeadingLocked(!config_.velocity_updates_heading);
  if (config_.max_imu_step > imu_gap_.max_interval) {
    throw ConfigError("wio.max_imu_step", "must not exceed the IMU gap threshold " + std::to_string(imu_gap_.max_interval) +
                                              " s (max(0.05 s, 10 / imu.rate))");
  }
}

HealthState WheelInertialOdometry::health() const {
  if (!initialized_) return HealthState::kInitializing;
  if (!ekf_.finite()) return HealthState::kError;
  if (t_ - last_wheel_t_ > config_.wheel_timeout) return HealthState::kWarn;
  if (t_ - last_gap_t_ < 1.0) return HealthState::kWarn;
  return HealthState::kOk;
}

bool WheelInertialOdometry::addWheel(const WheelSample& wheel) {
  if (!finiteSample(wheel)) {
    ++stats_.wheel_dropped;
    if (shouldLog(stats_.wheel_dropped)) spdlog::warn("wio: non-finite wheel sample dropped ({} so far)", stats_.wheel_dropped);
    return false;
  }
  if (!initialized_) {
    init_wheel_.push_back(wheel);
    return true;
  }
  if (wheel.t > t_) {
    // Held until the IMU prediction reaches it; kept time-ordered, repeated stamps dropped.
    auto it = std::upper_bound(pending_wheel_.begin(), pending_wheel_.end(), wheel.t,
                               [](double t, const WheelSample& w) { return t < w.t; });
    if (it != pending_wheel_.begin() && std::prev(it)->t == wheel.t) {
      ++stats_.wheel_dropped;
      return false;
    }
    pending_wheel_.insert(it, wheel);
    if (pending_wheel_.size() > kMaxPendingWheel) {
      pending_wheel_.pop_front();
      ++stats_.wheel_dropped;
      if (shouldLog(stats_.wheel_dropped)) spdlog::warn("wio: no IMU data, oldest held wheel sample dropped");
    }
    return true;
  }
  if (t_ - wheel.t > config_.max_wheel_delay || history_.empty() || history_.front().t > wheel.t) {
    ++stats_.wheel_dropped;
    if (shouldLog(stats_.wheel_dropped)) {
      spdlog::warn("wio: wheel sample {:.3f} s behind the filter dropped ({} so far)", t_ - wheel.t, stats_.wheel_dropped);
    }
    return false;
  }
  if (alreadyApplied(wheel.t)) {
    ++stats_.wheel_dropped;
    return false;
  }
  replayFrom(wheel);
  rememberApplied(wheel);
  return true;
}

void WheelInertialOdometry::replayFrom(const WheelSample& late_wheel) {
  // Last snapshot at or before the wheel stamp; the samples after it are replayed.
  std::size_t j = history_.size() - 1;
  while (j > 0 && history_[j].t > late_wheel.t) --j;
  std::vector<ImuSample> replay;
  for (std::size_t k = j + 1; k < history_.size(); ++k) replay.push_back(history_[k].imu);
  const Snapshot& s = history_[j];
  ekf_ = s.ekf;
  t_ = s.t;
  last_imu_ = s.imu;
  last_wheel_t_ = s.last_wheel_t;
  last_gap_t_ = s.last_gap_t;
  pending_wheel_ = s.pending_wheel;
  history_.erase(history_.begin() + static_cast<std::ptrdiff_t>(j) + 1, history_.end());
  auto it = std::upper_bound(pending_wheel_.begin(), pending_wheel_.end(), late_wheel.t,
                             [](double t, const WheelSample& w) { return t < w.t; });
  pending_wheel_.insert(it, late_wheel);
  // Wheel samples applied after the snapshot's time must be applied again (those that
  // arrived before the snapshot are in its pending queue already).
  for (const WheelSample& w : applied_wheel_) {
    if (w.t <= t_) continue;
    auto pos = std::upper_bound(pending_wheel_.begin(), pending_wheel_.end(), w.t,
                                [](double t, const WheelSample& x) { return t < x.t; });
    if (pos == pending_wheel_.begin() || std::prev(pos)->t != w.t) pending_wheel_.insert(pos, w);
  }
  replaying_ = true;
  for (const ImuSample& imu : replay) processImu(imu, true);
  replaying_ = false;
  ++stats_.wheel_replays;
}

std::optional<OdometryOutput> WheelInertialOdometry::addImu(const ImuSample& imu) {
  if (!finiteSample(imu) || (have_imu_ && imu.t <= last_imu_.t)) {
    ++stats_.imu_dropped;
    if (shouldLog(stats_.imu_dropped)) {
      spdlog::warn("wio: IMU sample at {} dropped ({}; {} so far)", sinceStartAndStamp(imu.t, 6),
                   finiteSample(imu) ? "not after the previous sample" : "non-finite", stats_.imu_dropped);
    }
    return std::nullopt;
  }
  if (ImuSaturationRule::fromConfig(imu_config_).saturated(imu)) {
    // Not the motion: not integrated; the next sample bridges the hole as a gap.
    ++stats_.imu_saturated;
    if (shouldLog(stats_.imu_saturated)) {
      spdlog::warn("wio: saturated IMU sample at {} not integrated ({} so far)", sinceStartAndStamp(imu.t, 6), stats_.imu_saturated);
    }
    return std::nullopt;
  }
  if (!initialized_) {
    tryInitialize(imu);
    last_imu_ = imu;
    have_imu_ = true;
    if (!initialized_) return std::nullopt;
    ++stats_.imu_used;
    return output();
  }
  processImu(imu, false);
  if (!ekf_.finite()) {
    restart("the filter state became non-finite");
    return std::nullopt;
  }
  ++stats_.imu_used;
  return output();
}

void WheelInertialOdometry::processImu(const ImuSample& imu, bool replay) {
  const double dt = imu.t - last_imu_.t;
  const bool gap = imu_gap_.isGap(dt);
  if (gap) {
    last_gap_t_ = imu.t;
    if (!replay) {
      ++stats_.imu_gaps;
      spdlog::warn("wio: IMU gap of {:.3f} s at {}, bridged by holding the last measurement", dt, sinceStartAndStamp(imu.t));
    }
  }
  // Measurements over the interval: the mean of its two ends (the last sample across a gap).
  const Vec3 acc = gap ? last_imu_.acc_B : Vec3(0.5 * (last_imu_.acc_B + imu.acc_B));
  const Vec3 omega = gap ? last_imu_.omega_B : Vec3(0.5 * (last_imu_.omega_B + imu.omega_B));
  while (!pending_wheel_.empty() && pending_wheel_.front().t <= imu.t) {
    const WheelSample w = pending_wheel_.front();
    pending_wheel_.pop_front();
    predictTo(w.t, acc, omega);
    const double a = gap ? 0.0 : (w.t - last_imu_.t) / dt;
    applyWheel(w, (1.0 - a) * last_imu_.omega_B + a * imu.omega_B);
    if (!replay) rememberApplied(w);
  }
  predictTo(imu.t, acc, omega);
  last_imu_ = imu;
  if (config_.nhc_at_imu_rate) applyNhc();
  // History for replays of late wheel samples.
  history_.push_back({imu, ekf_, t_, last_wheel_t_, last_gap_t_, pending_wheel_});
  while (history_.size() > 2 && history_[1].t < t_ - config_.max_wheel_delay) history_.pop_front();
  while (!applied_wheel_.empty() && applied_wheel_.front().t < t_ - config_.max_wheel_delay - 1.0) {
    applied_wheel_.pop_front();
  }
}

void WheelInertialOdometry::predictTo(double t, const Vec3& acc_B, const Vec3& omega_B) {
  while (t - t_ > 1e-12) {
    const double dt = std::min(t - t_, config_.max_imu_step);
    ekf_.predict(acc_B, omega_B, dt);
    t_ += dt;
  }
  t_ = std::max(t_, t);
}

void WheelInertialOdometry::applyWheel(const WheelSample& wheel, const Vec3& omega) {
  const double var_v = std::max(wheel.var_v_forward, config_.min_speed_sigma * config_.min_speed_sigma);
  const Vec3 v_O = ekf_.wheelVelocity(omega);
  const auto H_v = ekf_.wheelVelocityJacobian(omega);
  bool applied = true;
  if (config_.nhc_at_imu_rate) {
    // Lateral and vertical are constrained at IMU rate: only the forward speed here.
    Eigen::Matrix<double, 1, 1> r, Rm;
    r << wheel_speed_scale_ * wheel.v_forward - v_O.x();
    Rm << var_v;
    const WioEkf::Mat15 mask = ekf_.headingLockMask();
    ekf_.update<1>(r, H_v.row(0), Rm, config_.wheel_gate_chi2, &applied,
                   config_.velocity_updates_heading ? nullptr : &mask);
  } else {
    const Vec3 r(wheel_speed_scale_ * wheel.v_forward - v_O.x(), -v_O.y(), -v_O.z());
    const Vec3 var(var_v, config_.nhc_sigma_lateral * config_.nhc_sigma_lateral,
                   config_.nhc_sigma_vertical * config_.nhc_sigma_vertical);
    const WioEkf::Mat15 mask = ekf_.headingLockMask();
    ekf_.update<3>(r, H_v, Mat3(var.asDiagonal()), config_.wheel_gate_chi2, &applied,
                   config_.velocity_updates_heading ? nullptr : &mask);
    ++stats_.nhc_updates;
  }
  if (!applied) {
    if (replaying_) return;
    ++stats_.wheel_gated;
    if (shouldLog(stats_.wheel_gated)) spdlog::warn("wio: wheel speed rejected by the innovation gate at {}", sinceStartAndStamp(wheel.t));
    return;
  }
  // The wheel yaw rate measures the gyro bias well only at standstill (encoders at zero);
  // while moving, skid-steer yaw slip, track scale error and slip patches are errors that
  // last seconds, which a white-noise measurement model would pour into the bias.
  const bool standstill = std::abs(wheel.v_forward) < config_.init_static_speed && std::abs(wheel.yaw_rate) < config_.init_static_gyro;
  if (config_.use_wheel_yaw_rate && (standstill || config_.wheel_yaw_rate_moving)) {
    const double var_w = std::max(wheel.var_yaw_rate, config_.min_yaw_rate_sigma * config_.min_yaw_rate_sigma);
    Eigen::Matrix<double, 1, 1> r, Rm;
    r << wheel.yaw_rate - ekf_.wheelYawRate(omega);
    Rm << var_w;
    const WioEkf::Mat15 bias_only = ekf_.headingLockMask(false);
    ekf_.update<1>(r, ekf_.wheelYawRateJacobian(), Rm, 0.0, nullptr, config_.velocity_updates_heading ? nullptr : &bias_only);
  }
  last_wheel_t_ = std::max(last_wheel_t_, wheel.t);
  if (!replaying_) ++stats_.wheel_used;
}

void WheelInertialOdometry::rememberApplied(const WheelSample& wheel) {
  auto pos = std::upper_bound(applied_wheel_.begin(), applied_wheel_.end(), wheel.t,
                              [](double t, const WheelSample& x) { return t < x.t; });
  applied_wheel_.insert(pos, wheel);
}

bool WheelInertialOdometry::alreadyApplied(double t) const {
  auto pos = std::lower_bound(applied_wheel_.begin(), applied_wheel_.end(), t,
                              [](const WheelSample& x, double v) { return x.t < v; });
  return pos != applied_wheel_.end() && pos->t == t;
}

void WheelInertialOdometry::applyNhc() {
  const Vec3 omega = last_imu_.omega_B;
  const Vec3 v_O = ekf_.wheelVelocity(omega);
  const auto H = ekf_.wheelVelocityJacobian(omega);
  const Eigen::Vector2d r(-v_O.y(), -v_O.z());
  const Eigen::Vector2d var(config_.nhc_sigma_lateral * config_.nhc_sigma_lateral,
                            config_.nhc_sigma_vertical * config_.nhc_sigma_vertical);
  const WioEkf::Mat15 mask = ekf_.headingLockMask();
  ekf_.update<2>(r, Eigen::Matrix<double, 2, WioEkf::kDim>(H.bottomRows<2>()), Eigen::Matrix2d(var.asDiagonal()), 0.0,
                 nullptr, config_.velocity_updates_heading ? nullptr : &mask);
  ++stats_.nhc_updates;
}

void WheelInertialOdometry::tryInitialize(const ImuSample& imu) {
  init_imu_.push_back(imu);
  if (imu.t - init_imu_.front().t < config_.init_duration) return;

  const ImuWindowAverage avg = averageImuWindow(init_imu_);
  if (avg.acc_mean.norm() < 0.5 * imu_config_.gravity) {
    spdlog::warn("wio: mean specific force {:.2f} m/s^2 is far from gravity; initialization postponed",
                 avg.acc_mean.norm());
    init_imu_.erase(init_imu_.begin());
    return;
  }
  double max_speed = 0.0;
  for (const auto& w : init_wheel_) max_speed = std::max(max_speed, std::abs(w.v_forward));
  const bool static_start = max_speed < config_.init_static_speed && gyroAtRest(avg, config_.init_static_gyro);

  // W: z up (against gravity), x along the wheel frame's forward axis on the horizontal.
  const Mat3 R_W_B = gravityAlignedRotation(static_start ? avg.acc_mean : gravityWhileMoving(avg.acc_mean),
                                            T_B_O_.linear().col(0));
  WioState x;
  x.q_W_B = Quat(R_W_B);
  x.bias.gyro = static_start ? avg.gyro_mean : Vec3::Zero();
  if (!init_wheel_.empty()) {
    const WheelSample& w = init_wheel_.back();
    x.v_W = R_W_B * T_B_O_.linear() * Vec3(wheel_speed_scale_ * w.v_forward, 0.0, 0.0);
    last_wheel_t_ = w.t;
  }
  // Static: the bias is the mean of the averaged gyro, uncertain by its standard error
  // (twice that, to stay conservative); init_sigma_gyro_bias caps it.
  const double sigma_gyro_bias = static_start
                                     ? std::min(config_.init_sigma_gyro_bias,
                                                2.0 * avg.gyroBiasSigma(imu_config_.gyro_noise_density))
                                     : std::max(config_.init_sigma_gyro_bias, 0.02);
  ekf_.reset(x, initialCovariance(R_W_B, sigma_gyro_bias));
  t_ = imu.t;
  stats_.static_start = static_start;
  initialized_ = true;
  if (!static_start) {
    spdlog::warn("wio: initialized while moving (wheel speed up to {:.2f} m/s, gyro {:.3f} rad/s): best-effort "
                 "gravity from the mean specific force, gyro bias left at 0",
                 max_speed, avg.gyro_mean.norm());
  } else {
    spdlog::info("wio: initialized at {} from {} static IMU samples", sinceStartAndStamp(imu.t), init_imu_.size());
  }
  startFiltering(imu);
}

Vec3 WheelInertialOdometry::gravityWhileMoving(const Vec3& f_mean_B) const {
  // The mean specific force also holds the mean acceleration; remove the part the wheel
  // data sees (forward: speed change, lateral: speed x yaw rate).
  if (init_wheel_.size() < 2 || init_wheel_.back().t - init_wheel_.front().t <= 0.05) return f_mean_B;
  const WheelSample& w0 = init_wheel_.front();
  const WheelSample& w1 = init_wheel_.back();
  double v_mean = 0.0, yaw_rate_mean = 0.0;
  for (const auto& w : init_wheel_) {
    v_mean += w.v_forward;
    yaw_rate_mean += w.yaw_rate;
  }
  v_mean *= wheel_speed_scale_ / static_cast<double>(init_wheel_.size());
  yaw_rate_mean /= static_cast<double>(init_wheel_.size());
  const Vec3 a_O(wheel_speed_scale_ * (w1.v_forward - w0.v_forward) / (w1.t - w0.t), v_mean * yaw_rate_mean, 0.0);
  return f_mean_B - T_B_O_.linear() * a_O;
}

WioEkf::Mat15 WheelInertialOdometry::initialCovariance(const Mat3& R_W_B, double sigma_gyro_bias) const {
  WioEkf::Mat15 P = WioEkf::Mat15::Zero();
  // Attitude uncertainty: roll and pitch about W's horizontal axes, yaw about z (W frame),
  // expressed for the right perturbation: Sigma_B = R^T Sigma_W R.
  const Vec3 att_W(config_.init_sigma_roll_pitch, config_.init_sigma_roll_pitch, config_.init_sigma_yaw);
  P.block<3, 3>(0, 0) = R_W_B.transpose() * Mat3(att_W.cwiseProduct(att_W).asDiagonal()) * R_W_B;
  P.block<3, 3>(3, 3) = Mat3::Identity() * config_.init_sigma_velocity * config_.init_sigma_velocity;
  P.block<3, 3>(6, 6) = Mat3::Identity() * 1e-6;
  P.block<3, 3>(9, 9) = Mat3::Identity() * config_.init_sigma_accel_bias * config_.init_sigma_accel_bias;
  P.block<3, 3>(12, 12) = Mat3::Identity() * sigma_gyro_bias * sigma_gyro_bias;
  return P;
}

void WheelInertialOdometry::startFiltering(const ImuSample& imu) {
  // Wheel samples that arrived during the initialization and are newer than it wait.
  for (const auto& w : init_wheel_) {
    if (w.t > t_) pending_wheel_.push_back(w);
  }
  std::sort(pending_wheel_.begin(), pending_wheel_.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  init_imu_.clear();
  init_wheel_.clear();
  last_imu_ = imu;
  history_.clear();
  applied_wheel_.clear();
  history_.push_back({imu, ekf_, t_, last_wheel_t_, last_gap_t_, pending_wheel_});
}

void WheelInertialOdometry::restart(const char* reason) {
  spdlog::error("wio: {} at {}; re-initializing", reason, sinceStartAndStamp(t_));
  ++stats_.restarts;
  initialized_ = false;
  init_imu_.clear();
  init_wheel_.clear();
  pending_wheel_.clear();
  history_.clear();
  applied_wheel_.clear();
}

OdometryOutput WheelInertialOdometry::output() const {
  OdometryOutput out;
  out.t = t_;
  const Mat3 R = ekf_.R_W_B();
  out.T_W_B = makePose(R, ekf_.state().p_W);
  out.v_W = ekf_.state().v_W;
  out.omega_B = last_imu_.omega_B - ekf_.state().bias.gyro;
  // Pose covariance in [phi; rho] for the right perturbation T Exp(xi): rho = R^T dp.
  const auto& P = ekf_.covariance();
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> Pp;
  Pp << P.block<3, 3>(0, 0), P.block<3, 3>(0, 6), P.block<3, 3>(6, 0), P.block<3, 3>(6, 6);
  J.topLeftCorner<3, 3>() = Mat3::Identity();
  J.bottomRightCorner<3, 3>() = R.transpose();
  out.covariance = J * Pp * J.transpose();
  out.health = health();
  return out;
}

}  // namespace lion
