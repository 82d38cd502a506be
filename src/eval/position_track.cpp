#include "lion/eval/position_track.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lion/eval/alignment.h"
#include "lion/eval/association.h"
#include "lion/eval/eval_error.h"

namespace lion {

PositionTrackResult comparePositionTrack(const std::vector<StampedPosition>& reference, const Trajectory& estimate,
                                         const PositionTrackOptions& options) {
  if (reference.empty()) throw EvalError("the reference track is empty");
  if (estimate.empty()) throw EvalError("the estimated trajectory is empty");
  const Trajectory est = sortedUnique(estimate);
  std::vector<Vec3> ref_p, est_p;
  std::vector<double> times;
  std::size_t k = 0;
  for (const StampedPosition& r : reference) {
    while (k < est.size() && est[k].t < r.t) ++k;
    if (k == est.size()) break;
    Vec3 p;
    if (est[k].t == r.t) {
      p = est[k].T.translation();
    } else if (k > 0 && est[k].t - est[k - 1].t <= options.max_interpolation_gap) {
      const double a = (r.t - est[k - 1].t) / (est[k].t - est[k - 1].t);
      p = (1.0 - a) * est[k - 1].T.translation() + a * est[k].T.translation();
    } else {
      continue;
    }
    ref_p.push_back(r.p);
    est_p.push_back(p);
    times.push_back(r.t);
  }
  if (ref_p.size() < 2) throw EvalError("the reference track and the estimate do not overlap in time");

  PositionTrackResult out;
  out.pairs = ref_p.size();
  out.duration = times.back() - times.front();
  out.t = times;
  // Reference path length (horizontal), counting steps of at least path_min_step.
  out.distance.resize(ref_p.size());
  Eigen::Vector2d last = ref_p.front().head<2>();
  double travelled = 0.0;
  for (std::size_t i = 0; i < ref_p.size(); ++i) {
    const double step = (ref_p[i].head<2>() - last).norm();
    if (step >= options.path_min_step) {
      travelled += step;
      last = ref_p[i].head<2>();
    }
    out.distance[i] = travelled;
  }
  out.path_length = travelled + (ref_p.back().head<2>() - last).norm();

  std::vector<Vec3> src, dst;
  for (std::size_t i = 0; i < ref_p.size() && out.distance[i] <= options.align_distance; ++i) {
    src.push_back(est_p[i]);
    dst.push_back(ref_p[i]);
  }
  if (src.size() < 2) throw EvalError("fewer than 2 reference positions within the alignment distance");
  out.align_pairs = src.size();
  out.T_ref_est = alignRigid2D(src, dst);
  out.heading_correction = logSO3(out.T_ref_est.linear()).z();

  double sum2 = 0.0;
  for (std::size_t i = 0; i < ref_p.size(); ++i) {
    const double e = ((out.T_ref_est * est_p[i]).head<2>() - ref_p[i].head<2>()).norm();
    out.errors.push_back(e);
    sum2 += e * e;
    out.max_error = std::max(out.max_error, e);
  }
  out.rmse = std::sqrt(sum2 / static_cast<double>(out.errors.size()));
  out.final_error = out.errors.back();
  if (out.path_length > 0.0) {
    out.rmse_percent = 100.0 * out.rmse / out.path_length;
    out.final_percent = 100.0 * out.final_error / out.path_length;
  }
  return out;
}

}  // namespace lion
