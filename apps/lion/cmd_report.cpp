// lion report DIR [--gt FILE] [--calibration FILE] [--bag BAG] [--gps-topic TOPIC]
//                  [--kappa-threshold K] [--out FILE]:
// one self-contained HTML page on a directory of runs (DIR/<method>/odometry.tum ...): the
// paper's figures with a ground truth, the run's own figures (and the comparison against a
// GPS track of the recording) always. Prints the absolute path of the page.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "cli_checks.h"
#include "command.h"
#include "lion/eval/report.h"

namespace {

struct ReportCliOptions {
  std::string dir;
  std::string out;
  double kappa_threshold = 0.0;
  lion::ReportOptions report;
};

lion::cli::CommandRegistrar reg(70, [](CLI::App& app) {
  auto opts = std::make_shared<ReportCliOptions>();
  auto* sub = app.add_subcommand("report", "Write an HTML report for a directory of runs (with or without ground truth)");
  sub->add_option("dir", opts->dir, "Directory with one subdirectory per method (each with an odometry.tum)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--gt", opts->report.gt_file,
                  "Ground truth (TUM); default DIR/groundtruth.tum or DIR/sim/groundtruth.tum, else none (the run's own "
                  "figures)")
      ->check(CLI::ExistingFile);
  sub->add_option("--calibration", opts->report.calibration_file,
                  "LionConfig YAML with the true extrinsic and the kappa threshold; default DIR/calibration.yaml or "
                  "DIR/sim/calibration.yaml")
      ->check(CLI::ExistingFile);
  sub->add_option("--bag", opts->report.gps_bag,
                  "Recording with a GPS track (sensor_msgs/NavSatFix; any recording lion run reads); default the bag of a method's run.txt")
      ->check(CLI::ExistingPath);
  sub->add_option("--gps-topic", opts->report.gps_topic,
                  "NavSatFix topic; default the recording's only NavSatFix topic (none: no GPS comparison)");
  sub->add_option("--gps-align-distance", opts->report.gps.align_distance,
                  "GPS track length over which each method is fitted (yaw and shift) [m]")
      ->capture_default_str()
      ->check(lion::cli::finitePositive());
  auto* kappa = sub->add_option("--kappa-threshold", opts->kappa_threshold,
                                "Threshold line on the kappa plot (default: the calibration's)")
                    ->default_str("")
                    ->check(lion::cli::finitePositive());
  sub->add_option("--out", opts->out, "Output HTML file; default DIR/report.html");
  sub->add_option("--max-points", opts->report.max_points, "Points per plotted curve (longer series are decimated)")
      ->capture_default_str()
      ->check(CLI::Range(4, 1000000));
  sub->add_option("--max-dt", opts->report.eval.max_time_difference, "Association tolerance [s]")
      ->capture_default_str()
      ->check(lion::cli::finitePositive());
  sub->add_option("--rpe-delta", opts->report.eval.rpe_delta, "RPE distance along the ground-truth path [m]")
      ->capture_default_str()
      ->check(lion::cli::finitePositive());
  sub->callback([opts, kappa] {
    if (kappa->count() > 0) opts->report.kappa_threshold = opts->kappa_threshold;
    lion::validateConfig(opts->report.eval);
    const std::string out =
        opts->out.empty() ? (std::filesystem::path(opts->dir) / "report.html").string() : opts->out;
    try {
      const lion::ReportData data = lion::loadReportData(opts->dir, opts->report);
      lion::writeReportFile(out, lion::renderReportHtml(data, opts->report));
      std::string names;
      for (const auto& m : data.methods) names += " " + m.name;
      spdlog::info("lion report: {} method(s):{}", data.methods.size(), names);
    } catch (const std::runtime_error& e) {
      throw lion::cli::CommandFailure(std::string("lion report: ") + e.what());
    }
    std::cout << std::filesystem::absolute(out).lexically_normal().string() << "\n";
  });
});

}  // namespace
