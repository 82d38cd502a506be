#pragma once
/// Long-baseline lidar links (long_baseline.keyframes, beyond the paper): every
/// long_baseline.every-th keyframe is also aligned with the keyframe
/// long_baseline.keyframes before it, if that one is still in the smoother window; the
/// relative pose enters the smoother as a second lidar factor (LidarLink). Over the longer
/// baseline the extrinsic lever arm is better observed.
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

#include "lion/backend/fixed_lag_smoother.h"
#include "lion/config/lidar_factor_config.h"
#include "lion/estimator/lidar_acceptance.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/preprocessed_cloud.h"

namespace lion {

class LongBaselineLinks {
 public:
  /// Reads long_baseline.keyframes and long_baseline.every; warns when the link
  /// reaches back beyond smoother_window [s] at lidar_rate [Hz] (then no link is ever made).
  LongBaselineLinks(const LongBaselineConfig& long_baseline, double lidar_rate, double smoother_window);

  /// Keeps the cloud of the keyframe at t (the newest max(1, long_baseline.keyframes)).
  void add(double t, PreprocessedCloudPtr cloud);
  /// Forgets the clouds (the smoother window restarted).
  void clear() { clouds_.clear(); }
  std::size_t size() const { return clouds_.size(); }

  struct Result {
    std::optional<LidarLink> link;  ///< nullopt: not due, not available or rejected
    bool rejected = false;          ///< GICP was run and its result failed `acceptance`
  };
  /// The link for keyframe number `keyframe_number` (counting from 1) with cloud `cloud`:
  /// GICP against the cloud long_baseline.keyframes keyframes back, from the guess through
  /// that keyframe's smoothed pose in `smoother`, the previous keyframe's T_W_Bprev and
  /// T_Lprev_Lcurr (lidar frame through T_B_L).
  Result link(const PreprocessedCloud& cloud, const Pose& T_Lprev_Lcurr, std::size_t keyframe_number,
              const FixedLagSmoother& smoother, const Pose& T_W_Bprev, const Pose& T_B_L, const Gicp& gicp,
              const LidarAcceptance& acceptance) const;

 private:
  std::size_t keyframes_, every_;
  std::deque<std::pair<double, PreprocessedCloudPtr>> clouds_;  ///< (time, cloud), newest last
};

}  // namespace lion
