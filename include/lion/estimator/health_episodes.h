#pragma once
/// The log of the health states a scan reports (low observability, lidar rejected, lidar
/// gap, implausible motion, dead reckoning): a stretch of one state is logged once where it
/// begins, with the reason and the state, and once where it ends, as a summary ("low
/// observability from 12.38 s to 45.60 s, 334 of 341 scans"), not once per scan. Scans
/// without the state shorter than HealthEpisodeConfig::merge_gap do not end a stretch (a
/// kappa that flickers about its threshold is one stretch). Times are since the start of the
/// recording (lion/core/log_time.h). A stretch of one scan has its first line only.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "lion/estimator/outputs.h"

namespace lion {

struct HealthEpisodeConfig {
  double merge_gap = 1.0;             ///< [s] scans without the state for longer than this end a stretch
  std::size_t logged_per_state = 5;   ///< stretches of one state logged; later ones are only counted
};

/// One state's stretches over the run.
struct HealthEpisodeTotals {
  HealthEvent event = HealthEvent::kNone;
  std::size_t stretches = 0;
  std::size_t scans = 0;              ///< scans in the state
  double seconds = 0.0;               ///< first to last scan of each stretch, summed [s]
  double longest_begin = 0.0, longest_end = 0.0;  ///< the longest stretch [s, stamps]
  std::size_t unlogged = 0;           ///< stretches beyond logged_per_state
};

/// The event's name without its explanation: "low observability".
std::string shortName(HealthEvent e);

/// Whether a scan-level state is logged as stretches (the rest: HealthOutput changes).
bool isScanEpisodeEvent(HealthEvent e);

class HealthEpisodes {
 public:
  explicit HealthEpisodes(const HealthEpisodeConfig& config = {});

  /// One scan at stamp t in `state` because of `event` (kNone: OK). `reason` says why, for
  /// the first line of a stretch (e.g. "kappa 34.2 above observability.kappa_threshold 10").
  void scan(double t, HealthState state, HealthEvent event, const std::string& reason);
  /// Ends the open stretches at the end of the data; their summaries are logged.
  void finish();
  /// The states seen, in HealthEvent order.
  std::vector<HealthEpisodeTotals> totals() const;

 private:
  struct Open {
    bool open = false;
    double t_begin = 0.0, t_last = 0.0;
    std::size_t scans = 0;            ///< scans in the state
    std::size_t scan_index_begin = 0; ///< scans_ when the stretch began
    std::size_t scan_index_last = 0;
    bool logged = false;
  };
  void close(HealthEvent e);
  HealthEpisodeConfig config_;
  std::array<Open, kNumHealthEvents> open_{};
  std::array<HealthEpisodeTotals, kNumHealthEvents> totals_{};
  std::size_t scans_ = 0;             ///< scans seen
};

}  // namespace lion
