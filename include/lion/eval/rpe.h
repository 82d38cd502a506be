#pragma once
/// Relative pose error over a fixed distance, as `evo_rpe tum gt est --delta D
/// --delta_unit m` (pose relation: full SE(3) error, split into translation and angle).
/// Pair indices follow evo's filter_pairs_by_path (all_pairs = false): walking the
/// ground-truth path, an index is kept each time the distance travelled since the last
/// kept index (or since the start, for the first) reaches D; consecutive kept indices
/// form pairs.
/// Error of a pair (i, j): E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j), Q ground truth, P estimate.
#include "lion/eval/association.h"
#include "lion/eval/error_stats.h"

namespace lion {

struct RpeResult {
  double delta = 0.0;        ///< [m]
  ErrorStats translation;    ///< ||t(E)|| [m]
  ErrorStats rotation;       ///< ||Log(R(E))|| [rad]
};

/// count == 0 in the result when the path is shorter than delta.
RpeResult computeRpe(const Association& association, double delta);

}  // namespace lion
