#include "lion/core/log_time.h"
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

Mat3 gravityAlignedRotation(const Vec3& f_B, const Vec3& forward_B) {
  const Vec3 z_B = f_B.normalized();  // W's z axis in B
  Vec3 x_B = forward_B - forward_B.dot(z_B) * z_B;
  if (x_B.norm() < 1e-3) x_B = z_B.unitOrthogonal();
  x_B.normalize();
  const Vec3 y_B = z_B.cross(x_B);
  Mat3 R_W_B;
  R_W_B.row(0) = x_B.transpose();
  R_W_B.row(1) = y_B.transpose();
  R_W_B.row(2) = z_B.transpose();
  return R_W_B;
}

ImuWindowAverage averageImuWindow(const std::vector<ImuSample>& samples) {
  ImuWindowAverage a;
  std::vector<Vec3> acc, gyro;
  acc.reserve(samples.size());
  gyro.reserve(samples.size());
  for (const ImuSample& s : samples) {
    if (!finiteSample(s)) {
      ++a.num_rejected;
      continue;
    }
    if (acc.empty()) a.t_first = a.t_last = s.t;
    a.t_first = std::min(a.t_first, s.t);
    a.t_last = std::max(a.t_last, s.t);
    acc.push_back(s.acc_B);
    gyro.push_back(s.omega_B);
  }
  a.num_samples = acc.size();
  if (acc.empty()) return a;
  for (std::size_t k = 0; k < acc.size(); ++k) {
    a.acc_mean += acc[k];
    a.gyro_mean += gyro[k];
  }
  a.acc_mean /= static_cast<double>(acc.size());
  a.gyro_mean /= static_cast<double>(gyro.size());
  a.gyro_std = maxAxisStd(gyro, a.gyro_mean);
  a.accel_std = maxAxisStd(acc, a.acc_mean);
  for (const Vec3& w : gyro) a.gyro_max_deviation = std::max(a.gyro_max_deviation, (w - a.gyro_mean).norm());
  return a;
}

bool gyroAtRest(const ImuWindowAverage& average, double max_rate) {
  return average.gyro_mean.norm() < max_rate && average.gyro_max_deviation < max_rate;
}

StaticInitResult estimateStaticInit(const std::vector<ImuSample>& samples, const InitConfig& config, double gravity) {
  StaticInitResult r;
  const ImuWindowAverage a = averageImuWindow(samples);
  r.num_rejected = a.num_rejected;
  r.num_samples = a.num_samples;
  r.t = a.t_last;
  r.duration = a.duration();
  if (a.num_samples < 2 || r.duration + 1e-9 < config.static_duration) {
    std::ostringstream m;
    m << "not enough IMU data: " << r.num_samples << " finite samples over " << r.duration << " s (need "
      << config.static_duration << " s)";
    r.message = m.str();
    return r;
  }
  const Vec3& acc_mean = a.acc_mean;
  const Vec3& gyro_mean = a.gyro_mean;
  r.accel_mean_norm = acc_mean.norm();
  r.gyro_std = a.gyro_std;
  r.accel_std = a.accel_std;
  if (!(r.accel_mean_norm > 1e-6)) {
    r.message = "mean specific force is zero: gravity direction undefined (free fall or a dead accelerometer)";
    spdlog::warn("static init: {}", r.message);
    return r;
  }
  r.valid = true;
  r.is_static = r.gyro_std <= config.static_gyro_threshold && r.accel_std <= config.static_accel_threshold;
  // A steady turn has a small rate spread, like a bias: a mean rate above a plausible bias
  // is reported (the bias is still estimated; the smoother corrects it with the lidar).
  r.large_gyro_mean = r.is_static && gyro_mean.norm() > config.max_gyro_bias;
  r.accel_magnitude_ok = std::abs(r.accel_mean_norm - gravity) <= config.accel_magnitude_tolerance;
  r.R_W_B = gravityAlignedRotation(acc_mean);
  r.gravity_B = -gravity * acc_mean / r.accel_mean_norm;
  r.bias.gyro = r.is_static ? gyro_mean : Vec3::Zero();

  std::ostringstream m;
  if (r.large_gyro_mean) {
    m << "mean angular rate " << gyro_mean.norm() << " rad/s taken as gyro bias is above init.max_gyro_bias ("
      << config.max_gyro_bias << " rad/s): if the platform was turning at the start, the bias is wrong";
  } else if (!r.is_static) {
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
  if (!r.message.empty()) spdlog::warn("static init at {}: {}", sinceStartAndStamp(r.t), r.message);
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
