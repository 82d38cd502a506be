#pragma once
/// Input checks at the estimator's door: time order, duplicates, NaN/Inf, gaps.
/// Every rejected or suspicious input is counted (and logged, rate-limited by LogLimiter),
/// so the estimator never silently eats bad data. A guard either has a fixed gap threshold
/// or learns the stream's period (the median of its recent intervals) and calls an interval
/// a gap when it is longer than a factor times that period: a 2 Hz lidar is then not one
/// long gap, whatever lidar.rate says.
#include <cstddef>
#include <deque>
#include <string>

#include "lion/core/log_limiter.h"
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
  double last_t = 0.0;                 ///< last accepted stamp [s] (meaningful when accepted > 0)
  double first_t = 0.0;
  double max_gap = 0.0;                ///< longest interval between accepted stamps [s]
  bool in_gap = false;                 ///< the latest interval was a gap
  double period = 0.0;                 ///< learning guard: the learned period (median interval) [s]; 0 before
  double rate() const;                 ///< mean accepted rate [Hz]
};

/// Checks stamps of one stream: strictly increasing, gaps longer than the gap threshold.
class StreamGuard {
 public:
  /// A fixed gap threshold [s].
  StreamGuard(std::string name, double gap_threshold);
  /// A learned one: max(min_gap, factor * the median of the last intervals); the first two
  /// intervals teach the period and are never gaps.
  static StreamGuard learning(std::string name, double min_gap, double factor);
  /// Checks a stamp (and whether the payload was valid); updates the counters.
  InputVerdict check(double t, bool payload_valid);
  const StreamStats& stats() const { return stats_; }
  /// The current gap threshold [s] (learning guard: +inf until the period is known).
  double gapThreshold() const;

 private:
  void learn(double dt);
  StreamStats stats_;
  double gap_threshold_;
  double factor_ = 0.0;                ///< > 0: learning guard
  std::deque<double> intervals_;       ///< learning guard: the last accepted intervals
  LogLimiter drop_log_, gap_log_;
};

bool isFinite(const ImuSample& s);
bool isFinite(const WheelSample& s);

}  // namespace lion
