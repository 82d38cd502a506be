// lion simulate --scenario NAME|FILE.yaml --out DIR [--duration S] [--seed N] [--format F]:
// simulates a scenario and writes DIR/<name>.bag (or the rosbag2 directory DIR/<name>/),
// groundtruth.tum, calibration.yaml, world.svg.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>

#include "cli_checks.h"
#include "command.h"
#include "interrupt.h"
#include "lion/sim/scenario.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"
#include "progress.h"

namespace {
struct SimulateOptions {
  std::string scenario;
  std::string out_dir;
  double duration = 0.0;
  std::uint64_t seed = 1;
  std::string realism;  ///< empty: the scenario's
  std::string format = "ros1";
  bool quiet = false;
};

/// "arch-coal-mine, calibration, ..." (the names lion::sim::findScenario finds).
std::string scenarioList() {
  std::string list;
  for (const std::string& n : lion::sim::scenarioNames()) list += (list.empty() ? "" : ", ") + n;
  return list.empty() ? "(none found)" : list;
}

lion::cli::CommandRegistrar reg(20, [](CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Simulate a scenario into a ROS bag, ground truth and calibration");
  sub->add_option("--scenario", opts->scenario,
                  "Scenario name: " + scenarioList() +
                      " (NAME.yaml looked up in $LION_SCENARIO_DIR, <lion>/../../config/scenarios, "
                      "./config/scenarios), or a YAML file")
      ->required();
  sub->add_option("--out", opts->out_dir, "Output directory")->required();
  sub->add_option("--duration", opts->duration, "Simulated seconds (default: the scenario's)")
      ->default_str("")
      ->check(lion::cli::finitePositive());
  sub->add_option("--seed", opts->seed, "Random seed (world, route, sensor noise)");
  sub->add_option("--realism", opts->realism,
                  "Realism profile over the scenario's own: ideal (no field error sources) or field (every source "
                  "at its documented magnitude, docs/modules/sim-field.md); default: the scenario's `realism` key")
      ->check(CLI::IsMember({"ideal", "field"}));
  sub->add_option("--format", opts->format,
                  "Recording format: ros1 (<name>.bag), mcap or sqlite3 (a rosbag2 directory <name>/ with "
                  "metadata.yaml, CDR messages, ROS 2 type names); the messages are the same in every format")
      ->capture_default_str()
      ->check(CLI::IsMember({"ros1", "mcap", "sqlite3"}));
  lion::cli::addQuietFlag(sub, opts->quiet);
  sub->callback([opts] {
    lion::cli::applyQuiet(opts->quiet);
    std::string path;
    try {
      path = lion::sim::findScenario(opts->scenario);
    } catch (const std::runtime_error& e) {
      throw lion::cli::CommandFailure(e.what(), 2);
    }
    const lion::sim::Scenario scenario = lion::sim::loadScenarioFile(path, opts->realism);
    lion::sim::SimulatorOptions so;
    so.seed = opts->seed;
    so.duration = opts->duration;
    spdlog::info("simulate: scenario '{}' from {}, seed {}, realism {}", scenario.name, path, so.seed, scenario.realism);
    // Wall-clock time is only measured for the log line, never written to the outputs.
    const auto t0 = std::chrono::steady_clock::now();
    lion::sim::Simulator sim(scenario, so);
    const auto t1 = std::chrono::steady_clock::now();
    lion::cli::Interrupt interrupt;  // SIGINT / SIGTERM end the simulation there, the bag closed whole
    const lion::sim::SimOutputNames names =
        lion::sim::defaultOutputNames(scenario, lion::sim::parseSimBagFormat(opts->format));
    lion::cli::ProgressLine progress("simulate", lion::cli::ProgressLine::Unit::kDataSeconds,
                                     sim.endTime() - sim.startTime(), lion::cli::ProgressLine::wanted(opts->quiet));
    std::function<void(double)> on_time;
    if (progress.enabled()) on_time = [&progress, &sim](double t) { progress.update(t - sim.startTime()); };
    const lion::sim::SimOutputResult r = lion::sim::writeSimulation(
        sim, opts->out_dir, names, [] { return lion::cli::Interrupt::requested(); }, on_time);
    progress.finish();
    const auto t2 = std::chrono::steady_clock::now();
    const double setup_s = std::chrono::duration<double>(t1 - t0).count();
    const double run_s = std::chrono::duration<double>(t2 - t1).count();
    const double pts = r.stats.scans > 0 ? static_cast<double>(r.stats.points) / static_cast<double>(r.stats.scans) : 0.0;
    std::cout << "scenario " << scenario.name << ": " << r.duration << " s, " << r.path_length << " m, " << r.stats.scans
              << " scans (" << static_cast<long>(pts) << " points/scan), " << r.stats.imu << " imu, " << r.stats.wheel
              << " wheel\n"
              << "setup " << setup_s << " s (world, route, trajectory), simulation+writing " << run_s << " s ("
              << (run_s > 0 ? r.duration / run_s : 0.0) << "x real time)\n"
              << "wrote " << r.bag_path << ", " << r.tum_path << ", " << r.calibration_path << ", " << r.svg_path << "\n";
    if (r.stopped) {
      char what[200];
      std::snprintf(what, sizeof(what),
                    "interrupted by %s after %.2f s of simulated data: the bag (closed with its index) and "
                    "groundtruth.tum end there",
                    lion::cli::Interrupt::signalName().c_str(), r.duration);
      std::cout << what << std::endl;
      throw lion::cli::CommandFailure(std::string("simulate ") + what, lion::cli::Interrupt::exitCode());
    }
  });
});
}  // namespace
