#pragma once
/// The paper's Table 1 metrics (docs/modules/eval.md, "Metrics"):
///  - t(m): RMSE of the position error, the estimate re-expressed so that its first
///    associated pose equals the ground truth's (T_est' = T_gt0 T_est0^-1 T_est), no
///    further alignment;
///  - t(%) = t(m) / path length of the ground truth * 100;
///  - R(rad): RMSE of ||Log(R_gt^T R_est')||;
///  - the final position error ||p_gt - p_est'|| at the last associated pose.
#include "lion/eval/association.h"
#include "lion/eval/error_stats.h"

namespace lion {

struct PaperMetrics {
  double t_m = 0.0;                  ///< [m]
  double t_percent = 0.0;            ///< [%]
  double R_rad = 0.0;                ///< [rad]
  double final_position_error = 0.0; ///< [m]
  double path_length = 0.0;          ///< ground truth over the associated time span [m]
  double duration = 0.0;             ///< associated time span [s]
  ErrorStats position_errors;        ///< [m]
  ErrorStats rotation_errors;        ///< [rad]
};

/// Ground-truth path length between t0 and t1 (pose samples inside, plus the ends
/// interpolated) [m]. `gt` must be sorted (sortedUnique()).
double pathLength(const Trajectory& gt, double t0, double t1);

/// The path length is that of `gt` over the span of the associated pairs. t(%) is 0
/// when the path length is 0.
PaperMetrics computePaperMetrics(const Association& association, const Trajectory& gt);

}  // namespace lion
