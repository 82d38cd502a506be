#pragma once
/// The estimator's own section: when a lidar measurement is trusted and how the output
/// is propagated.
#include <string>

#include "lion/config/field.h"

namespace lion {

struct OdometryConfig : cfg::Section {
  /// A GICP result is rejected (keyframe kept with IMU only) when fewer than this fraction
  /// of the source points found a correspondence.
  double min_inlier_ratio = 0.3;
  int min_inliers = 50;
  /// ... or when it moved this far from the IMU guess [m], [rad].
  double max_guess_deviation_translation = 0.5;
  double max_guess_deviation_rotation = 0.2;
  /// After this many consecutive rejected scans the health turns ERROR (IMU-only output).
  int max_consecutive_lidar_failures = 20;
  /// Speeds above this are treated as divergence: the smoother is re-initialized [m/s].
  double max_speed = 20.0;

  /// Long-baseline lidar factor (beyond the paper): every long_baseline_every-th keyframe
  /// is also aligned with the keyframe long_baseline_keyframes before it (if still in the
  /// smoother window), and that relative pose enters the smoother as a second lidar factor.
  /// Over the longer baseline the robot turns and tilts more while GICP's error grows
  /// little, so the extrinsic lever arm is far better observed (docs/experiments/
  /// 2026-12-13-online-extrinsic.md). Off by default: on arch-coal-mine it costs accuracy (0.64 % against
  /// 0.44 %) and doubles the time per scan. 0 or 1: off; must span less than smoother.window.
  int long_baseline_keyframes = 0;
  int long_baseline_every = 1;

  /// Beyond the paper (issue 6 §5), off by default: worse in the shaft and on the tunnel
  /// runs than the wheel factor alone (docs/experiments/2026-12-13-lidar-slip.md).
  /// Degeneracy-aware lidar factor: translation directions
  /// of the GICP information with lambda_max / lambda > degeneracy_ratio (rotation
  /// eliminated) keep only degenerate_weight of their information (0: removed), so the
  /// lidar factor constrains only what the scene observes (lion/lidar/degeneracy.h).
  bool degeneracy_aware = false;
  double degeneracy_ratio = 10.0;
  double degenerate_weight = 0.0;
  /// Wheel factor (beyond the paper, on by default; no effect without wheel messages):
  /// each keyframe gets the body velocity measured by the wheels (forward speed averaged
  /// over wheel_window around the keyframe time; zero lateral and vertical speed), wheel
  /// frame wio.T_B_wheel (lion/backend/wheel_factor.h). The loose forward sigma lets the
  /// lidar and IMU lead where they observe the motion and the wheels fill in where the
  /// scene does not (docs/experiments/2026-12-13-lidar-slip.md: measured against 0.05 and 0.2-1.0 m/s).
  bool wheel_factor = true;
  /// Only on keyframes whose scan is degenerate (kappa above observability.kappa_threshold).
  bool wheel_factor_only_degenerate = false;
  double wheel_speed_sigma = 0.4;      ///< [m/s]
  double wheel_lateral_sigma = 0.05;   ///< [m/s]
  double wheel_vertical_sigma = 0.05;  ///< [m/s]
  double wheel_window = 0.05;          ///< half-width of the averaging window [s]
  /// A keyframe's wheel factor is skipped when the wheel speed changed by more than this
  /// beyond the change of forward speed the IMU integrated, both since the last keyframe
  /// with a wheel factor (wheels slipping; 0: never) [m/s]. Not across an IMU gap, and not
  /// when that keyframe is older than wheel_gate_max_duration (the wheels are then taken
  /// again and become the new reference).
  double wheel_gate_speed = 0.2;
  double wheel_gate_max_duration = 10.0;  ///< [s]

  /// Zero-velocity update (beyond the paper): a keyframe interval in which the robot
  /// stands still gets a zero-motion lidar factor (identity relative pose, zupt_sigma_*)
  /// instead of GICP, so scan matching cannot drift while the robot waits and the IMU
  /// factor pins the gyro bias. Standstill: the previous keyframe
  /// slower than zupt_max_speed, every IMU sample of the interval within
  /// zupt_max_gyro_deviation / zupt_max_accel_deviation of the interval's mean, and, when
  /// wheel data covers the interval, every wheel sample below zupt_max_wheel_speed and
  /// zupt_max_wheel_yaw_rate (zupt_require_wheels: no decision without wheel data).
  bool zero_velocity_update = true;
  double zupt_max_speed = 0.1;              ///< [m/s]
  double zupt_max_gyro_deviation = 0.03;    ///< [rad/s]
  double zupt_max_accel_deviation = 0.3;    ///< [m/s^2]
  double zupt_max_wheel_speed = 0.01;       ///< [m/s]
  double zupt_max_wheel_yaw_rate = 0.01;    ///< [rad/s]
  bool zupt_require_wheels = false;
  double zupt_sigma_translation = 0.002;    ///< [m] per keyframe interval
  double zupt_sigma_rotation = 2e-4;        ///< [rad] per keyframe interval

  template <class V>
  void visit(V& v) {
    v("min_inlier_ratio", min_inlier_ratio, cfg::range(0.0, 1.0));
    v("min_inliers", min_inliers, cfg::range(6, 1000000));
    v("max_guess_deviation_translation", max_guess_deviation_translation, cfg::positive());
    v("max_guess_deviation_rotation", max_guess_deviation_rotation, cfg::positive());
    v("max_consecutive_lidar_failures", max_consecutive_lidar_failures, cfg::range(1, 100000));
    v("max_speed", max_speed, cfg::positive());
    v("long_baseline_keyframes", long_baseline_keyframes, cfg::range(0, 1000));
    v("long_baseline_every", long_baseline_every, cfg::range(1, 1000));
    v("degeneracy_aware", degeneracy_aware);
    v("degeneracy_ratio", degeneracy_ratio, cfg::atLeast(1.0));
    v("degenerate_weight", degenerate_weight, cfg::range(0.0, 1.0));
    v("wheel_factor", wheel_factor);
    v("wheel_factor_only_degenerate", wheel_factor_only_degenerate);
    v("wheel_speed_sigma", wheel_speed_sigma, cfg::positive());
    v("wheel_lateral_sigma", wheel_lateral_sigma, cfg::positive());
    v("wheel_vertical_sigma", wheel_vertical_sigma, cfg::positive());
    v("wheel_window", wheel_window, cfg::positive());
    v("wheel_gate_speed", wheel_gate_speed, cfg::nonNegative());
    v("wheel_gate_max_duration", wheel_gate_max_duration, cfg::positive());
    v("zero_velocity_update", zero_velocity_update);
    v("zupt_max_speed", zupt_max_speed, cfg::positive());
    v("zupt_max_gyro_deviation", zupt_max_gyro_deviation, cfg::positive());
    v("zupt_max_accel_deviation", zupt_max_accel_deviation, cfg::positive());
    v("zupt_max_wheel_speed", zupt_max_wheel_speed, cfg::positive());
    v("zupt_max_wheel_yaw_rate", zupt_max_wheel_yaw_rate, cfg::positive());
    v("zupt_require_wheels", zupt_require_wheels);
    v("zupt_sigma_translation", zupt_sigma_translation, cfg::positive());
    v("zupt_sigma_rotation", zupt_sigma_rotation, cfg::positive());
  }
};

}  // namespace lion
