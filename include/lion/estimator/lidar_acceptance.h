#pragma once
/// When a GICP result becomes a lidar measurement for LION's smoother: enough inliers
/// (lidar_acceptance.min_inliers, min_inlier_ratio), close to the guess it started from
/// (lidar_acceptance.max_guess_deviation_*), a finite Hessian; the information is the symmetrized
/// GICP Hessian, degeneracy-aware if configured (degeneracy.enabled,
/// lion/lidar/degeneracy.h). The smoother applies smoother.lidar_covariance_scale.
#include <cstddef>
#include <optional>

#include "lion/backend/lidar_factor.h"
#include "lion/config/lidar_factor_config.h"
#include "lion/estimator/outputs.h"
#include "lion/lidar/gicp.h"

namespace lion {

/// The outcome of LidarAcceptance::check.
struct LidarCheck {
  std::optional<LidarMeasurement> measurement;       ///< nullopt: rejected
  LidarRejection rejection = LidarRejection::kNone;  ///< why rejected
  std::size_t inliers = 0;                           ///< GICP inliers
  bool degenerate_removed = false;                   ///< degenerate directions were down-weighted
  /// The rejection as text ("too few GICP inliers (12)"); "" when accepted.
  std::string describe() const { return measurement ? std::string() : lion::describe(rejection, inliers); }
};

class LidarAcceptance {
 public:
  /// Reads lidar_acceptance.min_inlier_ratio, min_inliers, max_guess_deviation_*, degeneracy_*.
  LidarAcceptance(const LidarAcceptanceConfig& acceptance, const DegeneracyConfig& degeneracy);
  /// Checks r (aligned from `guess`, `source_size` source points) in the order inliers,
  /// deviation from the guess, finite Hessian.
  LidarCheck check(const GicpResult& r, const Pose& guess, std::size_t source_size) const;
  /// The inlier part of check (min_inliers, min_inlier_ratio of source_size), which the
  /// Scan-To-Scan baseline applies alone.
  bool enoughInliers(const GicpResult& r, std::size_t source_size) const;

 private:
  double min_inlier_ratio_;
  int min_inliers_;
  double max_deviation_translation_, max_deviation_rotation_;
  bool degeneracy_aware_;
  double degeneracy_ratio_, degenerate_weight_;
};

}  // namespace lion
