#pragma once
/// KITTI odometry devkit drift (evaluate_odometry.cpp, calcSequenceErrors): for segments
/// starting every `step` seconds and every length L in `lengths` along the ground-truth
/// path, the first pose at least L further is the segment's end; the error of a segment is
/// E = (P_first^-1 P_last)^-1 (Q_first^-1 Q_last); t_err = ||t(E)|| / L, r_err = angle(E) / L.
/// Reported: the mean over all segments of t_err in percent and of r_err in deg/m.
#include <cstddef>
#include <vector>

#include "lion/eval/association.h"

namespace lion {

struct KittiLengthDrift {
  double length = 0.0;          ///< [m]
  std::size_t segments = 0;
  double t_percent = 0.0;       ///< [%]
  double r_deg_per_m = 0.0;     ///< [deg/m]
};

struct KittiDrift {
  bool valid = false;           ///< false when the run is shorter than the shortest length
  std::size_t segments = 0;
  double t_percent = 0.0;       ///< mean translational drift [%]
  double r_deg_per_m = 0.0;     ///< mean rotational drift [deg/m]
  std::vector<KittiLengthDrift> per_length;  ///< lengths with at least one segment
};

KittiDrift computeKittiDrift(const Association& association, const std::vector<double>& lengths, double step);

}  // namespace lion
