#include "lion/estimator/robust_registration.h"

#include <algorithm>
#include <cmath>

namespace lion {

RobustRegistration::RobustRegistration(const RegistrationConfig& config, double min_distance)
    : config_(config), min_distance_(min_distance) {}

double RobustRegistration::modelDeviation(const Pose& guess, const Pose& result) const {
  const Vec6 d = boxMinus(guess, result);  // [phi; rho] of guess^-1 * result
  return d.tail<3>().norm() + 2.0 * config_.adaptive_range * std::sin(std::min(d.head<3>().norm(), M_PI) / 2.0);
}

void RobustRegistration::addDeviation(const Pose& guess, const Pose& result) {
  const double e = modelDeviation(guess, result);
  if (!std::isfinite(e)) return;
  sum_e2_ += e * e;
  ++n_;
}

double RobustRegistration::threshold() const {
  if (!config_.adaptive_threshold || n_ == 0) return min_distance_;
  const double sigma = std::sqrt(sum_e2_ / static_cast<double>(n_));
  return std::clamp(3.0 * sigma, min_distance_, std::max(min_distance_, config_.adaptive_max_distance));
}

GicpResult RobustRegistration::coarseToFine(Gicp& gicp, const Pose& from, double d, const AlignFn& align_fn,
                                            int& attempts) const {
  gicp.setMaxCorrespondenceDistance(d * config_.retry_threshold_factor);
  const GicpResult coarse = align_fn(from);
  gicp.setMaxCorrespondenceDistance(d);
  attempts += 2;
  return align_fn(coarse.T_target_source);
}

RegistrationResult RobustRegistration::align(Gicp& gicp, const Pose& guess, const std::vector<Pose>& alternatives,
                                             const AlignFn& align_fn, const CheckFn& check_fn) {
  RegistrationResult out;
  const double d = threshold();
  out.threshold = d;
  gicp.setMaxCorrespondenceDistance(d);
  out.gicp = align_fn(guess);
  out.attempts = 1;
  out.check = check_fn(out.gicp);
  if (out.check.measurement) {
    out.outcome = RegistrationOutcome::kFirstTry;
  } else if (config_.retry) {
    std::vector<Pose> starts{guess};
    starts.insert(starts.end(), alternatives.begin(), alternatives.end());
    for (const Pose& from : starts) {
      const GicpResult r = coarseToFine(gicp, from, d, align_fn, out.attempts);
      LidarCheck c = check_fn(r);
      if (!c.measurement) continue;
      out.gicp = r;
      out.check = std::move(c);
      out.outcome = RegistrationOutcome::kRecovered;
      break;
    }
  }
  gicp.setMaxCorrespondenceDistance(d);
  if (out.check.measurement) addDeviation(guess, out.gicp.T_target_source);
  return out;
}

}  // namespace lion
