#include "lion/eval/evaluate.h"

#include <string>

#include "lion/eval/eval_error.h"

namespace lion {

EvalResult evaluate(const Trajectory& gt, const Trajectory& est, const EvalConfig& config) {
  const Association association = associate(gt, est, config);
  if (association.pairs.size() < 3) {
    throw EvalError("only " + std::to_string(association.pairs.size()) +
                    " estimate poses could be associated with the ground truth (at least 3 needed)");
  }
  EvalResult r;
  r.gt_poses = gt.size();
  r.est_poses = est.size();
  r.pairs = association.pairs.size();
  r.interpolated = association.interpolated;
  r.unmatched = association.unmatched;
  r.paper = computePaperMetrics(association, gt);
  r.ate = computeAte(association);
  r.rpe = computeRpe(association, config.rpe_delta);
  r.kitti = computeKittiDrift(association, config.kitti_lengths, config.kitti_step);
  return r;
}

}  // namespace lion
