#include "sim_method_run.h"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "lion/baselines/wio.h"
#include "lion/estimator/estimator.h"
#include "lion/hero/hero_runner.h"
#include "lion/io/tum.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"
#include "run_writer.h"

namespace lion::cli {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

namespace {
long statusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k = key;
  while (std::getline(in, line)) {
    if (line.compare(0, k.size(), k) == 0) return std::atol(line.c_str() + k.size());
  }
  return 0;
}

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// The method behind one interface, with the per-call timing.
class TimedMethod {
 public:
  TimedMethod(const std::string& method, const LionConfig& config, RunWriter& writer) : writer_(writer) {
    if (method == "wio") {
      wio_ = std::make_unique<WheelInertialOdometry>(config.wio, config.imu, config.wheel);
    } else if (method == "hero") {
      hero::HeroCallbacks cb;
      cb.lion = callbacks(false);
      cb.on_odometry = [this](const hero::SupervisedOutput& o) {
        write([&] { writer_.odometry(o.odometry); });
        ++outputs_;
      };
      cb.on_switch = [this](const hero::SwitchRecord& r) {
        write([&] { writer_.switchEvent(r.t, r.from, r.to, r.reason); });
        ++switches_;
      };
      writer_.enableSwitches();
      hero_ = std::make_unique<hero::HeroRunner>(config, cb);
    } else {
      estimator_ = std::make_unique<Estimator>(config, parseEstimatorMethod(method), callbacks(true));
    }
  }

  void addImu(const ImuSample& s, MethodRunStats& stats) {
    const double ms = timed([&] {
      if (wio_) {
        if (const auto o = wio_->addImu(s)) {
          write([&] { writer_.odometry(*o); });
          ++outputs_;
        }
      } else if (hero_) {
        hero_->addImu(s);
      } else {
        estimator_->addImu(s);
      }
    });
    if (!recordScan(ms, stats)) stats.output_us.push_back(ms * 1e3);
  }
  void addLidar(const LidarScan& scan, MethodRunStats& stats) {
    if (wio_) return;
    const double ms = timed([&] {
      if (hero_) {
        hero_->addLidar(scan);
      } else {
        estimator_->addLidar(scan);
      }
    });
    if (!recordScan(ms, stats)) pending_lidar_ms_ += ms;  // counted with the scan when it is processed
  }
  void addWheel(const WheelSample& w) {
    if (wio_) wio_->addWheel(w);
    if (hero_) hero_->addWheel(w);
    if (estimator_) estimator_->addWheel(w);
  }
  void finish() {
    if (hero_) hero_->finish();
    if (estimator_) estimator_->finish();
  }
  std::size_t outputs() const { return outputs_; }
  std::size_t switches() const { return switches_ > 0 ? switches_ - 1 : 0; }  // the start is not a switch

 private:
  EstimatorCallbacks callbacks(bool odometry) {
    EstimatorCallbacks cb;
    if (odometry) {
      cb.on_odometry = [this](const OdometryOutput& o) {
        write([&] { writer_.odometry(o); });
        ++outputs_;
      };
    }
    cb.on_keyframe = [this](const KeyframeOutput& k) {
      write([&] { writer_.keyframe(k); });
      scan_done_ = true;
    };
    cb.on_observability = [this](const ObservabilityOutput& o) { write([&] { writer_.observability(o); }); };
    cb.on_health = [this](const HealthOutput& h) { write([&] { writer_.health(h); }); };
    return cb;
  }

  /// A file write inside a timed call: its time is not the method's.
  template <class F>
  void write(F&& f) {
    const auto t0 = Clock::now();
    f();
    writer_ms_ += msSince(t0);
  }
  /// Wall time of one call into the method [ms], file writing excluded.
  template <class F>
  double timed(F&& f) {
    scan_done_ = false;
    writer_ms_ = 0.0;
    const auto t0 = Clock::now();
    f();
    return msSince(t0) - writer_ms_;
  }
  /// When the call processed a scan: records it (with the lidar hand-in time still
  /// pending) and returns true.
  bool recordScan(double ms, MethodRunStats& stats) {
    if (!scan_done_) return false;
    stats.scan_ms.push_back(ms + pending_lidar_ms_);
    pending_lidar_ms_ = 0.0;
    return true;
  }

  RunWriter& writer_;
  std::unique_ptr<WheelInertialOdometry> wio_;
  std::unique_ptr<hero::HeroRunner> hero_;
  std::unique_ptr<Estimator> estimator_;
  bool scan_done_ = false;
  double pending_lidar_ms_ = 0.0;
  double writer_ms_ = 0.0;  ///< time spent writing files inside the current call
  std::size_t outputs_ = 0, switches_ = 0;
};
}  // namespace

long currentRssKb() { return statusKb("VmRSS:"); }
long peakRssKb() { return statusKb("VmHWM:"); }

void MethodRunStats::summarize() {
  scans = scan_ms.size();
  scan_ms_median = quantile(scan_ms, 0.5);
  scan_ms_p90 = quantile(scan_ms, 0.9);
  scan_ms_max = scan_ms.empty() ? 0.0 : *std::max_element(scan_ms.begin(), scan_ms.end());
  output_us_median = quantile(output_us, 0.5);
}

