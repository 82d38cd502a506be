#pragma once
/// Drift of an odometry against a position-only reference track (GNSS in local ENU), in
/// the horizontal plane. The estimate (dense) is interpolated at each reference time. The
/// two are put in one frame by a 2D rigid fit (yaw + x-y shift, alignRigid2D) over the
/// reference's first `align_distance` metres only, so the fit fixes the initial heading
/// and start point and leaves the drift after it untouched.
#include <cstddef>
#include <vector>

#include "lion/io/navsat.h"
#include "lion/io/tum.h"

namespace lion {

struct PositionTrackOptions {
  double align_distance = 30.0;     ///< reference path used for the 2D fit [m]
  double max_interpolation_gap = 0.5;  ///< estimate neighbours further apart are not interpolated [s]
  /// The reference path length counts a step only once the reference has moved this far
  /// from the last counted point [m], so GNSS jitter does not inflate the length.
  double path_min_step = 3.0;
};

struct PositionTrackResult {
  std::size_t pairs = 0;
  std::size_t align_pairs = 0;      ///< pairs used by the 2D fit
  double heading_correction = 0.0;  ///< yaw of the fit [rad]
  Pose T_ref_est = Pose::Identity();
  double path_length = 0.0;         ///< reference, horizontal [m]
  double duration = 0.0;            ///< [s]
  double rmse = 0.0;                ///< horizontal position error RMSE [m]
  double max_error = 0.0;           ///< [m]
  double final_error = 0.0;         ///< [m]
  double rmse_percent = 0.0;        ///< rmse / path_length * 100
  double final_percent = 0.0;       ///< final_error / path_length * 100
  std::vector<double> errors;       ///< per pair [m]
  std::vector<double> distance;     ///< reference path length at each pair [m]
  std::vector<double> t;            ///< reference stamp of each pair [s]
};

/// Throws EvalError when fewer than 2 pairs fall in the alignment distance or nothing overlaps.
PositionTrackResult comparePositionTrack(const std::vector<StampedPosition>& reference, const Trajectory& estimate,
                                         const PositionTrackOptions& options);

}  // namespace lion
