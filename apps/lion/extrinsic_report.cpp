#include "extrinsic_report.h"

#include <cmath>
#include <cstdio>

#include "lion/core/so3.h"
#include "lion/io/static_tf.h"

namespace lion::cli {

void printExtrinsicReport(const EstimatorSummary& s, const ExtrinsicsConfig& config, const ExtrinsicVerdict& verdict) {
  constexpr double kDeg = 180.0 / M_PI;
  const Vec3 t = s.T_B_L.translation();
  const Vec6& sg = s.T_B_L_sigma;
  // Per axis: the translation itself; the rotation as the angle from the configured rotation
  // (R = R_configured Exp(phi), the smoother's tangent).
  const Pose configured = config.T_B_L.toPose();
  const Vec3 phi = logSO3(configured.linear().transpose() * s.T_B_L.linear());
  const ExtrinsicsConfig& c = config;
  std::printf("  extrinsic axes (observed: sigma < %.2f x prior and < %.3f m / %.2f deg):\n",
              ExtrinsicVerdictRule{}.max_prior_ratio, ExtrinsicVerdictRule{}.max_sigma_translation,
              ExtrinsicVerdictRule{}.max_sigma_rotation * kDeg);
  for (int i = 0; i < 6; ++i) {
    const char* name = extrinsicAxisNames()[static_cast<std::size_t>(i)];
    if (i < 3) {
      std::printf("    %s %+8.3f deg from the configured  +- %.3f deg (prior %.2f deg)  %s\n", name, phi(i) * kDeg,
                  sg(i) * kDeg, c.prior_sigma_rotation * kDeg, verdict.word(i));
    } else {
      std::printf("    %s %+8.4f m  +- %.4f m (prior %.3f m)  %s\n", name, t(i - 3), sg(i), c.prior_sigma_translation,
                  verdict.word(i));
    }
  }
  std::printf("  calibrated T_B_L (observed axes from the estimate, the others as configured): %s\n",
              describeExtrinsic(verdict.calibrated).c_str());
}

}  // namespace lion::cli
