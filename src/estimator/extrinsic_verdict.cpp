#include "lion/estimator/extrinsic_verdict.h"

#include <cmath>

#include "lion/core/so3.h"

namespace lion {

const std::array<const char*, 6>& extrinsicAxisNames() {
  static const std::array<const char*, 6> names{"rx", "ry", "rz", "tx", "ty", "tz"};
  return names;
}

bool ExtrinsicVerdict::anyObserved() const {
  for (bool o : observed)
    if (o) return true;
  return false;
}

bool ExtrinsicVerdict::allObserved() const {
  for (bool o : observed)
    if (!o) return false;
  return true;
}

const char* ExtrinsicVerdict::word(int axis) const { return observed.at(static_cast<std::size_t>(axis)) ? "observed" : "not observed"; }

ExtrinsicVerdict judgeExtrinsic(const Pose& configured, const Pose& estimate, const Vec6& sigma,
                                const ExtrinsicsConfig& config, const ExtrinsicVerdictRule& rule, bool force) {
  ExtrinsicVerdict v;
  for (int i = 0; i < 6; ++i) {
    const bool rotation = i < 3;
    const double prior = rotation ? config.prior_sigma_rotation : config.prior_sigma_translation;
    const double bound = rotation ? rule.max_sigma_rotation : rule.max_sigma_translation;
    const double s = sigma(i);
    v.observed[static_cast<std::size_t>(i)] = std::isfinite(s) && s < rule.max_prior_ratio * prior && s < bound;
  }
  const auto take = [&](int i) { return force || v.observed[static_cast<std::size_t>(i)]; };
  // The smoother's extrinsic block: R = R_prior Exp(phi), t = t_prior + rho.
  const Mat3 R0 = configured.linear();
  const Vec3 phi = logSO3(R0.transpose() * estimate.linear());
  const Vec3 rho = estimate.translation() - configured.translation();
  Vec3 phi_kept = Vec3::Zero(), rho_kept = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    if (take(i)) phi_kept(i) = phi(i);
    if (take(3 + i)) rho_kept(i) = rho(i);
  }
  v.calibrated = Pose::Identity();
  v.calibrated.linear() = orthonormalize(R0 * expSO3(phi_kept));
  v.calibrated.translation() = configured.translation() + rho_kept;
  return v;
}

void configureCalibrationRun(LionConfig& config) {
  config.extrinsics.estimate_online = true;
  config.extrinsics.estimate_time_offset = true;
  config.extrinsics.apply_time_offset = false;
  config.frontend.registration = FrontendRegistration::kScanToScan;
  if (config.long_baseline.keyframes <= 1) config.long_baseline.keyframes = 10;
}

}  // namespace lion
