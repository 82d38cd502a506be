#pragma once
/// One method (lion | scan-to-scan | wio | hero) on a simulated scenario, streamed in
/// process (no bag on disk: sim::SimulatorSource into feed()), writing the files of
/// `lion run` into a directory and timing the pipeline with TimedPipeline
/// (lion/pipeline/timed_pipeline.h): the wall time of every call that processed a scan
/// and of every other IMU call, file writing excluded. Used by `lion bench`.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "lion/sim/scenario.h"

namespace lion::cli {

struct MethodRunOptions {
  std::string method = "lion";
  std::uint64_t seed = 1;
  double duration = 0.0;             ///< [s]; <= 0: the scenario's
  std::string out_dir;               ///< odometry.tum etc.; also stats.yaml
  bool write_ground_truth = false;   ///< also out_dir/../groundtruth.tum
  std::string config_overlay;        ///< YAML read over the simulator's calibration config ("" = none)
  double rss_sample_period = 60.0;   ///< resident memory sampled every this many data seconds
  /// Called with (data seconds done, data seconds in all) as the run goes (a progress line).
  std::function<void(double, double)> on_progress;
};

struct MethodRunStats {
  std::string method;
  double data_seconds = 0.0;
  double wall_seconds = 0.0;
  double path_length = 0.0;          ///< ground truth [m]
  std::vector<double> scan_ms;       ///< per processed scan, whole pipeline
  std::vector<double> output_us;     ///< per IMU-rate output without a scan
  std::size_t outputs = 0;
  std::size_t switches = 0;          ///< hero only
  std::vector<std::pair<double, long>> rss_kb;  ///< (data time, resident set size)
  long peak_rss_kb = 0;
  // Summaries (what stats.yaml keeps; the per-call vectors stay in memory).
  std::size_t scans = 0;
  double scan_ms_median = 0.0, scan_ms_p90 = 0.0, scan_ms_max = 0.0;
  double output_us_median = 0.0;
  void summarize();
};

/// Runs the method; throws on failure. (Threads: whatever TBB is allowed by the caller.)
MethodRunStats runMethodOnSimulation(const sim::Scenario& scenario, const MethodRunOptions& options);

/// Quantile q in [0, 1] of a sample (nearest rank; 0 for none); median = quantile(v, 0.5).
double quantile(std::vector<double> v, double q);
/// Current and peak resident set size of this process [kB] (from /proc/self/status).
long currentRssKb();
long peakRssKb();

/// stats.yaml in out_dir: written by runMethodOnSimulation, read back by the table driver.
void writeStats(const MethodRunStats& s, const std::string& path);
MethodRunStats readStats(const std::string& path);

}  // namespace lion::cli
