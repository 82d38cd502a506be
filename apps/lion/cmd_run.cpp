// lion run BAG [--config FILE] [--method lion|scan-to-scan|wio|hero] --out DIR [--force] [--map FILE]
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "cli_checks.h"
#include "command.h"
#include "extrinsic_report.h"
#include "extrinsic_source.h"
#include "interrupt.h"
#include "lion/config/lion_config.h"
#include "lion/core/log_time.h"
#include "lion/estimator/run_verdict.h"
#include "lion/io/bag_reader.h"
#include "lion/io/point_cloud_file.h"
#include "lion/lidar/voxel_map_accumulator.h"
#include "lion/pipeline/factory.h"
#include "lion/pipeline/feed.h"
#include "progress.h"
#include "run_directory.h"
#include "run_writer.h"

namespace {

struct RunOptions {
  std::string bag;
  std::string config_file;
  std::string method = "lion";
  std::string out;
  bool force = false;
  double max_duration = 0.0;
  std::string map_file;
  double map_voxel = 0.2;
  bool quiet = false;
};

/// Writes the run's map (.ply: binary PLY, else binary PCD), x y z of the voxel centroids.
void writeMap(const std::string& path, const lion::VoxelMapAccumulator& map) {
  lion::LidarScan cloud;
  for (const lion::Vec3& p : map.centroids()) {
    lion::LidarPoint q;
    q.p_L = p.cast<float>();  // the cloud is in W
    cloud.points.push_back(q);
  }
  const bool ply = path.size() >= 4 && path.compare(path.size() - 4, 4, ".ply") == 0;
  lion::writePointCloudFile(path, cloud, ply ? lion::PointCloudFileFormat::kPlyBinary : lion::PointCloudFileFormat::kPcdBinary);
}

/// One line per scan-level state the run went through: "low observability: 1 stretch, 47.5 s
/// (453 scans), the longest from 12.38 s to 59.90 s" (times since the start of the recording).
void printHealthStretches(const std::vector<lion::HealthEpisodeTotals>& episodes) {
  for (const lion::HealthEpisodeTotals& e : episodes) {
    const std::string what = lion::shortName(e.event);
    std::printf("  %s: %zu stretch%s, %.1f s (%zu scans), the longest from %s to %s\n", what.c_str(), e.stretches,
                e.stretches == 1 ? "" : "es", e.seconds, e.scans, lion::sinceStart(e.longest_begin).c_str(),
                lion::sinceStart(e.longest_end).c_str());
  }
}

/// The online time offset: the estimate, whether it was observed (and why not), what the
/// scans use.
void printOnlineTimeOffset(const lion::EstimatorSummary& s) {
  std::printf("  time offset (online, t_imu = t_lidar + offset): ");
  if (!std::isfinite(s.time_offset_sigma)) {
    std::printf("no estimate (no registered motion); the scans kept %.2f ms\n", 1e3 * s.time_offset_applied);
    return;
  }
  std::printf("%.2f ms +- %.2f ms from %zu registration pairs; ", 1e3 * s.time_offset, 1e3 * s.time_offset_sigma,
              s.time_offset_pairs);
  if (!s.time_offset_observed) {
    const char* why = s.time_offset_axes_disagree ? "the lidar's rotation axes tell different offsets"
                      : s.time_offset_worse_fit   ? "the scans deskewed with it fit the gyroscope worse"
                                                  : "its std stays above extrinsics.time_offset_apply_sigma, or under 10 s of motion";
    std::printf("not observed (%s); the scans kept %.2f ms\n", why, 1e3 * s.time_offset_applied);
    return;
  }
  std::printf("observed; the scans use %.2f ms", 1e3 * s.time_offset_applied);
  if (!s.time_offset_departs) std::printf(" (an estimate within 3 sigma of the configured offset is not applied)");
  std::printf("\n");
}

void printEstimatorSummary(const lion::EstimatorSummary& s, double span, double wall,
                           const lion::ExtrinsicsConfig& extrinsics) {
  std::printf("  data: %.1f s, %zu IMU samples, %zu scans\n", span, s.imu_samples, s.scans);
  std::printf("  keyframes: %zu (%zu without a lidar factor, %zu standing still), odometry outputs: %zu\n", s.keyframes,
              s.scans_without_lidar_factor, s.scans_standstill, s.odometry_outputs);
  if (s.wheel_factors > 0 || s.wheel_factors_gated > 0) {
    std::printf("  wheel factors: %zu (%zu skipped: wheels disagree with the IMU)\n", s.wheel_factors,
                s.wheel_factors_gated);
    if (s.wheel_learned > 0) {
      std::printf("  wheels against lidar and IMU (%zu keyframes): speed scale %.4f, residual std %.3f m/s forward, "
                  "%.3f m/s lateral\n",
                  s.wheel_learned, s.wheel_scale, s.wheel_forward_residual, s.wheel_lateral_residual);
    }
  }
  if (s.long_baseline_factors > 0 || s.long_baseline_rejected > 0) {
    std::printf("  long-baseline lidar factors: %zu (%zu rejected by the GICP checks)\n", s.long_baseline_factors,
                s.long_baseline_rejected);
  }
  if (s.map_points > 0 || s.map_resets > 0) {
    std::printf("  local map: %zu points at the end, %.1f MB at most, %zu restarts\n", s.map_points,
                static_cast<double>(s.map_peak_bytes) / 1e6, s.map_resets);
  }
  std::printf("  time: %.2f s wall (%.1fx real time); front-end %.2f ms/scan, back-end %.2f ms/scan\n", wall,
              wall > 0 ? span / wall : 0.0, s.mean_frontend_ms, s.mean_backend_ms);
  if (s.extrinsic_online) {  // each axis observed or not, and the calibrated extrinsic
    const lion::ExtrinsicVerdict v = lion::judgeExtrinsic(extrinsics.T_B_L.toPose(), s.T_B_L, s.T_B_L_sigma, extrinsics);
    lion::cli::printExtrinsicReport(s, extrinsics, v);
  }
  if (s.extrinsic_online) {
    const lion::Vec3 t = s.T_B_L.translation();
    const lion::Vec6& sg = s.T_B_L_sigma;
    std::printf("  extrinsic T_B_L (online): translation (%.4f, %.4f, %.4f) m", t.x(), t.y(), t.z());
    if (sg.allFinite()) {
      std::printf(" +- (%.4f, %.4f, %.4f) m, rotation +- (%.2f, %.2f, %.2f) deg", sg(3), sg(4), sg(5),
                  sg(0) * 180.0 / M_PI, sg(1) * 180.0 / M_PI, sg(2) * 180.0 / M_PI);
    }
    std::printf("\n");
  }
  if (s.time_offset_online) {
    printOnlineTimeOffset(s);
  } else if (s.time_offset != 0.0) {
    std::printf("  time offset (fixed, extrinsics.time_offset): %.2f ms applied to the lidar stamps\n", 1e3 * s.time_offset);
  }
  std::printf("  registration: %zu at the first try, %zu after a retry, %zu failed\n", s.gicp_first_try,
              s.gicp_recovered, s.gicp_failed);
  if (s.lidar_period > 0.0) {
    std::printf("  lidar: %.2f Hz learned from the stream, %zu gaps\n", 1.0 / s.lidar_period, s.lidar_gaps);
  }
  if (s.scans_dropped_no_imu > 0) std::printf("  scans dropped without IMU data: %zu\n", s.scans_dropped_no_imu);
  if (s.accel_in_g) std::printf("  accelerometer: readings in g, scaled to m/s^2 (imu.accel_unit auto)\n");
  if (s.imu_saturated > 0) std::printf("  IMU: %zu saturated samples not integrated\n", s.imu_saturated);
  if (s.imu_bridged_keyframes > 0) {
    std::printf("  IMU gaps: %.2f s over %zu keyframes bridged at constant velocity, placed by the lidar\n",
                s.imu_bridged_seconds, s.imu_bridged_keyframes);
  }
  if (s.points_bad_time > 0 || s.scans_bad_times > 0) {
    std::printf("  per-point times beyond +-%.2f s: %zu points dropped, %zu scans used without their times\n",
                s.point_time_bound, s.points_bad_time, s.scans_bad_times);
  }
  std::printf("  without a lidar factor: longest %.2f s; fastest keyframe %.1f m/s\n", s.health.longest_without_lidar,
              s.health.max_speed);
  printHealthStretches(s.health_episodes);
  std::printf("  final health: %s%s\n", lion::toString(s.final_state),
              s.moving_start ? " (initialized while moving: best-effort gravity)" : "");
}

/// The verdict; messages the reader skipped as undecodable make it at least WARN.
void printVerdict(const lion::EstimatorSummary& s, const lion::HealthConfig& health, const std::string& skipped) {
  std::vector<std::string> input_warnings;
  if (!skipped.empty()) input_warnings.push_back(skipped);
  std::printf("  verdict: %s\n", lion::judgeRun(s, health, input_warnings).text.c_str());
}

/// Stops at once when the bag lacks a sensor the method cannot run without, naming the topic.
void checkSensors(const lion::BagReader& reader, lion::PipelineMethod method, const lion::LionConfig& config) {
  using Kind = lion::SensorMessage::Kind;
  struct Need {
    Kind kind;
    const char* sensor;
    const std::string* topic;
    const char* key;
  };
  const Need imu{Kind::kImu, "IMU", &config.imu.topic, "imu.topic"};
  const Need lidar{Kind::kLidar, "lidar", &config.lidar.topic, "lidar.topic"};
  const Need wheel{Kind::kWheel, "wheel odometry", &config.wheel.topic, "wheel.topic"};
  const bool needs_imu = method != lion::PipelineMethod::kScanToScan;
  const bool needs_lidar = method == lion::PipelineMethod::kLion || method == lion::PipelineMethod::kScanToScan;
  const bool needs_wheel = method == lion::PipelineMethod::kWio;
  for (const Need* need : {needs_imu ? &imu : nullptr, needs_lidar ? &lidar : nullptr, needs_wheel ? &wheel : nullptr}) {
    if (!need) continue;
    const Need& n = *need;
    if (reader.hasSensor(n.kind)) continue;
    std::string msg = std::string("the bag has no ") + n.sensor + " topic '" + *n.topic + "' (" + n.key +
                      "): --method " + lion::toString(method) + " needs it";
    if (n.kind == Kind::kImu && method == lion::PipelineMethod::kLion) msg += "; --method scan-to-scan runs without an IMU";
    msg += " (lion info BAG lists the topics)";
    throw lion::cli::CommandFailure(msg);
  }
}

void printWioSummary(const lion::PipelineSummary& s, double span, double wall) {
  const lion::WioStats& st = s.wio->stats;
  std::printf("  data: %.1f s, %zu IMU samples used (%zu dropped, %zu saturated, %zu gaps), %zu wheel samples used (%zu "
              "dropped)\n",
              span, st.imu_used, st.imu_dropped, st.imu_saturated, st.imu_gaps, st.wheel_used, st.wheel_dropped);
  std::printf("  odometry outputs: %zu, restarts: %zu, %s start\n", s.odometry_outputs, st.restarts,
              st.static_start ? "static" : "moving");
  std::printf("  time: %.2f s wall (%.1fx real time)\n", wall, wall > 0 ? span / wall : 0.0);
  std::printf("  final health: %s\n", lion::toString(s.wio->health));
}

void printSupervisorSummary(const lion::PipelineSummary& s) {
  std::printf("  supervised outputs: %zu, switches: %zu\n", s.odometry_outputs, s.supervisor->switches);
  for (const auto& [name, seconds] : s.supervisor->active_s) std::printf("  %-5s active %.1f s\n", name.c_str(), seconds);
}

/// "lion", "scan-to-scan", "wio", "hero: supervised sources" / "hero: one source".
std::string methodLabel(const lion::PipelineSummary& s) {
  if (!s.supervisor) return lion::toString(s.method);
  return std::string(lion::toString(s.method)) + (s.supervisor->active_s.size() > 1 ? ": supervised sources" : ": one source");
}

/// What run.txt records: the command, the method, the bag and the files (the map's when it is
/// written into the output directory).
lion::cli::RunManifest manifest(const RunOptions& o, const lion::cli::RunWriter& writer) {
  lion::cli::RunManifest m{lion::cli::commandLine(), o.method, o.bag, writer.fileNames()};
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!o.map_file.empty() && fs::equivalent(fs::absolute(o.map_file).parent_path(), o.out, ec)) {
    m.files.push_back(fs::path(o.map_file).filename().string());
  }
  return m;
}

