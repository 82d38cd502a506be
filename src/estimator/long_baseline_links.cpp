#include "lion/core/log_time.h"
#include "lion/estimator/long_baseline_links.h"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace lion {

LongBaselineLinks::LongBaselineLinks(const LongBaselineConfig& o, double lidar_rate, double smoother_window)
    : keyframes_(static_cast<std::size_t>(o.keyframes)),
      every_(static_cast<std::size_t>(o.every)) {
  const int n = o.keyframes;
  // The older keyframe must still be in the window when the new one arrives, i.e. n - 1
  // keyframes before the previous one.
  if (n > 1 && static_cast<double>(n - 1) / lidar_rate >= smoother_window) {
    spdlog::warn("long_baseline.keyframes {} at {} Hz reaches {:.2f} s back, beyond smoother.window {:.2f} s: "
                 "no long-baseline factor will be added",
                 n, lidar_rate, static_cast<double>(n) / lidar_rate, smoother_window);
  }
}

void LongBaselineLinks::add(double t, PreprocessedCloudPtr cloud) {
  clouds_.emplace_back(t, std::move(cloud));
  const std::size_t keep = std::max<std::size_t>(1, keyframes_);
  while (clouds_.size() > keep) clouds_.pop_front();
}

LongBaselineLinks::Result LongBaselineLinks::link(const PreprocessedCloud& cloud, const Pose& T_Lprev_Lcurr,
                                                  std::size_t keyframe_number, const FixedLagSmoother& smoother,
                                                  const Pose& T_W_Bprev, const Pose& T_B_L, const Gicp& gicp,
                                                  const LidarAcceptance& acceptance) const {
  Result res;
  const std::size_t n = keyframes_;
  if (n < 2 || clouds_.size() < n || cloud.empty()) return res;
  if (keyframe_number % every_ != 0) return res;
  const auto& [t_from, target] = clouds_[clouds_.size() - n];
  // The older keyframe's smoothed pose (it must still be in the window).
  std::optional<Pose> T_W_Bfrom;
  for (const KeyframeEstimate& k : smoother.keyframes()) {
    if (k.state.t == t_from) T_W_Bfrom = k.state.T_W_B;
  }
  if (!T_W_Bfrom) return res;
  const Pose guess = (*T_W_Bfrom * T_B_L).inverse() * (T_W_Bprev * T_B_L) * T_Lprev_Lcurr;
  const GicpResult r = gicp.align(*target, cloud, guess);
  const LidarCheck c = acceptance.check(r, guess, cloud.size());
  if (!c.measurement) {
    spdlog::debug("long-baseline lidar factor from {} rejected: {}", sinceStartAndStamp(t_from), c.describe());
    res.rejected = true;
    return res;
  }
  res.link = LidarLink{t_from, *c.measurement};
  return res;
}

}  // namespace lion
