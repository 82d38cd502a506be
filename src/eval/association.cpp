#include "lion/eval/association.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lion/eval/eval_error.h"

namespace lion {
namespace {

std::string span(const Trajectory& tr) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "[%.3f, %.3f] s", tr.front().t, tr.back().t);
  return buf;
}

}  // namespace

Trajectory sortedUnique(const Trajectory& trajectory) {
  Trajectory out = trajectory;
  std::stable_sort(out.begin(), out.end(), [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
  out.erase(std::unique(out.begin(), out.end(), [](const StampedPose& a, const StampedPose& b) { return a.t == b.t; }),
            out.end());
  return out;
}

Association associate(const Trajectory& gt_in, const Trajectory& est_in, const EvalConfig& config) {
  if (gt_in.empty()) throw EvalError("the ground-truth trajectory is empty");
  if (est_in.empty()) throw EvalError("the estimated trajectory is empty");
  const Trajectory gt = sortedUnique(gt_in);
  const Trajectory est = sortedUnique(est_in);
  const double tol = config.max_time_difference;
  if (est.back().t < gt.front().t - tol || est.front().t > gt.back().t + tol) {
    throw EvalError("the trajectories do not overlap in time: ground truth " + span(gt) + ", estimate " + span(est));
  }

  Association out;
  out.pairs.reserve(est.size());
  std::size_t k = 0;  // first ground-truth index with gt[k].t >= t (advances monotonically)
  for (const StampedPose& e : est) {
    while (k < gt.size() && gt[k].t < e.t) ++k;
    // Exact hit or interpolation between gt[k-1] and gt[k].
    if (k < gt.size() && gt[k].t == e.t) {
      out.pairs.push_back({e.t, gt[k].T, e.T});
      continue;
    }
    if (config.interpolate && k > 0 && k < gt.size() && gt[k].t - gt[k - 1].t <= config.max_interpolation_gap) {
      const double alpha = (e.t - gt[k - 1].t) / (gt[k].t - gt[k - 1].t);
      out.pairs.push_back({e.t, interpolatePose(gt[k - 1].T, gt[k].T, alpha), e.T});
      ++out.interpolated;
      continue;
    }
    // Nearest neighbour within the tolerance.
    std::size_t best = gt.size();
    double best_dt = tol;
    if (k < gt.size() && gt[k].t - e.t <= best_dt) {
      best = k;
      best_dt = gt[k].t - e.t;
    }
    if (k > 0 && e.t - gt[k - 1].t <= best_dt) best = k - 1;
    if (best == gt.size()) {
      ++out.unmatched;
      continue;
    }
    out.pairs.push_back({e.t, gt[best].T, e.T});
  }
  if (out.pairs.empty()) {
    throw EvalError("no estimate pose could be associated with the ground truth within " + std::to_string(tol) +
                    " s: ground truth " + span(gt) + ", estimate " + span(est));
  }
  return out;
}

}  // namespace lion
