#pragma once
/// `lion bench table1`: the paper's Table 1 on the simulated Tunnel runs. Every (run,
/// method) pair is a child process (so its peak memory is its own), at most `jobs` at a
/// time; each streams its simulation (no bag) and writes DIR/<run>/<method>/ (the files
/// of `lion run` plus stats.yaml; DIR/<run>/groundtruth.tum). The parent evaluates them
/// and writes DIR/table1.md and DIR/table1.csv.
#include <string>
#include <vector>

namespace lion::cli {

struct Table1Options {
  std::string out_dir = "table1-out";
  bool quick = false;           ///< shortened runs (quick_duration each)
  double quick_duration = 40.0; ///< [s]
  int jobs = 2;                 ///< concurrent child processes
  std::uint64_t seed = 1;
  std::vector<std::string> methods = {"wio", "scan-to-scan", "lion"};
  std::string config_overlay;   ///< YAML read over each run's calibration config ("" = none)
  std::string realism;          ///< realism profile over the scenario files' ("" = theirs)
  bool quiet = false;           ///< no progress line, no info logs
};

/// Runs everything and prints the table, the cost per run and each run's methods ordered by
/// t(%) beside the paper's order; returns false when a run failed.
bool runTable1(const Table1Options& options);

}  // namespace lion::cli
