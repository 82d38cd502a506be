#pragma once
/// The supervisor (the paper's HeRO): which odometry sources, in which order of preference,
/// and the confidence tests that decide when to leave a source and when to come back.
#include <string>
#include <vector>

#include "lion/config/field.h"

namespace lion {

struct HeroConfig : cfg::Section {
  /// Odometry sources in order of preference (first = preferred). Known: lion, wio.
  std::vector<std::string> sources = {"lion", "wio"};
  /// A source must have been active this long before the supervisor switches *up* to a
  /// preferred source again (switches away from a failing source are immediate) [s].
  double min_hold = 1.0;
  /// A preferred source must pass every test for this long before it is taken back [s].
  double recover_hold = 2.0;
  /// Until the preferred source produces output, wait this long after the first output of
  /// any source before starting on a lower-priority one [s].
  double startup_wait = 5.0;
  /// Confidence tests. A source fails when its last output is older than output_timeout,
  /// when a required input (lion: lidar and IMU; wio: wheel and IMU) has not arrived for
  /// its timeout, when its health is ERROR, or (lion) when kappa(A_tt) is degenerate.
  double output_timeout = 0.1;  ///< [s]
  double imu_timeout = 0.1;     ///< [s]
  double lidar_timeout = 0.35;  ///< [s] (3.5 missed sweeps at 10 Hz)
  double wheel_timeout = 0.5;   ///< [s]
  /// (An IMU sample at imu.accel_saturation / imu.gyro_saturation fails every source
  /// until the next unsaturated sample.)
  /// A lidar scan with fewer valid points counts as a missing scan.
  int min_scan_points = 100;
  /// kappa(A_tt) hysteresis: LION turns degenerate above kappa_high and healthy again
  /// below kappa_low (the metric is observability.metric).
  double kappa_high = 10.0;
  double kappa_low = 7.0;
  /// A scan above kappa_high on which LION had a wheel factor (odometry.wheel_factor) does
  /// not make LION degenerate: the wheels observe the direction the scene does not. Nor
  /// does one whose wheel factor the slip gate skipped (odometry.wheel_gate_speed): LION
  /// coasts on the IMU for at most wheel_gate_max_duration, and WIO would run on the same
  /// slipping wheels.
  bool trust_wheel_aided_lion = true;
  /// How the output continues on a switch: "yaw_only" composes the new source's relative
  /// motion with a heading and position offset (both sources are gravity-aligned, so roll
  /// and pitch come from the new source); "full" composes with the full SE(3) offset.
  std::string continuity = "yaw_only";

  template <class V>
  void visit(V& v) {
    v("sources", sources, cfg::oneOf({"lion", "wio"}));
    v("min_hold", min_hold, cfg::nonNegative());
    v("recover_hold", recover_hold, cfg::nonNegative());
    v("startup_wait", startup_wait, cfg::nonNegative());
    v("output_timeout", output_timeout, cfg::positive());
    v("imu_timeout", imu_timeout, cfg::positive());
    v("lidar_timeout", lidar_timeout, cfg::positive());
    v("wheel_timeout", wheel_timeout, cfg::positive());
    v("min_scan_points", min_scan_points, cfg::range(0, 10000000));
    v("kappa_high", kappa_high, cfg::atLeast(1.0));
    v("kappa_low", kappa_low, cfg::atLeast(1.0));
    v("trust_wheel_aided_lion", trust_wheel_aided_lion);
    v("continuity", continuity, cfg::oneOf({"yaw_only", "full"}));
  }
  std::string validate() const {
    if (sources.empty()) return "at least one source is required";
    for (std::size_t i = 0; i < sources.size(); ++i)
      for (std::size_t j = i + 1; j < sources.size(); ++j)
        if (sources[i] == sources[j]) return "source '" + sources[i] + "' is listed twice";
    if (kappa_low > kappa_high) return "kappa_low must not exceed kappa_high (hysteresis)";
    return "";
  }
};

}  // namespace lion
