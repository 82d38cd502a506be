// lion calibrate BAG [--config FILE] --out calib.yaml [--force] [--duration S]
//
// Runs LION with the lidar-IMU extrinsic T_B_L and the time offset estimated online
// (configureCalibrationRun: scan-to-scan front-end, long-baseline links), prints each axis
// and the time offset with its sigma and its observed / not observed verdict (judgeExtrinsic;
// the time offset: TimeOffsetEstimate::usable; it is estimated, not applied, during a pass), and
// writes a config that `lion run --config` reads: the input config (or an empty one) with
// extrinsics.T_B_L replaced by the calibrated extrinsic, whose observed axes come from the
// estimate and the others stay as configured, and extrinsics.time_offset set when observed
// (everything from the estimate with --force). An observed time offset more than 3 sigma from
// the configured one starts a second pass with it applied, whose extrinsic is the result.
// When the recording observes nothing (too short, too still), it says so, writes nothing and
// exits 1.
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "cli_checks.h"
#include "command.h"
#include "extrinsic_report.h"
#include "extrinsic_source.h"
#include "lion/config/lion_config.h"
#include "lion/core/so3.h"
#include "lion/estimator/extrinsic_verdict.h"
#include "lion/io/bag_reader.h"
#include "lion/io/static_tf.h"
#include "lion/pipeline/factory.h"
#include "lion/pipeline/feed.h"
#include "progress.h"

namespace {

struct CalibrateOptions {
  std::string bag;
  std::string config_file;
  std::string out;
  bool force = false;
  double max_duration = 0.0;
  bool quiet = false;
};

void requireSensors(const lion::BagReader& reader, const lion::LionConfig& config) {
  using Kind = lion::SensorMessage::Kind;
  if (!reader.hasSensor(Kind::kImu)) {
    throw lion::cli::CommandFailure("the recording has no IMU topic '" + config.imu.topic +
                                    "' (imu.topic): calibration needs it (lion info BAG lists the topics)");
  }
  if (!reader.hasSensor(Kind::kLidar)) {
    throw lion::cli::CommandFailure("the recording has no lidar topic '" + config.lidar.topic +
                                    "' (lidar.topic): calibration needs it (lion info BAG lists the topics)");
  }
}

/// The input config with extrinsics.T_B_L set to T (and extrinsics.time_offset when given), as
/// YAML text.
std::string calibratedConfig(const std::string& config_file, const lion::Pose& T, const std::optional<double>& time_offset,
                             const std::string& comment) {
  YAML::Node root = config_file.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::LoadFile(config_file);
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  const lion::PoseConfig pc = lion::PoseConfig::fromPose(T);
  YAML::Node pose(YAML::NodeType::Map);
  for (double v : pc.translation) pose["translation"].push_back(v);
  for (double v : pc.rotation_xyzw) pose["rotation_xyzw"].push_back(v);
  pose["translation"].SetStyle(YAML::EmitterStyle::Flow);
  pose["rotation_xyzw"].SetStyle(YAML::EmitterStyle::Flow);
  root["extrinsics"]["T_B_L"] = pose;
  if (time_offset) root["extrinsics"]["time_offset"] = *time_offset;
  YAML::Emitter e;
  e.SetDoublePrecision(9);
  e << root;
  return comment + e.c_str() + "\n";
}

/// Writes text to path through a temporary file in the same directory.
void writeAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::path(path).string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    f.close();
    if (!f) throw lion::cli::CommandFailure("cannot write '" + tmp.string() + "'");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw lion::cli::CommandFailure("cannot write '" + path + "': " + ec.message());
}

