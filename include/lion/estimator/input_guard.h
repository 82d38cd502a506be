#pragma once
/// Input checks at the estimator's door: time order, duplicates, NaN/Inf, gaps.
/// Every rejected or suspicious input is counted (and logged, rate-limited), so the
/// estimator never silently eats bad data.
#include <cstddef>
#include <string>

#include "lion/core/types.h"

namespace lion {

/// What happened to one input.
enum class InputVerdict : std::uint8_t { kAccept, kDuplicate, kOutOfOrder, kInvalid };
const char* toString(InputVerdict v);

/// Counters and last stamp of one input stream.
struct StreamStats {
  std::string name;
  std::size_t accepted = 0;
  std::size_t duplicates = 0;
  std::size_t out_of_order = 0;
  std::size_t invalid = 0;             ///< NaN/Inf values, empty scans
  std::size_t gaps = 0;                ///< intervals longer than the gap threshold
  double last_t = -1e300;              ///< last accepted stamp [s]
  double first_t = 0.0;
  double max_gap = 0.0;                ///< longest interval between accepted stamps [s]
  bool in_gap = false;                 ///< the latest interval was a gap
  double rate() const;                 ///< mean accepted rate [Hz]
};

/// Checks stamps of one stream: strictly increasing, gaps longer than gap_threshold.
class StreamGuard {
 public:
  StreamGuard(std::string name, double gap_threshold);
  /// Checks a stamp (and whether the payload was valid); updates the counters.
  InputVerdict check(double t, bool payload_valid);
  const StreamStats& stats() const { return stats_; }
  double gapThreshold() const { return gap_threshold_; }

 private:
  StreamStats stats_;
  double gap_threshold_;
};

bool isFinite(const ImuSample& s);
bool isFinite(const WheelSample& s);

}  // namespace lion
