#pragma once
/// Options of trajectory evaluation (`lion eval`): association by timestamp, RPE distance,
/// KITTI-style drift segments.
#include <string>
#include <vector>

#include "lion/config/field.h"

namespace lion {

struct EvalConfig : cfg::Section {
  /// An estimate pose is paired with the ground-truth pose nearest in time when they are at
  /// most this far apart [s] (evo's --t_max_diff).
  double max_time_difference = 0.01;
  /// Interpolate the ground truth at the estimate's stamp (slerp + linear) when the two
  /// ground-truth neighbours are at most this far apart [s]; otherwise nearest only.
  bool interpolate = true;
  double max_interpolation_gap = 0.25;
  /// RPE: pose pairs along the ground-truth path this far apart [m] (evo rpe --delta_unit m).
  double rpe_delta = 10.0;
  /// KITTI drift: segment lengths along the ground-truth path [m] (devkit: 100..800).
  std::vector<double> kitti_lengths{100.0, 200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0};
  /// KITTI drift: a segment starts every this much time [s] (devkit: every 10 frames = 1 s at 10 Hz).
  double kitti_step = 1.0;

  template <class V>
  void visit(V& v) {
    v("max_time_difference", max_time_difference, cfg::positive());
    v("interpolate", interpolate);
    v("max_interpolation_gap", max_interpolation_gap, cfg::positive());
    v("rpe_delta", rpe_delta, cfg::positive());
    v("kitti_lengths", kitti_lengths);
    v("kitti_step", kitti_step, cfg::positive());
  }
  std::string validate() const {
    for (double l : kitti_lengths) {
      if (!(l > 0.0)) return "kitti_lengths must be positive";
    }
    return "";
  }
};

}  // namespace lion