std::string snippetComment(const CalibrateOptions& o, const lion::ExtrinsicVerdict& v, const lion::Vec6& sigma,
                           const lion::EstimatorSummary& s) {
  std::string c = "# lion calibrate " + o.bag + (o.force ? " --force" : "") +
                  ": extrinsics.T_B_L and extrinsics.time_offset calibrated\n# ";
  char buf[96];
  for (int i = 0; i < 6; ++i) {
    const bool rot = i < 3;
    std::snprintf(buf, sizeof(buf), "%s%s +- %.3g %s %s", i > 0 ? ", " : "", lion::extrinsicAxisNames()[static_cast<std::size_t>(i)],
                  rot ? sigma(i) * 180.0 / M_PI : sigma(i), rot ? "deg" : "m", v.word(i));
    c += buf;
  }
  std::snprintf(buf, sizeof(buf), ", time offset %.2f ms +- %.2f ms %s", 1e3 * s.time_offset,
                std::isfinite(s.time_offset_sigma) ? 1e3 * s.time_offset_sigma : 0.0,
                s.time_offset_observed ? "observed" : "not observed");
  c += buf;
  c += "\n# ";
  c += o.force ? "--force: every axis from the estimate\n" : "observed axes from the estimate, the others as configured\n";
  return c;
}

struct CalibrationPass {
  lion::EstimatorSummary summary;
  lion::FeedResult fed;
  std::string recording;  ///< what the recording is (RecordingReader::describe)
};

/// LION over the recording with the calibration settings in config.
CalibrationPass runPass(const CalibrateOptions& o, const lion::LionConfig& config, const char* label) {
  lion::BagReader reader(o.bag, lion::bagReaderOptionsFromConfig(config));
  requireSensors(reader, config);
  const auto pipeline = lion::makePipeline(lion::PipelineMethod::kLion, config, {});
  lion::FeedOptions fo;
  fo.max_duration = o.max_duration;
  lion::cli::ProgressLine progress(label, lion::cli::ProgressLine::Unit::kDataSeconds,
                                   lion::cli::recordingProgressTotal(reader.recording(), o.max_duration),
                                   lion::cli::ProgressLine::wanted(o.quiet));
  lion::cli::followInDataTime(fo, progress);
  CalibrationPass pass;
  pass.fed = lion::feed(reader, *pipeline, fo);
  progress.finish();
  pass.summary = *pipeline->summary().estimator;
  pass.recording = reader.recording().describe();
  return pass;
}

void printTimeOffset(const lion::EstimatorSummary& s, const lion::ExtrinsicsConfig& e) {
  if (!std::isfinite(s.time_offset_sigma)) {
    std::printf("  time offset (t_imu = t_lidar + offset): no estimate (no registered motion), not observed\n");
    return;
  }
  std::printf("  time offset (t_imu = t_lidar + offset): %.2f ms +- %.2f ms from %zu registration pairs, %s (prior %.2f "
              "ms +- %.2f ms; observed once its std is below extrinsics.time_offset_apply_sigma %.2f ms)\n",
              1e3 * s.time_offset, 1e3 * s.time_offset_sigma, s.time_offset_pairs,
              s.time_offset_observed ? "observed" : "not observed", 1e3 * e.time_offset, 1e3 * e.time_offset_sigma,
              1e3 * e.time_offset_apply_sigma);
}

