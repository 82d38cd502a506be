#pragma once
/// Association of an estimated trajectory to the ground truth by timestamp.
///
/// For every estimate pose at time t (inside the ground truth's time span):
///  - when the ground-truth neighbours t0 <= t <= t1 are at most max_interpolation_gap
///    apart (and interpolation is on), the ground truth is interpolated at t (slerp for
///    rotation, linear for translation: interpolatePose);
///  - otherwise the nearest ground-truth pose is used if |t - t_gt| <= max_time_difference;
///  - otherwise the estimate pose is left out (counted in `unmatched`).
/// Both inputs are sorted by time first; repeated stamps keep their first pose.
#include <cstddef>
#include <vector>

#include "lion/eval/eval_config.h"
#include "lion/io/tum.h"

namespace lion {

struct AssociatedPose {
  double t = 0.0;          ///< estimate stamp [s]
  Pose T_W_gt;             ///< ground-truth pose at t (interpolated or nearest)
  Pose T_W_est;            ///< estimated pose at t
};

struct Association {
  std::vector<AssociatedPose> pairs;   ///< time-ordered
  std::size_t interpolated = 0;        ///< pairs whose ground truth was interpolated
  std::size_t unmatched = 0;           ///< estimate poses without ground truth
};

/// Throws EvalError when a trajectory is empty, the two do not overlap in time, or no
/// estimate pose could be associated (the message gives both time spans).
Association associate(const Trajectory& gt, const Trajectory& est, const EvalConfig& config);

/// Sorted by time, repeated stamps removed (first kept).
Trajectory sortedUnique(const Trajectory& trajectory);

}  // namespace lion
