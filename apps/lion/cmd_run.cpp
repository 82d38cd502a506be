// lion run BAG [--config FILE] [--method lion|scan-to-scan] --out DIR
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "command.h"
#include "lion/config/lion_config.h"
#include "lion/estimator/estimator.h"
#include "lion/io/bag_reader.h"
#include "run_writer.h"

namespace {

struct RunOptions {
  std::string bag;
  std::string config_file;
  std::string method = "lion";
  std::string out;
  double max_duration = 0.0;
};

void runEstimator(const RunOptions& o) {
  const lion::LionConfig config = o.config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(o.config_file);
  const lion::EstimatorMethod method = lion::parseEstimatorMethod(o.method);

  lion::BagReader reader(o.bag, lion::bagReaderOptionsFromConfig(config));

  lion::cli::RunWriter writer(o.out);
  lion::EstimatorCallbacks cb;
  cb.on_odometry = [&](const lion::OdometryOutput& x) { writer.odometry(x); };
  cb.on_keyframe = [&](const lion::KeyframeOutput& x) { writer.keyframe(x); };
  cb.on_observability = [&](const lion::ObservabilityOutput& x) { writer.observability(x); };
  cb.on_health = [&](const lion::HealthOutput& x) { writer.health(x); };
  lion::Estimator estimator(config, method, cb);

  const bool progress = lion::cli::stdoutIsTerminal();
  const auto wall0 = std::chrono::steady_clock::now();
  lion::SensorMessage msg;
  double t0 = -1.0, t_last = 0.0;
  std::size_t scans = 0;
  while (reader.next(msg)) {
    if (t0 < 0.0) t0 = msg.t;
    t_last = msg.t;
    if (o.max_duration > 0.0 && msg.t - t0 > o.max_duration) break;
    switch (msg.kind) {
      case lion::SensorMessage::Kind::kImu: estimator.addImu(msg.imu); break;
      case lion::SensorMessage::Kind::kLidar:
        estimator.addLidar(msg.lidar);
        ++scans;
        if (progress && scans % 10 == 0) {
          std::printf("\r  %8.1f s of data, %zu scans", msg.t - t0, scans);
          std::fflush(stdout);
        }
        break;
      case lion::SensorMessage::Kind::kWheel: estimator.addWheel(msg.wheel); break;
    }
  }
  estimator.finish();
  writer.close();
  if (progress) std::printf("\r%60s\r", "");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const lion::EstimatorSummary s = estimator.summary();
  const double span = t0 < 0.0 ? 0.0 : t_last - t0;
  std::printf("lion run (%s) on %s\n", lion::toString(method), o.bag.c_str());
  std::printf("  data: %.1f s, %zu IMU samples, %zu scans\n", span, s.imu_samples, s.scans);
  std::printf("  keyframes: %zu (%zu without a lidar factor), odometry outputs: %zu\n", s.keyframes,
              s.scans_without_lidar_factor, s.odometry_outputs);
  std::printf("  time: %.2f s wall (%.1fx real time); front-end %.2f ms/scan, back-end %.2f ms/scan\n", wall,
              wall > 0 ? span / wall : 0.0, s.mean_frontend_ms, s.mean_backend_ms);
  std::printf("  final health: %s%s\n", lion::toString(s.final_state),
              s.moving_start ? " (initialized while moving: best-effort gravity)" : "");
  std::printf("  outputs in %s: odometry.tum keyframes.tum observability.csv extrinsics.csv health.csv\n",
              o.out.c_str());
  if (!s.initialized) throw lion::cli::CommandFailure("the estimator never initialized (no or too little IMU data?)");
}

lion::cli::CommandRegistrar reg(40, [](CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand("run", "Run LION (or scan-to-scan) on a ROS1 bag");
  sub->add_option("bag", o->bag, "ROS1 bag with IMU, lidar (and wheel) topics")->required()->check(CLI::ExistingFile);
  sub->add_option("--config", o->config_file, "YAML config (e.g. calibration.yaml from lion simulate)")
      ->check(CLI::ExistingFile);
  sub->add_option("--method", o->method, "lion | scan-to-scan")->check(CLI::IsMember({"lion", "scan-to-scan"}));
  sub->add_option("--out", o->out, "output directory")->required();
  sub->add_option("--duration", o->max_duration, "stop after this many seconds of data (0: all)");
  sub->callback([o] { runEstimator(*o); });
});

}  // namespace
