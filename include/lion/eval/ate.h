#pragma once
/// Absolute trajectory error after SE(3) Umeyama alignment of the estimated positions to
/// the ground-truth positions (no scale), as `evo_ape tum gt est -a`.
#include "lion/eval/association.h"
#include "lion/eval/error_stats.h"

namespace lion {

struct AteResult {
  Pose T_gt_est = Pose::Identity();  ///< alignment applied to the estimate
  ErrorStats translation;            ///< ||p_gt - (T p_est)|| [m]
  ErrorStats rotation;               ///< ||Log(R_gt^T R R_est)|| [rad]
};

/// Needs at least 3 pairs (throws EvalError).
AteResult computeAte(const Association& association);

}  // namespace lion
