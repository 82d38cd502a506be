#include "lion/eval/rpe.h"

namespace lion {

RpeResult computeRpe(const Association& association, double delta) {
  RpeResult r;
  r.delta = delta;
  const auto& pairs = association.pairs;
  if (pairs.empty()) return r;
  std::vector<std::size_t> ids;  // as evo: the first index is where the path first reaches delta
  double travelled = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (i > 0) travelled += (pairs[i].T_W_gt.translation() - pairs[i - 1].T_W_gt.translation()).norm();
    if (travelled >= delta) {
      ids.push_back(i);
      travelled = 0.0;
    }
  }
  std::vector<double> et, er;
  for (std::size_t k = 1; k < ids.size(); ++k) {
    const AssociatedPose& a = pairs[ids[k - 1]];
    const AssociatedPose& b = pairs[ids[k]];
    const Pose E = (a.T_W_gt.inverse() * b.T_W_gt).inverse() * (a.T_W_est.inverse() * b.T_W_est);
    et.push_back(E.translation().norm());
    er.push_back(logSO3(E.linear()).norm());
  }
  r.translation = computeErrorStats(et);
  r.rotation = computeErrorStats(er);
  return r;
}

}  // namespace lion
