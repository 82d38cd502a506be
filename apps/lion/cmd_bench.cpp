// lion bench pipeline [--scenario NAME] [--duration S] [--method M] [--threads N] [--out DIR]
// lion bench table1 [--out DIR] [--quick] [--jobs N]
// lion bench ablation [--scenario NAME] [--duration S] [--sources A B ...] [--out DIR]
#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "bench_ablation.h"
#include "bench_table1.h"
#include "cli_checks.h"
#include "command.h"
#include "lion/pipeline/pipeline.h"
#include "lion/sim/scenario.h"
#include "progress.h"
#include "sim_method_run.h"

namespace {

struct PipelineOptions {
  std::string scenario = "arch-coal-mine";
  double duration = 60.0;
  std::string method = "lion";
  int threads = 1;
  std::uint64_t seed = 1;
  std::string out;
  std::string config_overlay;
  bool quiet = false;
};

void runPipeline(const PipelineOptions& o) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(o.threads));
  const lion::sim::Scenario scenario = lion::sim::loadScenarioFile(lion::sim::findScenario(o.scenario));
  lion::cli::MethodRunOptions mo;
  mo.method = o.method;
  mo.seed = o.seed;
  mo.duration = o.duration;
  mo.out_dir = o.out.empty() ? "bench-out/" + scenario.name + "-" + o.method : o.out;
  mo.config_overlay = o.config_overlay;
  mo.rss_sample_period = o.duration > 600.0 ? 100.0 : 10.0;
  lion::cli::ProgressLine progress("bench pipeline", lion::cli::ProgressLine::Unit::kDataSeconds, 0.0,
                                   lion::cli::ProgressLine::wanted(o.quiet));
  if (progress.enabled()) {
    mo.on_progress = [&progress](double done, double total) {
      progress.setTotal(total);
      progress.update(done);
    };
  }
  const lion::cli::MethodRunStats s = lion::cli::runMethodOnSimulation(scenario, mo);
  progress.finish();

  std::printf("lion bench pipeline: %s on '%s', %.0f s of data (%.0f m), %d thread(s)\n", o.method.c_str(),
              scenario.name.c_str(), s.data_seconds, s.path_length, o.threads);
  std::printf("  wall %.1f s (simulation included: %.1fx real time)\n", s.wall_seconds,
              s.wall_seconds > 0 ? s.data_seconds / s.wall_seconds : 0.0);
  std::printf("  per scan, whole pipeline (deskew, voxel grid, covariances, GICP, smoother, marginalization):\n");
  std::printf("    median %.2f ms, p90 %.2f ms, max %.2f ms over %zu scans\n", s.scan_ms_median, s.scan_ms_p90,
              s.scan_ms_max, s.scans);
  std::printf("  per IMU-rate output: median %.2f us over %zu outputs\n", s.output_us_median, s.output_us.size());
  std::printf("  resident memory [MB] by data time:");
  for (const auto& [t, kb] : s.rss_kb) std::printf(" %.0fs:%.1f", t, kb / 1024.0);
  std::printf("\n  peak resident memory %.1f MB\n", s.peak_rss_kb / 1024.0);
  if (s.rss_kb.size() >= 3) {
    // Growth after the first sample past the start-up (the window fills in 3 s).
    const auto& a = s.rss_kb[1];
    const auto& b = s.rss_kb.back();
    if (b.first > a.first)
      std::printf("  memory growth after t=%.0f s: %+.2f MB per 1000 s of data\n", a.first,
                  (b.second - a.second) / 1024.0 / (b.first - a.first) * 1000.0);
  }
  std::printf("  outputs in %s (stats.yaml, odometry.tum, ...)\n", mo.out_dir.c_str());
}

