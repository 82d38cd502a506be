#include "lion/estimator/lidar_acceptance.h"

#include <algorithm>

#include "lion/lidar/degeneracy.h"

namespace lion {

LidarAcceptance::LidarAcceptance(const LidarAcceptanceConfig& o, const DegeneracyConfig& d)
    : min_inlier_ratio_(o.min_inlier_ratio),
      min_inliers_(o.min_inliers),
      max_deviation_translation_(o.max_guess_deviation_translation),
      max_deviation_rotation_(o.max_guess_deviation_rotation),
      degeneracy_aware_(d.enabled),
      degeneracy_ratio_(d.ratio),
      degenerate_weight_(d.weight) {}

bool LidarAcceptance::enoughInliers(const GicpResult& r, std::size_t source_size) const {
  const double ratio = static_cast<double>(r.num_inliers) / static_cast<double>(std::max<std::size_t>(1, source_size));
  return static_cast<int>(r.num_inliers) >= min_inliers_ && ratio >= min_inlier_ratio_;
}

LidarCheck LidarAcceptance::check(const GicpResult& r, const Pose& guess, std::size_t source_size) const {
  LidarCheck c;
  c.inliers = r.num_inliers;
  const Vec6 dev = boxMinus(guess, r.T_target_source);
  if (!enoughInliers(r, source_size)) {
    c.rejection = LidarRejection::kTooFewInliers;
    return c;
  }
  if (dev.tail<3>().norm() > max_deviation_translation_ || dev.head<3>().norm() > max_deviation_rotation_) {
    c.rejection = LidarRejection::kFarFromGuess;
    return c;
  }
  if (!r.H.allFinite()) {
    c.rejection = LidarRejection::kHessianNotFinite;
    return c;
  }
  LidarMeasurement m;
  m.T_Lprev_Lcurr = r.T_target_source;
  m.information = 0.5 * (r.H + r.H.transpose());
  if (degeneracy_aware_) {
    const DegeneracyResult dr = removeDegenerateInformation(m.information, degeneracy_ratio_, degenerate_weight_);
    if (!dr.degenerate_directions.empty()) {
      m.information = dr.information;
      c.degenerate_removed = true;
    }
  }
  c.measurement = m;
  return c;
}

}  // namespace lion
