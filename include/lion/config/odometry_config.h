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

  template <class V>
  void visit(V& v) {
    v("min_inlier_ratio", min_inlier_ratio, cfg::range(0.0, 1.0));
    v("min_inliers", min_inliers, cfg::range(6, 1000000));
    v("max_guess_deviation_translation", max_guess_deviation_translation, cfg::positive());
    v("max_guess_deviation_rotation", max_guess_deviation_rotation, cfg::positive());
    v("max_consecutive_lidar_failures", max_consecutive_lidar_failures, cfg::range(1, 100000));
    v("max_speed", max_speed, cfg::positive());
  }
};

}  // namespace lion
