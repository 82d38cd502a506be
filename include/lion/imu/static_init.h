#pragma once
/// Static initialization from a window of IMU samples (InitConfig::static_duration):
/// gravity direction -> initial R_W_B (roll and pitch; yaw 0; gravity along -z of W),
/// gyroscope bias = mean angular rate, accelerometer-magnitude check. A start while moving
/// (per-axis std of the rate or of the specific force above the config thresholds) is
/// flagged and logged; its gravity estimate is best effort (the mean specific force).
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "lion/config/estimator_config.h"
#include "lion/core/types.h"
#include "lion/imu/nav_state.h"

namespace lion {

struct StaticInitResult {
  bool valid = false;               ///< enough finite samples spanning static_duration: estimates usable
  bool is_static = false;           ///< rate and specific-force std below the thresholds
  bool accel_magnitude_ok = false;  ///< | |mean specific force| - gravity | <= accel_magnitude_tolerance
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
