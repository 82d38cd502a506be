// lion run BAG [--config FILE] [--method lion|scan-to-scan|wio|hero] --out DIR
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "command.h"
#include "lion/config/lion_config.h"
#include "lion/baselines/wio.h"
#include "lion/estimator/estimator.h"
#include "lion/hero/hero_runner.h"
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

/// Feeds the bag to a consumer with addImu / addLidar / addWheel / finish; returns the
/// data span [s] and the wall time [s].
template <class Consumer>
std::pair<double, double> feedBag(lion::BagReader& reader, Consumer& consumer, double max_duration) {
  const bool progress = lion::cli::stdoutIsTerminal();
  const auto wall0 = std::chrono::steady_clock::now();
  lion::SensorMessage msg;
  double t0 = -1.0, t_last = 0.0;
  std::size_t scans = 0;
  while (reader.next(msg)) {
    if (t0 < 0.0) t0 = msg.t;
    if (max_duration > 0.0 && msg.t - t0 > max_duration) break;
    t_last = msg.t;
    switch (msg.kind) {
      case lion::SensorMessage::Kind::kImu: consumer.addImu(msg.imu); break;
      case lion::SensorMessage::Kind::kLidar:
        consumer.addLidar(msg.lidar);
        ++scans;
        if (progress && scans % 10 == 0) {
          std::printf("\r  %8.1f s of data, %zu scans", msg.t - t0, scans);
          std::fflush(stdout);
        }
        break;
      case lion::SensorMessage::Kind::kWheel: consumer.addWheel(msg.wheel); break;
    }
  }
  consumer.finish();
  if (progress) std::printf("\r%60s\r", "");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return {t0 < 0.0 ? 0.0 : t_last - t0, wall};
}

void printEstimatorSummary(const lion::EstimatorSummary& s, double span, double wall) {
  std::printf("  data: %.1f s, %zu IMU samples, %zu scans\n", span, s.imu_samples, s.scans);
  std::printf("  keyframes: %zu (%zu without a lidar factor, %zu standing still), odometry outputs: %zu\n", s.keyframes,
              s.scans_without_lidar_factor, s.scans_standstill, s.odometry_outputs);
  if (s.wheel_factors > 0 || s.wheel_factors_gated > 0) {
    std::printf("  wheel factors: %zu (%zu skipped: wheels disagree with the IMU)\n", s.wheel_factors,
                s.wheel_factors_gated);
  }
  if (s.long_baseline_factors > 0 || s.long_baseline_rejected > 0) {
    std::printf("  long-baseline lidar factors: %zu (%zu rejected by the GICP checks)\n", s.long_baseline_factors,
                s.long_baseline_rejected);
  }
  std::printf("  time: %.2f s wall (%.1fx real time); front-end %.2f ms/scan, back-end %.2f ms/scan\n", wall,
              wall > 0 ? span / wall : 0.0, s.mean_frontend_ms, s.mean_backend_ms);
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
  std::printf("  final health: %s%s\n", lion::toString(s.final_state),
              s.moving_start ? " (initialized while moving: best-effort gravity)" : "");
}

lion::EstimatorCallbacks writerCallbacks(lion::cli::RunWriter& writer, bool odometry) {
  lion::EstimatorCallbacks cb;
  if (odometry) cb.on_odometry = [&writer](const lion::OdometryOutput& x) { writer.odometry(x); };
  cb.on_keyframe = [&writer](const lion::KeyframeOutput& x) { writer.keyframe(x); };
  cb.on_observability = [&writer](const lion::ObservabilityOutput& x) { writer.observability(x); };
  cb.on_health = [&writer](const lion::HealthOutput& x) { writer.health(x); };
  return cb;
}

void runEstimator(const RunOptions& o, const lion::LionConfig& config, lion::BagReader& reader) {
  const lion::EstimatorMethod method = lion::parseEstimatorMethod(o.method);
  lion::cli::RunWriter writer(o.out);
  lion::Estimator estimator(config, method, writerCallbacks(writer, true));
  const auto [span, wall] = feedBag(reader, estimator, o.max_duration);
  writer.close();
  const lion::EstimatorSummary s = estimator.summary();
  std::printf("lion run (%s) on %s\n", lion::toString(method), o.bag.c_str());
  printEstimatorSummary(s, span, wall);
  std::printf("  outputs in %s: odometry.tum keyframes.tum observability.csv extrinsics.csv states.csv health.csv\n",
              o.out.c_str());
  if (!s.initialized) throw lion::cli::CommandFailure("the estimator never initialized (no or too little IMU data?)");
}