/// The summary's line for a run a signal stopped, and run.txt's status.
std::string interruption(const lion::FeedResult& fed) {
  const std::string by = "interrupted by " + lion::cli::Interrupt::signalName();
  if (fed.all.messages == 0) return by + " before the first message: the files hold their headers only";
  char buf[160];
  std::snprintf(buf, sizeof(buf), " at data time %.6f s (%.1f s of data): every file ends there", fed.all.t_last,
                fed.all.span());
  return by + buf;
}


void run(const RunOptions& o) {
  lion::cli::applyQuiet(o.quiet);
  lion::LionConfig config = o.config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(o.config_file);
  const lion::PipelineMethod method = lion::parsePipelineMethod(o.method);
  lion::cli::resolveExtrinsic(o.bag, o.config_file, config);
  lion::BagReader reader(o.bag, lion::bagReaderOptionsFromConfig(config));
  checkSensors(reader, method, config);
  if (!o.map_file.empty() && method != lion::PipelineMethod::kLion && method != lion::PipelineMethod::kHero) {
    throw lion::cli::CommandFailure("--map needs LION's keyframes: --method lion or hero");
  }
  lion::cli::Interrupt interrupt;  // from here on SIGINT / SIGTERM finish the run
  lion::cli::RunDirectory out_dir(o.out, o.force);
  lion::cli::RunWriter writer(o.out, method, config.extrinsics);
  out_dir.begin(manifest(o, writer));
  lion::PipelineSinks sinks = writer.sinks();
  std::optional<lion::VoxelMapAccumulator> map;
  if (!o.map_file.empty()) {
    map.emplace(o.map_voxel);
    sinks.on_map_cloud = [&map](const lion::MapCloudOutput& c) { map->add(c.points_W); };
  }
  const auto pipeline = lion::makePipeline(method, config, std::move(sinks));

  lion::FeedOptions fo;
  fo.max_duration = o.max_duration;
  fo.stop_requested = [] { return lion::cli::Interrupt::requested(); };
  lion::cli::ProgressLine progress("run", lion::cli::ProgressLine::Unit::kDataSeconds,
                                   lion::cli::recordingProgressTotal(reader.recording(), o.max_duration),
                                   lion::cli::ProgressLine::wanted(o.quiet));
  lion::cli::followInDataTime(fo, progress);
  const lion::FeedResult fed = lion::feed(reader, *pipeline, fo);
  progress.finish();
  writer.close();
  if (map) writeMap(o.map_file, *map);

  const lion::PipelineSummary s = pipeline->summary();
  const double span = fed.all.span(), wall = fed.wall_seconds;
  std::printf("lion run (%s) on %s (%s)\n", methodLabel(s).c_str(), o.bag.c_str(),
              reader.recording().describe().c_str());
  if (s.estimator) printEstimatorSummary(*s.estimator, span, wall, config.extrinsics);
  if (s.wio) printWioSummary(s, span, wall);
  if (s.supervisor) printSupervisorSummary(s);
  std::printf("  outputs in %s: %s\n", o.out.c_str(), writer.fileList().c_str());
  if (map) std::printf("  map: %s (%zu points, %.2f m voxels)\n", o.map_file.c_str(), map->numVoxels(), o.map_voxel);
  const std::string skipped = lion::undecodableSummary(reader.stats());
  if (!skipped.empty()) std::printf("  %s\n", skipped.c_str());
  if (fed.stopped) std::printf("  %s\n", interruption(fed).c_str());
  if (s.estimator) printVerdict(*s.estimator, config.health, skipped);
  std::fflush(stdout);
  if (fed.stopped) {
    const std::string why = interruption(fed);
    if (!s.failure.empty()) spdlog::error("{}", s.failure);
    out_dir.end(why);
    throw lion::cli::CommandFailure("run " + why, lion::cli::Interrupt::exitCode());
  }
  for (const std::string& w : reader.recording().warnings()) spdlog::warn("{}", w);
  const std::vector<std::string> damage = reader.recording().damage();
  if (!damage.empty()) {
    for (const std::string& w : damage) spdlog::error("{}", w);
    const std::string why = "the recording is damaged (" + damage.front() +
                            "); the outputs cover the messages before the damage";
    out_dir.end("failed: " + why);
    throw lion::cli::CommandFailure(why);
  }
  out_dir.end(s.failure.empty() ? "complete" : "failed: " + s.failure);
  if (!s.failure.empty()) throw lion::cli::CommandFailure(s.failure);
}

