#pragma once
/// `lion bench ablation`: what each field error source of the simulator does on its own.
/// Rows: the `ideal` profile, the ideal profile with one source on (each source of
/// lion::sim::realismSources(), at its field magnitude), and the whole `field` profile.
/// Each (row, method) is a child process streaming its simulation (no bag) into the method
/// (sim_method_run.h), writing DIR/<row>/<method>/ and DIR/<row>/groundtruth.tum; the
/// parent evaluates them and writes DIR/ablation.md and DIR/ablation.csv.
#include <cstdint>
#include <string>
#include <vector>

namespace lion::cli {

struct AblationOptions {
  std::string out_dir = "ablation-out";
  std::string scenario = "tunnel-a1";
  double duration = 300.0;      ///< [s] of each run (the first seconds of the scenario)
  int jobs = 2;                 ///< concurrent child processes
  std::uint64_t seed = 1;
  std::vector<std::string> methods = {"wio", "scan-to-scan"};
  std::vector<std::string> sources;  ///< rows to run (empty: every source); ideal and field always
  std::string config_overlay;   ///< YAML read over each run's calibration config ("" = none)
  bool quiet = false;           ///< no progress line, no info logs
};

/// Runs every row and method, prints and writes the table; false when a run failed.
bool runAblation(const AblationOptions& options);

}  // namespace lion::cli
