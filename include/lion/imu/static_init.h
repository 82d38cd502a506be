#pragma once
/// Static initialization from a window of IMU samples: the window's average
/// (averageImuWindow: mean specific force and rate, their spread), the gravity direction ->
/// initial R_W_B (roll and pitch; yaw 0, or a body axis as W's x: gravityAlignedRotation),
/// gyroscope bias = mean angular rate with its standard error (ImuWindowAverage::
/// gyroBiasSigma), accelerometer-magnitude check, and two moving-start tests: per-axis std
/// of the rate and of the specific force (estimateStaticInit, LION) or the rate's distance
/// from zero and from its mean (gyroAtRest, the wheel-inertial odometry, which adds its
/// wheel speed). A start while moving is flagged and logged; its gravity estimate is best
/// effort (the mean specific force).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "lion/config/estimator_config.h"
#include "lion/core/types.h"
#include "lion/imu/nav_state.h"

namespace lion {

/// Mean and spread of the finite samples of an IMU window.
struct ImuWindowAverage {
  std::size_t num_samples = 0;      ///< finite samples averaged
  std::size_t num_rejected = 0;     ///< non-finite samples skipped
  double t_first = 0.0, t_last = 0.0;  ///< earliest and latest finite stamp [s]
  Vec3 acc_mean = Vec3::Zero();     ///< mean specific force [m/s^2]
  Vec3 gyro_mean = Vec3::Zero();    ///< mean angular rate [rad/s]
  double gyro_std = 0.0;            ///< largest per-axis std of the angular rate [rad/s]
  double accel_std = 0.0;           ///< largest per-axis std of the specific force [m/s^2]
  double gyro_max_deviation = 0.0;  ///< largest |omega_B - gyro_mean| of a sample [rad/s]

  double duration() const { return num_samples == 0 ? 0.0 : t_last - t_first; }  ///< [s]
  /// Standard error of gyro_mean as the estimate of a constant gyro bias under white rate
  /// noise of this density [rad/s/sqrt(Hz)]: density / sqrt(duration), the duration floored
  /// at 1 ms [rad/s].
  double gyroBiasSigma(double gyro_noise_density) const {
    return gyro_noise_density / std::sqrt(std::max(duration(), 1e-3));
  }
};

/// Averages the samples in the order given (non-finite ones skipped and counted).
ImuWindowAverage averageImuWindow(const std::vector<ImuSample>& samples);

/// Moving-start test on the rate alone: at rest when |gyro_mean| < max_rate and every
/// sample is within max_rate of the mean (gyro_max_deviation < max_rate) [rad/s].
bool gyroAtRest(const ImuWindowAverage& average, double max_rate);

struct StaticInitResult {
  bool valid = false;               ///< enough finite samples spanning static_duration: estimates usable
  bool is_static = false;           ///< rate and specific-force std below the thresholds
  bool accel_magnitude_ok = false;  ///< | |mean specific force| - gravity | <= accel_magnitude_tolerance
  /// Static, but the mean rate (taken as the gyro bias) exceeds InitConfig::max_gyro_bias:
  /// a steady turn looks like this (the message says so).
  bool large_gyro_mean = false;
  double t = 0.0;                   ///< time of the newest sample used: the time of state() [s]
  double duration = 0.0;            ///< time spanned by the samples used [s]
  std::size_t num_samples = 0;      ///< finite samples used
  std::size_t num_rejected = 0;     ///< non-finite samples skipped
  Mat3 R_W_B = Mat3::Identity();    ///< roll and pitch from gravity, yaw 0
  Vec3 gravity_B = Vec3::Zero();    ///< gravity in B, magnitude = the configured gravity [m/s^2]
  ImuBias bias;                     ///< gyro: mean rate if static (else 0); acc: 0 (not observable here)
  double accel_mean_norm = 0.0;     ///< |mean specific force| [m/s^2]
  double gyro_std = 0.0;            ///< largest per-axis std of the angular rate [rad/s]
  double accel_std = 0.0;           ///< largest per-axis std of the specific force [m/s^2]
  std::string message;              ///< "" when valid, static and the magnitude is ok; else why not

  /// State at t: attitude R_W_B, position 0, velocity 0.
  NavState state() const;
};

/// Estimates the initial attitude and gyro bias from samples (any order; non-finite samples
/// are skipped). gravity: magnitude [m/s^2] (imu.gravity). Logs a warning when not static
/// or when the magnitude check fails.
StaticInitResult estimateStaticInit(const std::vector<ImuSample>& samples, const InitConfig& config, double gravity);

/// Roll/pitch rotation R_W_B (yaw 0) that maps the measured specific-force direction f_B of a
/// body at rest onto +z of W (i.e. gravity onto -z). f_B must be non-zero.
Mat3 gravityAlignedRotation(const Vec3& f_B);

/// R_W_B with W's z along f_B (against gravity) and W's x along the body axis forward_B
/// projected on the horizontal (any horizontal axis when forward_B is nearly vertical).
/// f_B must be non-zero.
Mat3 gravityAlignedRotation(const Vec3& f_B, const Vec3& forward_B);

/// Keeps the newest samples spanning config.static_duration and estimates once they do
/// (samples not after the newest one and non-finite ones are skipped); then done().
class StaticInitializer {
 public:
  StaticInitializer(const InitConfig& config, double gravity) : config_(config), gravity_(gravity) {}
  /// Adds a sample; returns the result once the window is complete (then on every call).
  std::optional<StaticInitResult> add(const ImuSample& s);
  bool done() const { return result_.has_value(); }
  void reset() {
    samples_.clear();
    result_.reset();
    rejected_ = 0;
  }

 private:
  InitConfig config_;
  double gravity_;
  std::deque<ImuSample> samples_;
  std::optional<StaticInitResult> result_;
  std::size_t rejected_ = 0;
};

}  // namespace lion
