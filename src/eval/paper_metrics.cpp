#include "lion/eval/paper_metrics.h"

#include <algorithm>

namespace lion {
namespace {

Vec3 positionAt(const Trajectory& gt, double t) {
  auto it = std::lower_bound(gt.begin(), gt.end(), t, [](const StampedPose& p, double x) { return p.t < x; });
  if (it == gt.begin()) return gt.front().T.translation();
  if (it == gt.end()) return gt.back().T.translation();
  const auto prev = it - 1;
  const double a = (t - prev->t) / (it->t - prev->t);
  return (1.0 - a) * prev->T.translation() + a * it->T.translation();
}

}  // namespace

double pathLength(const Trajectory& gt, double t0, double t1) {
  if (gt.empty() || t1 <= t0) return 0.0;
  double length = 0.0;
  Vec3 prev = positionAt(gt, t0);
  for (const StampedPose& p : gt) {
    if (p.t <= t0 || p.t >= t1) continue;
    length += (p.T.translation() - prev).norm();
    prev = p.T.translation();
  }
  length += (positionAt(gt, t1) - prev).norm();
  return length;
}

PaperMetrics computePaperMetrics(const Association& association, const Trajectory& gt) {
  PaperMetrics m;
  const auto& pairs = association.pairs;
  if (pairs.empty()) return m;
  // Re-express the estimate so that its first pose equals the ground truth's.
  const Pose T_gt0_est0 = pairs.front().T_W_gt * pairs.front().T_W_est.inverse();
  std::vector<double> dp, dr;
  dp.reserve(pairs.size());
  dr.reserve(pairs.size());
  for (const AssociatedPose& p : pairs) {
    const Pose T_est = T_gt0_est0 * p.T_W_est;
    dp.push_back((p.T_W_gt.translation() - T_est.translation()).norm());
    dr.push_back(rotationAngleBetween(p.T_W_gt.linear(), T_est.linear()));
  }
  m.final_position_error = dp.back();
  m.position_errors = computeErrorStats(dp);
  m.rotation_errors = computeErrorStats(dr);
  m.t_m = m.position_errors.rmse;
  m.R_rad = m.rotation_errors.rmse;
  m.duration = pairs.back().t - pairs.front().t;
  m.path_length = pathLength(sortedUnique(gt), pairs.front().t, pairs.back().t);
  m.t_percent = m.path_length > 0.0 ? 100.0 * m.t_m / m.path_length : 0.0;
  return m;
}

}  // namespace lion
