#pragma once
/// Simulated skid-steer wheel odometry (Husky class): forward speed and yaw rate of the
/// base (aligned with the IMU body B), with the errors that make wheel-only dead reckoning
/// drift tens of percent over hundreds of metres:
///  - per-run scale errors of speed (tyre radius) and yaw rate (skid-steer effective track
///    differs from the one the odometry assumes);
///  - a left/right wheel radius mismatch (a yaw-rate error proportional to speed);
///  - yaw slip: a slowly varying (over distance) fraction of the yaw rate lost in turns;
///  - slip patches (mud, loose rock): a few metres where the wheels over-spin and the yaw
///    rate is off;
///  - white noise on both readings.
#include <string>

#include "lion/config/field.h"
#include "lion/core/types.h"
#include "lion/sim/random.h"
#include "lion/sim/spline_trajectory.h"

namespace lion::sim {

struct WheelModelConfig : cfg::Section {
  double rate = 50.0;                   ///< [Hz]
  double speed_noise = 0.02;            ///< white noise std of the speed [m/s]
  double yaw_rate_noise = 0.01;         ///< white noise std of the yaw rate [rad/s]
  double speed_scale_sigma = 0.03;      ///< per-run speed scale error std [-]
  double yaw_scale_sigma = 0.1;         ///< per-run yaw-rate scale error std [-]
  double wheel_asymmetry_sigma = 5e-4;  ///< left/right radius mismatch std [-]
  double yaw_slip_sigma = 0.2;          ///< std of the slowly varying yaw slip fraction [-]
  double yaw_slip_correlation = 10.0;   ///< correlation length of the yaw slip [m]
  double slip_patch_rate = 0.01;        ///< slip patches per metre driven [1/m]
  double slip_patch_min_length = 2.0;   ///< [m]
  double slip_patch_max_length = 8.0;   ///< [m]
  double slip_patch_max = 0.4;          ///< maximum wheel over-speed in a patch [-]
  double slip_patch_yaw_rate = 0.05;    ///< std of the yaw-rate error in a patch [rad/s]
  bool noiseless = false;               ///< exact body speed and yaw rate (oracle tests)
  bool enabled = true;                  ///< false: the platform has no wheel odometry (no wheel messages, no bag topic)

  template <class V>
  void visit(V& v) {
    v("rate", rate, cfg::range(1.0, 1000.0));
    v("speed_noise", speed_noise, cfg::nonNegative());
    v("yaw_rate_noise", yaw_rate_noise, cfg::nonNegative());
    v("speed_scale_sigma", speed_scale_sigma, cfg::range(0.0, 0.5));
    v("yaw_scale_sigma", yaw_scale_sigma, cfg::range(0.0, 0.5));
    v("wheel_asymmetry_sigma", wheel_asymmetry_sigma, cfg::range(0.0, 0.1));
    v("yaw_slip_sigma", yaw_slip_sigma, cfg::range(0.0, 1.0));
    v("yaw_slip_correlation", yaw_slip_correlation, cfg::positive());
    v("slip_patch_rate", slip_patch_rate, cfg::nonNegative());
    v("slip_patch_min_length", slip_patch_min_length, cfg::positive());
    v("slip_patch_max_length", slip_patch_max_length, cfg::positive());
    v("slip_patch_max", slip_patch_max, cfg::range(0.0, 5.0));
    v("slip_patch_yaw_rate", slip_patch_yaw_rate, cfg::nonNegative());
    v("noiseless", noiseless);
    v("enabled", enabled);
  }
  std::string validate() const {
    return slip_patch_max_length < slip_patch_min_length ? "slip_patch_max_length must not be below slip_patch_min_length" : "";
  }
};

class WheelModel {
 public:
  /// track: the robot's wheel track [m] (the radius mismatch turns into yaw rate through it).
  WheelModel(const WheelModelConfig& config, double track, std::uint64_t seed);
  /// The reading at t (call with increasing t, one call per sample).
  WheelSample measure(const SplineTrajectory& trajectory, double t);
  bool inSlipPatch() const { return patch_left_ > 0.0; }

 private:
  WheelModelConfig config_;
  double track_;
  Rng rng_;
  double speed_scale_ = 0.0, yaw_scale_ = 0.0, asymmetry_ = 0.0;
  double yaw_slip_ = 0.0;                 ///< OU state over distance
  double patch_left_ = 0.0;               ///< [m] left in the current slip patch
  double patch_slip_ = 0.0, patch_yaw_ = 0.0;
  double last_t_ = 0.0;
  bool first_ = true;
};

}  // namespace lion::sim