/// WIO as a consumer of the bag stream.
struct WioRun {
  lion::WheelInertialOdometry wio;
  lion::cli::RunWriter& writer;
  std::size_t outputs = 0;
  void addImu(const lion::ImuSample& s) {
    if (const auto out = wio.addImu(s)) {
      writer.odometry(*out);
      ++outputs;
    }
  }
  void addLidar(const lion::LidarScan&) {}
  void addWheel(const lion::WheelSample& w) { wio.addWheel(w); }
  void finish() {}
};

void runWio(const RunOptions& o, const lion::LionConfig& config, lion::BagReader& reader) {
  lion::cli::RunWriter writer(o.out, false);
  WioRun run{lion::WheelInertialOdometry(config.wio, config.imu, config.wheel), writer};
  const auto [span, wall] = feedBag(reader, run, o.max_duration);
  writer.close();
  const lion::WioStats& st = run.wio.stats();
  std::printf("lion run (wio) on %s\n", o.bag.c_str());
  std::printf("  data: %.1f s, %zu IMU samples used (%zu dropped, %zu gaps), %zu wheel samples used (%zu dropped)\n",
              span, st.imu_used, st.imu_dropped, st.imu_gaps, st.wheel_used, st.wheel_dropped);
  std::printf("  odometry outputs: %zu, restarts: %zu, %s start\n", run.outputs, st.restarts,
              st.static_start ? "static" : "moving");
  std::printf("  time: %.2f s wall (%.1fx real time)\n", wall, wall > 0 ? span / wall : 0.0);
  std::printf("  final health: %s\n", lion::toString(run.wio.health()));
  std::printf("  outputs in %s: odometry.tum\n", o.out.c_str());
  if (!run.wio.initialized()) throw lion::cli::CommandFailure("WIO never initialized (no IMU or wheel data?)");
}

void runHero(const RunOptions& o, const lion::LionConfig& config, lion::BagReader& reader) {
  lion::cli::RunWriter writer(o.out);
  writer.enableSwitches();
  lion::hero::HeroCallbacks cb;
  cb.lion = writerCallbacks(writer, false);
  cb.on_odometry = [&writer](const lion::hero::SupervisedOutput& x) { writer.odometry(x.odometry); };
  cb.on_switch = [&writer](const lion::hero::SwitchRecord& r) { writer.switchEvent(r.t, r.from, r.to, r.reason); };
  lion::hero::HeroRunner hero(config, cb);
  const auto [span, wall] = feedBag(reader, hero, o.max_duration);
  writer.close();
  std::printf("lion run (hero: %s) on %s\n", config.hero.sources.size() > 1 ? "supervised sources" : "one source",
              o.bag.c_str());
  if (const auto s = hero.lionSummary()) printEstimatorSummary(*s, span, wall);
  const auto& sup = hero.supervisor();
  std::printf("  supervised outputs: %zu, switches: %zu\n", hero.outputs(),
              sup.switches().empty() ? 0 : sup.switches().size() - 1);
  for (std::size_t i = 0; i < sup.numSources(); ++i)
    std::printf("  %-5s active %.1f s\n", sup.monitor(static_cast<int>(i)).name().c_str(), sup.activeTime()[i]);
  std::printf("  outputs in %s: odometry.tum (supervised) switches.csv keyframes.tum observability.csv extrinsics.csv states.csv "
              "health.csv (LION)\n",
              o.out.c_str());
  if (hero.outputs() == 0) throw lion::cli::CommandFailure("the supervisor produced no output (no source initialized)");
}

void run(const RunOptions& o) {
  const lion::LionConfig config = o.config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(o.config_file);
  lion::BagReader reader(o.bag, lion::bagReaderOptionsFromConfig(config));
  if (o.method == "wio") {
    runWio(o, config, reader);
  } else if (o.method == "hero") {
    runHero(o, config, reader);
  } else {
    runEstimator(o, config, reader);
  }
}

lion::cli::CommandRegistrar reg(40, [](CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand("run", "Run LION (or scan-to-scan, WIO, the HeRO supervisor) on a ROS1 bag");
  sub->add_option("bag", o->bag, "ROS1 bag with IMU, lidar (and wheel) topics")->required()->check(CLI::ExistingFile);
  sub->add_option("--config", o->config_file, "YAML config (e.g. calibration.yaml from lion simulate)")
      ->check(CLI::ExistingFile);
  sub->add_option("--method", o->method, "lion | scan-to-scan | wio | hero")
      ->check(CLI::IsMember({"lion", "scan-to-scan", "wio", "hero"}));
  sub->add_option("--out", o->out, "output directory")->required();
  sub->add_option("--duration", o->max_duration, "stop after this many seconds of data (0: all)");
  sub->callback([o] { run(*o); });
});

}  // namespace