void calibrate(const CalibrateOptions& o) {
  lion::cli::applyQuiet(o.quiet);
  lion::LionConfig config = o.config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(o.config_file);
  lion::cli::resolveExtrinsic(o.bag, o.config_file, config);
  if (config.frontend.registration != lion::FrontendRegistration::kScanToScan) {
    spdlog::info("calibration runs the scan-to-scan front-end (online extrinsic estimation needs it), not the config's");
  }
  lion::configureCalibrationRun(config);
  if (config.extrinsics.covariance_interval <= 0.0) config.extrinsics.covariance_interval = 1.0;
  CalibrationPass pass = runPass(o, config, "calibrate");
  bool second_pass = false;
  {
    const lion::EstimatorSummary& first = pass.summary;
    if (first.initialized && first.time_offset_observed &&
        std::abs(first.time_offset - config.extrinsics.time_offset) > 3.0 * first.time_offset_sigma) {
      // The extrinsic of the first pass saw the scans at the configured offset: again with the estimate applied.
      spdlog::info("the lidar-IMU time offset {:.2f} ms +- {:.2f} ms is not the configured {:.2f} ms: a second pass "
                   "with it applied, for the extrinsic",
                   1e3 * first.time_offset, 1e3 * first.time_offset_sigma, 1e3 * config.extrinsics.time_offset);
      lion::LionConfig again = config;
      again.extrinsics.time_offset = first.time_offset;
      CalibrationPass pass2 = runPass(o, again, "calibrate, pass 2");
      if (!pass2.summary.time_offset_observed) pass2.summary.time_offset = first.time_offset;  // keep the observed one
      if (!pass2.summary.time_offset_observed) pass2.summary.time_offset_sigma = first.time_offset_sigma;
      pass2.summary.time_offset_observed = true;
      pass = std::move(pass2);
      second_pass = true;
    }
  }
  const lion::EstimatorSummary& s = pass.summary;
  const lion::FeedResult& fed = pass.fed;
  const lion::Pose configured = config.extrinsics.T_B_L.toPose();
  const lion::ExtrinsicVerdict verdict = judgeExtrinsic(configured, s.T_B_L, s.T_B_L_sigma, config.extrinsics, {}, o.force);

  std::printf("lion calibrate on %s (%s): extrinsic T_B_L and lidar-IMU time offset%s\n", o.bag.c_str(),
              pass.recording.c_str(),
              second_pass ? " (two passes: the extrinsic from the second, with the first's time offset applied)" : "");
  std::printf("  data: %.1f s, %zu keyframes (%zu standing still, %zu without a lidar factor), %zu long-baseline links\n",
              fed.all.span(), s.keyframes, s.scans_standstill, s.scans_without_lidar_factor, s.long_baseline_factors);
  std::printf("  configured T_B_L (the guess): %s; prior sigma %.3f m, %.2f deg\n",
              lion::describeExtrinsic(configured).c_str(), config.extrinsics.prior_sigma_translation,
              config.extrinsics.prior_sigma_rotation * 180.0 / M_PI);
  if (s.initialized) lion::cli::printExtrinsicReport(s, config.extrinsics, verdict);
  if (s.initialized) printTimeOffset(s, config.extrinsics);
  std::fflush(stdout);
  if (!s.initialized || (!verdict.anyObserved() && !s.time_offset_observed)) {
    throw lion::cli::CommandFailure(
        std::string("the recording observes no axis of T_B_L and not the time offset (") +
        (!s.initialized ? "LION never initialized" : !s.T_B_L_sigma.allFinite() ? "no covariance of the extrinsic was computed"
                                                                                 : "every sigma stays near its prior") +
        "): it is too short or too still; record a few tens of seconds turning the rig about every axis. Nothing written");
  }
  const std::optional<double> time_offset =
      (s.time_offset_observed || o.force) ? std::optional<double>(s.time_offset) : std::nullopt;
  writeAtomically(o.out, calibratedConfig(o.config_file, verdict.calibrated, time_offset,
                                          snippetComment(o, verdict, s.T_B_L_sigma, s)));
  std::printf("  wrote %s (%s); use it with lion run --config %s\n", o.out.c_str(),
              o.force ? "every axis from the estimate (--force)" : "only the observed axes changed", o.out.c_str());
}

lion::cli::CommandRegistrar reg(45, [](CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* sub = app.add_subcommand(
      "calibrate",
      "Calibrate the lidar-IMU extrinsic T_B_L and time offset online on a recording and write a config with what "
      "was observed");
  sub->add_option("bag", o->bag, "ROS 1 .bag, rosbag2 directory, .mcap or .db3 with IMU and lidar topics")
      ->required()
      ->check(CLI::ExistingPath);
  sub->add_option("--config", o->config_file, "YAML config; its extrinsics.T_B_L (or /tf_static) and extrinsics.time_offset are the guesses")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", o->out, "the YAML config to write (the input config with the calibrated T_B_L and time offset)")->required();
  sub->add_flag("--force", o->force, "take every axis and the time offset from the estimate, observed or not");
  lion::cli::addQuietFlag(sub, o->quiet);
  sub->add_option("--duration", o->max_duration, "use only this many seconds of data (0: all)")
      ->check(lion::cli::finiteNonNegative());
  sub->callback([o] { calibrate(*o); });
});

}  // namespace