lion::cli::CommandRegistrar reg(60, [](CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Benchmarks: per-scan pipeline cost, and the paper's Table 1");
  bench->require_subcommand(1);

  auto p = std::make_shared<PipelineOptions>();
  auto* pipe = bench->add_subcommand("pipeline", "Time the whole pipeline per scan and per IMU output on a simulated run");
  pipe->add_option("--scenario", p->scenario, "scenario name or YAML file");
  pipe->add_option("--duration", p->duration, "simulated seconds (0: the scenario's)")->check(lion::cli::finiteNonNegative());
  pipe->add_option("--method", p->method, "lion | scan-to-scan | wio | hero")
      ->check(CLI::IsMember(lion::pipelineMethodNames()));
  pipe->add_option("--threads", p->threads, "TBB threads (1: the one-core figure)")->check(CLI::Range(1, 256));
  pipe->add_option("--seed", p->seed, "simulation seed");
  pipe->add_option("--out", p->out, "output directory (default bench-out/<scenario>-<method>)");
  pipe->add_option("--config", p->config_overlay, "YAML read over the scenario's calibration config")
      ->check(CLI::ExistingFile);
  lion::cli::addQuietFlag(pipe, p->quiet);
  pipe->callback([p] {
    lion::cli::applyQuiet(p->quiet);
    runPipeline(*p);
  });

  auto t = std::make_shared<lion::cli::Table1Options>();
  t->jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  auto* table = bench->add_subcommand("table1", "The paper's Table 1: WIO, Scan-To-Scan and LION on the four tunnel runs");
  table->add_option("--out", t->out_dir, "output directory (table1.md, table1.csv, <run>/<method>/)");
  table->add_flag("--quick", t->quick, "shortened runs (for a smoke test)");
  table->add_option("--quick-duration", t->quick_duration, "seconds per run with --quick")->check(lion::cli::finitePositive());
  table->add_option("--jobs", t->jobs, "runs at a time (default: the number of cores)")->check(CLI::Range(1, 64));
  table->add_option("--seed", t->seed, "simulation seed");
  table->add_option("--methods", t->methods, "methods to run (default: wio scan-to-scan lion)")
      ->check(CLI::IsMember(lion::pipelineMethodNames()));
  table->add_option("--config", t->config_overlay, "YAML read over every run's calibration config")
      ->check(CLI::ExistingFile);
  table->add_option("--realism", t->realism, "realism profile of the simulated runs (default: the scenario files')")
      ->check(CLI::IsMember({"ideal", "field"}));
  lion::cli::addQuietFlag(table, t->quiet);
  table->callback([t] {
    lion::cli::applyQuiet(t->quiet);
    if (!lion::cli::runTable1(*t)) throw lion::cli::CommandFailure("some runs failed (see the logs above)");
  });

  auto a = std::make_shared<lion::cli::AblationOptions>();
  a->jobs = t->jobs;
  auto* abl = bench->add_subcommand("ablation",
                                    "Each field error source of the simulator alone (docs/modules/sim-field.md): "
                                    "WIO and Scan-To-Scan on the ideal profile plus that source");
  abl->add_option("--out", a->out_dir, "output directory (ablation.md, ablation.csv, <row>/<method>/)");
  abl->add_option("--scenario", a->scenario, "scenario name or file (default tunnel-a1)");
  abl->add_option("--duration", a->duration, "seconds of each run (default 300)")->check(lion::cli::finitePositive());
  abl->add_option("--jobs", a->jobs, "runs at a time (default: the number of cores)")->check(CLI::Range(1, 64));
  abl->add_option("--seed", a->seed, "simulation seed");
  abl->add_option("--methods", a->methods, "methods to run (default: wio scan-to-scan)")
      ->check(CLI::IsMember(lion::pipelineMethodNames()));
  abl->add_option("--sources", a->sources, "the sources to run alone (default: all)");
  abl->add_option("--config", a->config_overlay, "YAML read over every run's calibration config")
      ->check(CLI::ExistingFile);
  lion::cli::addQuietFlag(abl, a->quiet);
  abl->callback([a] {
    lion::cli::applyQuiet(a->quiet);
    if (!lion::cli::runAblation(*a)) throw lion::cli::CommandFailure("some runs failed (see the logs above)");
  });
});

}  // namespace
