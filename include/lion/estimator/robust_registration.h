#pragma once
/// One scan's registration with an adaptive correspondence threshold and retries
/// (RegistrationConfig, the `registration` section). The front-ends (LION's scan-to-scan
/// and scan-to-map, the Scan-To-Scan baseline) give it their alignment as a function of
/// the relative guess T_Lprev_Lcurr and their checks; it returns the result they keep and
/// how it got there.
///
/// Threshold (KISS-ICP, Vizzo et al. 2023): the model deviation of an accepted scan is
/// e = |t| + 2 adaptive_range sin(|phi| / 2) of guess^-1 * result; sigma = sqrt(mean e^2)
/// over the accepted scans; threshold = clamp(3 sigma, gicp.max_correspondence_distance,
/// adaptive_max_distance). A good guess (the IMU) keeps it at the configured floor.
///
/// Retries, after a first result that fails the checks: (1) from the guess with the
/// threshold times retry_threshold_factor, refined with the threshold from that result;
/// (2) the same from each alternative guess. The first retry that passes is kept.
#include <cstddef>
#include <functional>
#include <vector>

#include "lion/config/lidar_factor_config.h"
#include "lion/core/se3.h"
#include "lion/estimator/lidar_acceptance.h"
#include "lion/lidar/gicp.h"

namespace lion {

/// How a scan's registration ended.
enum class RegistrationOutcome : std::uint8_t { kFirstTry, kRecovered, kFailed };

struct RegistrationResult {
  GicpResult gicp;                    ///< the kept result, as the AlignFn returned it
  LidarCheck check;                   ///< its checks (measurement set when accepted)
  RegistrationOutcome outcome = RegistrationOutcome::kFailed;
  int attempts = 0;                   ///< GICP alignments run (1 without a retry)
  double threshold = 0.0;             ///< the threshold of the first attempt [m]
};

class RobustRegistration {
 public:
  /// Aligns from a guess of T_target_source with the Gicp's current threshold. Guesses and
  /// results are in the target's frame (the previous scan, or W for the map): the
  /// deviation guess^-1 * result is the same in either.
  using AlignFn = std::function<GicpResult(const Pose& guess)>;
  /// The checks of a result (inliers, deviation from the original guess, ...).
  using CheckFn = std::function<LidarCheck(const GicpResult& r)>;

  RobustRegistration(const RegistrationConfig& config, double min_distance);

  /// Registers one scan: sets gicp's threshold for each attempt (and leaves it at the
  /// adaptive one). `alternatives`: further guesses for the retries.
  RegistrationResult align(Gicp& gicp, const Pose& guess, const std::vector<Pose>& alternatives, const AlignFn& align_fn,
                           const CheckFn& check_fn);

  /// The current adaptive threshold [m].
  double threshold() const;
  /// Counts an accepted result's deviation from its guess into sigma.
  void addDeviation(const Pose& guess, const Pose& result);
  /// The model deviation e of a result from its guess [m].
  double modelDeviation(const Pose& guess, const Pose& result) const;

 private:
  GicpResult coarseToFine(Gicp& gicp, const Pose& from, double d, const AlignFn& align_fn, int& attempts) const;
  RegistrationConfig config_;
  double min_distance_;
  double sum_e2_ = 0.0;
  std::size_t n_ = 0;
};

}  // namespace lion
