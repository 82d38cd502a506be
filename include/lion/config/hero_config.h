#pragma once
/// The supervisor (the paper's HeRO): which odometry sources, in which order of preference,
/// and the confidence tests that decide when to leave a source and when to come back.
#include <array>
#include <string>
#include <vector>

#include "lion/config/field.h"

namespace lion {

/// An odometry source the supervisor can run.
enum class HeroSource { kLion, kWio };
constexpr std::array<const char*, 2> enumNames(HeroSource) { return {"lion", "wio"}; }

/// How the output continues on a switch: kYawOnly composes the new source's relative motion
/// with a heading and position offset (both sources are gravity-aligned, so roll and pitch
/// come from the new source); kFull composes with the full SE(3) offset.
enum class HeroContinuity { kYawOnly, kFull };
constexpr std::array<const char*, 2> enumNames(HeroContinuity) { return {"yaw_only", "full"}; }

/// A source fails when its last output is older than output_timeout, when a required input
/// (lion: lidar and IMU; wio: wheel and IMU) has not arrived for its timeout, when its
/// health is ERROR, when an IMU sample is saturated (imu.accel_saturation,
/// imu.gyro_saturation; until the next unsaturated sample), or (lion) when kappa(A_tt) is
/// degenerate.
struct HeroConfig : cfg::Section {
  std::vector<HeroSource> sources = {HeroSource::kLion, HeroSource::kWio};
  double min_hold = 1.0;
  double recover_hold = 2.0;
  double startup_wait = 5.0;
  double output_timeout = 0.1;
  double imu_timeout = 0.1;
  double lidar_timeout = 0.35;
  double wheel_timeout = 0.5;
  int min_scan_points = 100;
  double kappa_high = 10.0;
  double kappa_low = 7.0;
  bool trust_wheel_aided_lion = true;
  HeroContinuity continuity = HeroContinuity::kYawOnly;

  template <class V>
  void visit(V& v) {
    v("sources", sources, cfg::any(), "odometry sources in order of preference (first: preferred)");
    v("min_hold", min_hold, cfg::nonNegative(),
      "a source must have been active this long before a switch up to a preferred one (switches away are immediate) [s]");
    v("recover_hold", recover_hold, cfg::nonNegative(), "a preferred source must pass every test this long to be taken back [s]");
    v("startup_wait", startup_wait, cfg::nonNegative(),
      "wait this long after the first output of any source for the preferred one before starting on another [s]");
    v("output_timeout", output_timeout, cfg::positive(), "a source whose last output is older fails [s]");
    v("imu_timeout", imu_timeout, cfg::positive(), "a source without IMU data for this long fails [s]");
    v("lidar_timeout", lidar_timeout, cfg::positive(), "lion without a lidar scan for this long fails [s]");
    v("wheel_timeout", wheel_timeout, cfg::positive(), "wio without wheel data for this long fails [s]");
    v("min_scan_points", min_scan_points, cfg::range(0, 10000000), "a lidar scan with fewer valid points counts as missing");
    v("kappa_high", kappa_high, cfg::atLeast(1.0), "lion turns degenerate above this kappa (metric: observability.metric)");
    v("kappa_low", kappa_low, cfg::atLeast(1.0), "a degenerate lion turns healthy again below this kappa");
    v("trust_wheel_aided_lion", trust_wheel_aided_lion, cfg::any(),
      "a scan above kappa_high with a wheel factor, or whose wheel factor the slip gate skipped, does not make lion degenerate");
    v("continuity", continuity, cfg::any(), "how the output continues on a switch: yaw_only or the full SE(3) offset");
  }
  std::string validate() const {
    if (sources.empty()) return "at least one source is required";
    for (std::size_t i = 0; i < sources.size(); ++i)
      for (std::size_t j = i + 1; j < sources.size(); ++j)
        if (sources[i] == sources[j]) return "source '" + cfg::enumName(sources[i]) + "' is listed twice";
    if (kappa_low > kappa_high) return "kappa_low must not exceed kappa_high (hysteresis)";
    return "";
  }
};

}  // namespace lion
