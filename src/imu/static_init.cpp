#include "lion/imu/static_init.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lion {
namespace {

bool finiteSample(const ImuSample& s) { return std::isfinite(s.t) && s.acc_B.allFinite() && s.omega_B.allFinite(); }

/// Largest per-axis standard deviation (two-pass: mean first).
double maxAxisStd(const std::vector<Vec3>& x, const Vec3& mean) {
  if (x.size() < 2) return 0.0;
  Vec3 var = Vec3::Zero();
  for (const Vec3& v : x) var += (v - mean).cwiseAbs2();
  var /= static_cast<double>(x.size() - 1);
  return std::sqrt(var.maxCoeff());
}

}  // namespace

NavState StaticInitResult::state() const {
  NavState s;
  s.t = t;
  s.T_W_B = makePose(R_W_B, Vec3::Zero());
  s.v_W = Vec3::Zero();
  return s;
}

Mat3 gravityAlignedRotation(const Vec3& f_B) {
  // R = Ry(pitch) Rx(roll) gives R^T e_z = (-sin p, cos p sin r, cos p cos r).
  const double roll = std::atan2(f_B.y(), f_B.z());
  const double pitch = std::atan2(-f_B.x(), std::hypot(f_B.y(), f_B.z()));
  return (Eigen::AngleAxisd(pitch, Vec3::UnitY()) * Eigen::AngleAxisd(roll, Vec3::UnitX())).toRotationMatrix();
}

StaticInitResult estimateStaticInit(const std::vector<ImuSample>& samples, const InitConfig& config, double gravity) {
  StaticInitResult r;
  std::vector<Vec3> acc, gyro;
  acc.reserve(samples.size());
  gyro.reserve(samples.size());
  double t_min = 0.0, t_max = 0.0;
  for (const ImuSample& s : samples) {
    if (!finiteSample(s)) {
      ++r.num_rejected;
      continue;
    }
    if (acc.empty()) t_min = t_max = s.t;
    t_min = std::min(t_min, s.t);
    t_max = std::max(t_max, s.t);
    acc.push_back(s.acc_B);
    gyro.push_back(s.omega_B);
  }
  r.num_samples = acc.size();
  r.t = t_max;
  r.duration = acc.empty() ? 0.0 : t_max - t_min;
  if (acc.size() < 2 || r.duration + 1e-9 < config.static_duration) {
    std::ostringstream m;
    m << "not enough IMU data: " << r.num_samples << " finite samples over " << r.duration << " s (need "
      << config.static_duration << " s)";
    r.message = m.str();
    return r;
  }
  Vec3 acc_mean = Vec3::Zero(), gyro_mean = Vec3::Zero();
  for (std::size_t k = 0; k < acc.size(); ++k) {
    acc_mean += acc[k];
    gyro_mean += gyro[k];
  }
  acc_mean /= static_cast<double>(acc.size());
  gyro_mean /= static_cast<double>(gyro.size());
  r.accel_mean_norm = acc_mean.norm();
  r.gyro_std = maxAxisStd(gyro, gyro_mean);
  r.accel_std = maxAxisStd(acc, acc_mean);
  if (!(r.accel_mean_norm > 1e-6)) {
    r.message = "mean specific force is zero: gravity direction undefined (free fall or a dead accelerometer)";
    spdlog::warn("static init: {}", r.message);
    return r;
  }
  r.valid = true;
  r.is_static = r.gyro_std <= config.static_gyro_threshold && r.accel_std <= config.static_accel_threshold;
  r.accel_magnitude_ok = std::abs(r.accel_mean_norm - gravity) <= config.accel_magnitude_tolerance;
  r.R_W_B = gravityAlignedRotation(acc_mean);
  r.gravity_B = -gravity * acc_mean / r.accel_mean_norm;
  r.bias.gyro = r.is_static ? gyro_mean : Vec3::Zero();

  std::ostringstream m;
  if (!r.is_static) {
    m << "moving start: angular-rate std " << r.gyro_std << " rad/s (max " << config.static_gyro_threshold
      << "), specific-force std " << r.accel_std << " m/s^2 (max " << config.static_accel_threshold
      << "); best-effort gravity from the mean specific force, gyro bias not estimated";
  }
  if (!r.accel_magnitude_ok) {
    if (!m.str().empty()) m << "; ";
    m << "|mean specific force| " << r.accel_mean_norm << " m/s^2 differs from gravity " << gravity << " by more than "
      << config.accel_magnitude_tolerance << " (accelerometer scale or units?)";
  }
  r.message = m.str();
  if (!r.message.empty()) spdlog::warn("static init at t = {:.3f}: {}", r.t, r.message);
  return r;
}

std::optional<StaticInitResult> StaticInitializer::add(const ImuSample& s) {
  if (result_) return result_;
  if (!finiteSample(s)) {
    ++rejected_;
    return std::nullopt;
  }
  if (!samples_.empty() && s.t <= samples_.back().t) return std::nullopt;  // duplicate or out of order
  samples_.push_back(s);
  // Keep the shortest suffix that still spans the window.
  const double T = config_.static_duration;
  while (samples_.size() > 2 && s.t - samples_[1].t + 1e-9 >= T) samples_.pop_front();
  if (s.t - samples_.front().t + 1e-9 < T) return std::nullopt;
  StaticInitResult r = estimateStaticInit({samples_.begin(), samples_.end()}, config_, gravity_);
  r.num_rejected += rejected_;
  if (!r.valid) return std::nullopt;  // e.g. zero specific force: slide on
  result_ = r;
  samples_.clear();
  return result_;
}

}  // namespace lion
