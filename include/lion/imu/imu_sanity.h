#pragma once
/// IMU input sanity for the estimator's health: per-sample checks (pure functions) and a
/// small monitor that keeps the previous good sample and counts issues.
///
/// Issues of a sample s against the previous accepted sample p (dt = s.t - p.t):
///   kNonFinite        NaN/Inf in t, acc or omega                      -> reject
///   kDuplicate        |dt| <= 1 ns                                    -> reject
///   kOutOfOrder       dt < -1 ns                                      -> reject
///   kGap              ImuGapRule: dt > max_interval                   -> usable, flagged
///   kAccelSaturated   ImuSaturationRule: any axis |acc_B| >= accel    -> usable, flagged
///   kGyroSaturated    ImuSaturationRule: any axis |omega_B| >= gyro   -> usable, flagged
/// ("usable" = may be integrated; what a gap or saturation means for the output is the
/// estimator's decision.)
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "lion/config/sensor_config.h"
#include "lion/core/types.h"
#include "lion/imu/imu_limits.h"

namespace lion {

enum ImuIssue : std::uint32_t {
  kImuNonFinite = 1u << 0,
  kImuDuplicate = 1u << 1,
  kImuOutOfOrder = 1u << 2,
  kImuGap = 1u << 3,
  kImuAccelSaturated = 1u << 4,
  kImuGyroSaturated = 1u << 5,
};

/// The gap and saturation rules (imu_limits.h) a sample is checked against.
struct ImuCheckLimits {
  ImuGapRule gap;
  ImuSaturationRule saturation;

  /// Both rules from the imu config section.
  static ImuCheckLimits fromConfig(const ImuConfig& imu) {
    return ImuCheckLimits{ImuGapRule::fromConfig(imu), ImuSaturationRule::fromConfig(imu)};
  }
  double maxInterval() const { return gap.max_interval; }  ///< [s]
  std::string validate() const;
};

struct ImuSampleCheck {
  std::uint32_t issues = 0;  ///< ImuIssue bits
  double dt = 0.0;           ///< time since the previous accepted sample [s] (0 without one)
  bool has(ImuIssue i) const { return (issues & i) != 0u; }
  /// False for non-finite, duplicated and out-of-order samples.
  bool usable() const { return (issues & (kImuNonFinite | kImuDuplicate | kImuOutOfOrder)) == 0u; }
};

/// Comma-separated names of the issue bits ("" for none), e.g. "gap,accel_saturated".
std::string describeImuIssues(std::uint32_t issues);

/// Checks one sample against the previous accepted one (nullptr for the first).
ImuSampleCheck checkImuSample(const ImuSample& s, const ImuSample* previous, const ImuCheckLimits& limits);

/// Counts since construction.
struct ImuSanityCounters {
  std::size_t accepted = 0, non_finite = 0, duplicate = 0, out_of_order = 0, gaps = 0, accel_saturated = 0,
              gyro_saturated = 0;
  double max_interval = 0.0;  ///< largest interval between accepted samples [s]
  std::size_t rejected() const { return non_finite + duplicate + out_of_order; }
};

/// Checks a stream: keeps the last accepted sample, counts issues, logs the first few of
/// each kind (then every 1000th) with spdlog.
class ImuSanityMonitor {
 public:
  explicit ImuSanityMonitor(const ImuCheckLimits& limits = {}) : limits_(limits) {}
  ImuSampleCheck check(const ImuSample& s);
  const ImuSanityCounters& counters() const { return counters_; }
  const std::optional<ImuSample>& lastAccepted() const { return last_; }

 private:
  ImuCheckLimits limits_;
  ImuSanityCounters counters_;
  std::optional<ImuSample> last_;
};

}  // namespace lion
