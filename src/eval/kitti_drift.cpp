#include "lion/eval/kitti_drift.h"

#include <cmath>

namespace lion {

KittiDrift computeKittiDrift(const Association& association, const std::vector<double>& lengths, double step) {
  KittiDrift out;
  const auto& pairs = association.pairs;
  if (pairs.size() < 2) return out;
  // Distance along the ground-truth path at every pair (devkit: trajectoryDistances).
  std::vector<double> dist(pairs.size(), 0.0);
  for (std::size_t i = 1; i < pairs.size(); ++i) {
    dist[i] = dist[i - 1] + (pairs[i].T_W_gt.translation() - pairs[i - 1].T_W_gt.translation()).norm();
  }
  // Segment starts every `step` seconds (devkit: every 10 frames).
  std::vector<std::size_t> starts;
  double next_t = pairs.front().t;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i].t >= next_t) {
      starts.push_back(i);
      next_t = pairs[i].t + step;
    }
  }
  double sum_t = 0.0, sum_r = 0.0;
  for (double len : lengths) {
    KittiLengthDrift d;
    d.length = len;
    double lt = 0.0, lr = 0.0;
    std::size_t last = 0;
    for (std::size_t first : starts) {
      // First pose further than len along the path (devkit: lastFrameFromSegmentLength).
      if (last < first) last = first;
      while (last < pairs.size() && dist[last] <= dist[first] + len) ++last;
      if (last >= pairs.size()) break;  // later starts cannot reach either
      const AssociatedPose& a = pairs[first];
      const AssociatedPose& b = pairs[last];
      const Pose E = (a.T_W_est.inverse() * b.T_W_est).inverse() * (a.T_W_gt.inverse() * b.T_W_gt);
      lt += E.translation().norm() / len;
      lr += logSO3(E.linear()).norm() / len;
      ++d.segments;
    }
    if (d.segments == 0) continue;
    d.t_percent = 100.0 * lt / static_cast<double>(d.segments);
    d.r_deg_per_m = (180.0 / M_PI) * lr / static_cast<double>(d.segments);
    out.per_length.push_back(d);
    out.segments += d.segments;
    sum_t += lt;
    sum_r += lr;
  }
  if (out.segments == 0) return out;
  out.valid = true;
  out.t_percent = 100.0 * sum_t / static_cast<double>(out.segments);
  out.r_deg_per_m = (180.0 / M_PI) * sum_r / static_cast<double>(out.segments);
  return out;
}

}  // namespace lion