lion::cli::CommandRegistrar reg(40, [](CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand(
      "run", "Run LION (or scan-to-scan, WIO, the HeRO supervisor) on a recording (ROS 1 bag, rosbag2 directory, MCAP, "
             "sqlite3)");
  sub->add_option("bag", o->bag,
                  "ROS 1 .bag, rosbag2 directory, .mcap or .db3 with IMU, lidar (and wheel) topics (format told from "
                  "the content)")
      ->required()
      ->check(CLI::ExistingPath);
  sub->add_option("--config", o->config_file, "YAML config (e.g. calibration.yaml from lion simulate)")
      ->check(CLI::ExistingFile);
  sub->add_option("--method", o->method, "lion | scan-to-scan | wio | hero")
      ->check(CLI::IsMember(lion::pipelineMethodNames()));
  sub->add_option("--out", o->out, "output directory (locked while the run writes it; refused when it holds a run's files)")
      ->required();
  sub->add_flag("--force", o->force, "remove the files of an earlier run in --out first (only those: run.txt lists them)");
  sub->add_option("--duration", o->max_duration, "stop after this many seconds of data (0: all)")
      ->check(lion::cli::finiteNonNegative());
  sub->add_option("--map", o->map_file, "write the run's map of keyframe points in W (.pcd, or .ply) (lion, hero)");
  sub->add_option("--map-voxel", o->map_voxel, "voxel size of the --map file [m]")
      ->capture_default_str()
      ->check(lion::cli::finiteRange(0.01, 100.0));
  lion::cli::addQuietFlag(sub, o->quiet);
  sub->callback([o] { run(*o); });
});

}  // namespace
