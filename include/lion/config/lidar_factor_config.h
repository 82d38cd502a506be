#pragma once
/// Sections of the LION estimator's lidar factor: when a GICP result becomes a lidar factor
/// (lidar_acceptance), how its information is reduced along degenerate directions
/// (degeneracy), and the optional long-baseline links (long_baseline).
#include <string>

#include "lion/config/field.h"

namespace lion {

/// A GICP result is rejected (the keyframe gets no lidar factor: IMU only) when too few
/// source points found a correspondence or when it moved too far from the IMU guess.
struct LidarAcceptanceConfig : cfg::Section {
  double min_inlier_ratio = 0.3;
  int min_inliers = 50;
  double max_guess_deviation_translation = 0.5;
  double max_guess_deviation_rotation = 0.2;
  int max_consecutive_failures = 20;

  template <class V>
  void visit(V& v) {
    v("min_inlier_ratio", min_inlier_ratio, cfg::range(0.0, 1.0), "fewest inliers, as a fraction of the source points");
    v("min_inliers", min_inliers, cfg::range(6, 1000000), "fewest inliers");
    v("max_guess_deviation_translation", max_guess_deviation_translation, cfg::positive(),
      "largest translation from the IMU guess [m]");
    v("max_guess_deviation_rotation", max_guess_deviation_rotation, cfg::positive(), "largest rotation from the IMU guess [rad]");
    v("max_consecutive_failures", max_consecutive_failures, cfg::range(1, 100000),
      "after this many rejected scans in a row the health turns ERROR (IMU-only output)");
  }
};

/// How each scan is registered beyond one GICP call (lion/estimator/robust_registration.h):
/// the correspondence threshold adapts to how far the guesses have been off (KISS-ICP's
/// adaptive threshold: 3 sigma of the recent model deviations, the rotation part as the
/// arc at `adaptive_range`), never below gicp.max_correspondence_distance; a result that
/// fails its checks is retried (coarse-to-fine from the guess with a wider threshold, then
/// from the alternative guesses: no motion, and without IMU the previous motion) and the
/// best retry that passes is kept.
struct RegistrationConfig : cfg::Section {
  bool adaptive_threshold = true;
  double adaptive_max_distance = 4.0;
  double adaptive_range = 30.0;
  bool retry = true;
  double retry_threshold_factor = 3.0;

  template <class V>
  void visit(V& v) {
    v("adaptive_threshold", adaptive_threshold, cfg::any(),
      "widen the GICP threshold to 3 sigma of the recent guess errors (floor: gicp.max_correspondence_distance)");
    v("adaptive_max_distance", adaptive_max_distance, cfg::positive(), "the adaptive threshold's ceiling [m]");
    v("adaptive_range", adaptive_range, cfg::positive(),
      "range at which a rotation error of the guess counts as a displacement (arc length) [m]");
    v("retry", retry, cfg::any(), "retry a GICP result that fails its checks before giving the scan up");
    v("retry_threshold_factor", retry_threshold_factor, cfg::range(1.0, 20.0),
      "the coarse retry's threshold, as a multiple of the current one");
  }
};

/// Degeneracy-aware lidar factor (lion/lidar/degeneracy.h): translation directions of the
/// GICP information (rotation eliminated) with lambda_max / lambda above `ratio` keep only
/// `weight` of their information, so the factor constrains only what the scene observes.
struct DegeneracyConfig : cfg::Section {
  bool enabled = false;
  double ratio = 10.0;
  double weight = 0.0;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, cfg::any(), "reduce the lidar information along degenerate translation directions");
    v("ratio", ratio, cfg::atLeast(1.0), "a direction with lambda_max / lambda above this is degenerate");
    v("weight", weight, cfg::range(0.0, 1.0), "fraction of the information a degenerate direction keeps (0: removed)");
  }
};

/// Long-baseline lidar factor: every `every`-th keyframe is also aligned with the keyframe
/// `keyframes` before it (if that one is still in the smoother window), and the relative
/// pose enters the smoother as a second lidar factor. Over the longer baseline the robot
/// turns and tilts more, which observes the extrinsic lever arm better (with
/// extrinsics.estimate_online); it costs a second GICP per linked keyframe.
struct LongBaselineConfig : cfg::Section {
  int keyframes = 0;
  int every = 1;

  template <class V>
  void visit(V& v) {
    v("keyframes", keyframes, cfg::range(0, 1000),
      "link to the keyframe this many keyframes back (0 or 1: off); must span less than smoother.window");
    v("every", every, cfg::range(1, 1000), "add a link on every this-many-th keyframe");
  }
};

}  // namespace lion