MethodRunStats runMethodOnSimulation(const sim::Scenario& scenario, const MethodRunOptions& o) {
  sim::SimulatorOptions so;
  so.seed = o.seed;
  so.duration = o.duration;
  sim::Simulator simulator(scenario, so);
  LionConfig config = sim::calibrationConfig(simulator);
  if (!o.config_overlay.empty()) overlayConfigFile(config, o.config_overlay);

  const bool estimator_files = o.method != "wio";
  RunWriter writer(o.out_dir, estimator_files);
  TimedMethod method(o.method, config, writer);
  std::ofstream gt_out;
  if (o.write_ground_truth) {
    const auto path = std::filesystem::path(o.out_dir).parent_path() / "groundtruth.tum";
    gt_out.open(path);
    if (!gt_out) throw std::runtime_error("cannot write " + path.string());
    gt_out << "# t tx ty tz qx qy qz qw  (ground truth: IMU body B in W)\n";
  }

  MethodRunStats stats;
  stats.method = o.method;
  const auto wall0 = Clock::now();
  double next_rss = 0.0, t0 = -1.0, t_last = 0.0;
  bool have_gt = false;
  Vec3 last_p = Vec3::Zero();
  sim::SimMessage m;
  while (simulator.next(m)) {
    switch (m.kind) {
      case sim::SimMessage::Kind::kImu:
        if (t0 < 0.0) t0 = m.imu.t;
        t_last = m.imu.t;
        method.addImu(m.imu, stats);
        break;
      case sim::SimMessage::Kind::kLidar: method.addLidar(m.lidar, stats); break;
      case sim::SimMessage::Kind::kWheel: method.addWheel(m.wheel); break;
      case sim::SimMessage::Kind::kGroundTruth: {
        const Vec3 p = m.ground_truth.T_W_B.translation();
        if (have_gt) stats.path_length += (p - last_p).norm();
        last_p = p;
        have_gt = true;
        if (gt_out.is_open()) gt_out << formatTumLine(m.ground_truth.t, m.ground_truth.T_W_B) << '\n';
        if (stats.rss_kb.empty() || m.ground_truth.t >= next_rss) {
          stats.rss_kb.emplace_back(m.ground_truth.t, currentRssKb());
          next_rss = m.ground_truth.t + o.rss_sample_period;
        }
        break;
      }
    }
  }
  method.finish();
  writer.close();
  if (gt_out.is_open()) {
    gt_out.flush();
    if (!gt_out) throw std::runtime_error("write error on groundtruth.tum");
  }
  stats.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  stats.data_seconds = t0 < 0.0 ? 0.0 : t_last - t0;
  stats.outputs = method.outputs();
  stats.switches = method.switches();
  stats.rss_kb.emplace_back(t_last, currentRssKb());
  stats.peak_rss_kb = peakRssKb();
  stats.summarize();
  if (stats.outputs == 0) throw std::runtime_error(o.method + " produced no output on " + scenario.name);
  writeStats(stats, (std::filesystem::path(o.out_dir) / "stats.yaml").string());
  return stats;
}

void writeStats(const MethodRunStats& s, const std::string& path) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "method" << YAML::Value << s.method;
  e << YAML::Key << "data_seconds" << YAML::Value << s.data_seconds;
  e << YAML::Key << "wall_seconds" << YAML::Value << s.wall_seconds;
  e << YAML::Key << "path_length" << YAML::Value << s.path_length;
  e << YAML::Key << "outputs" << YAML::Value << s.outputs;
  e << YAML::Key << "switches" << YAML::Value << s.switches;
  e << YAML::Key << "scans" << YAML::Value << s.scans;
  e << YAML::Key << "scan_ms_median" << YAML::Value << s.scan_ms_median;
  e << YAML::Key << "scan_ms_p90" << YAML::Value << s.scan_ms_p90;
  e << YAML::Key << "scan_ms_max" << YAML::Value << s.scan_ms_max;
  e << YAML::Key << "output_us_median" << YAML::Value << s.output_us_median;
  e << YAML::Key << "peak_rss_kb" << YAML::Value << s.peak_rss_kb;
  e << YAML::Key << "rss_kb" << YAML::Value << YAML::BeginSeq;
  for (const auto& [t, kb] : s.rss_kb) e << YAML::Flow << YAML::BeginSeq << t << kb << YAML::EndSeq;
  e << YAML::EndSeq << YAML::EndMap;
  std::ofstream out(path);
  out << e.c_str() << '\n';
  if (!out) throw std::runtime_error("cannot write " + path);
}

MethodRunStats readStats(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("cannot read " + path + ": " + e.what());
  }
  MethodRunStats s;
  try {
    s.method = n["method"].as<std::string>();
    s.data_seconds = n["data_seconds"].as<double>();
    s.wall_seconds = n["wall_seconds"].as<double>();
    s.path_length = n["path_length"].as<double>();
    s.outputs = n["outputs"].as<std::size_t>();
    s.switches = n["switches"].as<std::size_t>();
    s.scans = n["scans"].as<std::size_t>();
    s.scan_ms_median = n["scan_ms_median"].as<double>();
    s.scan_ms_p90 = n["scan_ms_p90"].as<double>();
    s.scan_ms_max = n["scan_ms_max"].as<double>();
    s.output_us_median = n["output_us_median"].as<double>();
    s.peak_rss_kb = n["peak_rss_kb"].as<long>();
    for (const auto& r : n["rss_kb"]) s.rss_kb.emplace_back(r[0].as<double>(), r[1].as<long>());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("malformed stats file " + path + ": " + e.what());
  }
  return s;
}

}  // namespace lion::cli
