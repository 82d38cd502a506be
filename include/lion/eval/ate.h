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
  /// The ground-truth positions' spread across their main direction relative to along it
  /// (sqrt of the middle over the largest eigenvalue of their scatter) [-].
  double path_spread_ratio = 0.0;
  /// False when that ratio is below kAteMinSpreadRatio: the path is nearly a straight
  /// line, so the alignment's rotation about it is not determined by the positions and
  /// `rotation` (and the aligned estimate) mean little. The translation is still valid.
  bool rotation_determined = true;
};

constexpr double kAteMinSpreadRatio = 0.01;

/// Needs at least 3 pairs (throws EvalError).
AteResult computeAte(const Association& association);

}  // namespace lion
