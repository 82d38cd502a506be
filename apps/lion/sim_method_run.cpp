#include "sim_method_run.h"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "lion/io/tum.h"
#include "lion/pipeline/feed.h"
#include "lion/pipeline/timed_pipeline.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"
#include "lion/sim/simulator_source.h"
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

namespace {
/// The ground-truth side channel of a simulated run: path length, groundtruth.tum, and the
/// resident memory sampled by data time.
class GroundTruthChannel {
 public:
  GroundTruthChannel(const MethodRunOptions& o, MethodRunStats& stats) : stats_(stats), rss_period_(o.rss_sample_period) {
    if (!o.write_ground_truth) return;
    path_ = std::filesystem::path(o.out_dir).parent_path() / "groundtruth.tum";
    out_.open(path_);
    if (!out_) throw std::runtime_error("cannot write " + path_.string());
    out_ << "# t tx ty tz qx qy qz qw  (ground truth: IMU body B in W)\n";
  }
  void add(const sim::GroundTruthSample& g) {
    const Vec3 p = g.T_W_B.translation();
    if (have_) stats_.path_length += (p - last_p_).norm();
    last_p_ = p;
    have_ = true;
    if (out_.is_open()) out_ << formatTumLine(g.t, g.T_W_B) << '\n';
    if (stats_.rss_kb.empty() || g.t >= next_rss_) {
      stats_.rss_kb.emplace_back(g.t, currentRssKb());
      next_rss_ = g.t + rss_period_;
    }
  }
  void close() {
    if (!out_.is_open()) return;
    out_.flush();
    if (!out_) throw std::runtime_error("write error on groundtruth.tum");
  }

 private:
  MethodRunStats& stats_;
  double rss_period_;
  std::filesystem::path path_;
  std::ofstream out_;
  double next_rss_ = 0.0;
  bool have_ = false;
  Vec3 last_p_ = Vec3::Zero();
};
}  // namespace

MethodRunStats runMethodOnSimulation(const sim::Scenario& scenario, const MethodRunOptions& o) {
  const PipelineMethod method = parsePipelineMethod(o.method);
  sim::SimulatorOptions so;
  so.seed = o.seed;
  so.duration = o.duration;
  sim::Simulator simulator(scenario, so);
  LionConfig config = sim::calibrationConfig(simulator);
  if (!o.config_overlay.empty()) overlayConfigFile(config, o.config_overlay);

  RunWriter writer(o.out_dir, method);
  TimedPipeline pipeline(method, config, writer.sinks());
  MethodRunStats stats;
  stats.method = o.method;
  GroundTruthChannel gt(o, stats);
  sim::SimulatorSource source(simulator, {{}, [&gt](const sim::GroundTruthSample& g) { gt.add(g); }});
  FeedOptions fo;
  if (o.on_progress) {
    const double t0 = simulator.startTime(), total = simulator.endTime() - t0;
    fo.on_message = [&o, t0, total, n = std::size_t{0}](const SensorMessage& m) mutable {
      if (++n % 16 == 0) o.on_progress(m.t - t0, total);
    };
  }
  const FeedResult fed = feed(source, pipeline, fo);
  writer.close();
  gt.close();

  const PipelineSummary summary = pipeline.summary();
  stats.scan_ms = pipeline.timing().scan_ms;
  stats.output_us = pipeline.timing().imu_us;
  stats.wall_seconds = fed.wall_seconds;
  stats.data_seconds = fed.imu.span();
  stats.outputs = summary.odometry_outputs;
  stats.switches = summary.supervisor ? summary.supervisor->switches : 0;
  stats.rss_kb.emplace_back(fed.imu.t_last, currentRssKb());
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
