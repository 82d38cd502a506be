#pragma once
/// The one interface of an odometry method: time-ordered IMU, lidar and wheel samples in
/// (addImu / addLidar / addWheel, finish at the end of the data), outputs out through the
/// sinks given at construction. lion run, lion bench, the system tests and lion_node build
/// a pipeline with makePipeline (lion/pipeline/factory.h) and drive it with feed()
/// (lion/pipeline/feed.h). docs/modules/pipeline.md shows how a new method plugs in.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lion/baselines/wio.h"
#include "lion/core/types.h"
#include "lion/estimator/estimator.h"
#include "lion/estimator/outputs.h"
#include "lion/hero/supervisor.h"

namespace lion {

enum class PipelineMethod : std::uint8_t {
  kLion,        ///< LION: GICP + IMU pre-integration in the fixed-lag smoother
  kScanToScan,  ///< the GICP chain alone
  kWio,         ///< wheel-inertial odometry (the WIO baseline)
  kHero,        ///< the HeRO supervisor over the sources of config.hero.sources
};
/// "lion" | "scan-to-scan" | "wio" | "hero".
const char* toString(PipelineMethod m);
/// The inverse of toString; throws std::invalid_argument naming the known methods.
PipelineMethod parsePipelineMethod(const std::string& name);
/// Every method's name, in enum order (for command-line checks).
const std::vector<std::string>& pipelineMethodNames();
/// Whether a method emits keyframes, observability and health (a LION estimator inside).
bool emitsKeyframes(PipelineMethod m);
/// Whether a method emits supervisor switches.
bool emitsSwitches(PipelineMethod m);

/// Where a pipeline's outputs go; empty sinks are skipped. Called on the thread that
/// feeds the pipeline, inside the add* call that produced the output.
struct PipelineSinks {
  /// The method's IMU-rate odometry (HeRO: the supervised stream).
  std::function<void(const OdometryOutput&)> on_odometry;
  /// Smoothed keyframes, observability per scan, health: from the LION estimator inside
  /// (lion, scan-to-scan, and HeRO when LION is one of its sources).
  std::function<void(const KeyframeOutput&)> on_keyframe;
  std::function<void(const ObservabilityOutput&)> on_observability;
  std::function<void(const HealthOutput&)> on_health;
  /// Each LION keyframe's cloud in W (lion, and HeRO when LION is one of its sources).
  std::function<void(const MapCloudOutput&)> on_map_cloud;
  /// HeRO only: each switch of the active source (the first is the start, from "").
  std::function<void(const hero::SwitchRecord&)> on_switch;
  /// HeRO only: the supervised output with the index of its source (also on on_odometry).
  std::function<void(const hero::SupervisedOutput&)> on_supervised;
};

/// The WIO method's totals.
struct WioSummary {
  WioStats stats;
  bool initialized = false;
  HealthState health = HealthState::kInitializing;
};

/// The HeRO supervisor's totals.
struct SupervisorSummary {
  std::size_t switches = 0;                               ///< the start is not a switch
  std::vector<std::pair<std::string, double>> active_s;   ///< per source: seconds active
};

/// Totals over a run, for the summary `lion run` prints.
struct PipelineSummary {
  PipelineMethod method = PipelineMethod::kLion;
  std::size_t odometry_outputs = 0;               ///< calls of on_odometry
  std::optional<EstimatorSummary> estimator;      ///< the LION estimator inside, if any
  std::optional<WioSummary> wio;                  ///< method wio
  std::optional<SupervisorSummary> supervisor;    ///< method hero
  /// Why the run gave no usable output ("" when it did).
  std::string failure;
};

class OdometryPipeline {
 public:
  virtual ~OdometryPipeline() = default;
  OdometryPipeline() = default;
  OdometryPipeline(const OdometryPipeline&) = delete;
  OdometryPipeline& operator=(const OdometryPipeline&) = delete;

  virtual PipelineMethod method() const = 0;
  virtual void addImu(const ImuSample& imu) = 0;
  virtual void addLidar(const LidarScan& scan) = 0;
  virtual void addWheel(const WheelSample& wheel) = 0;
  /// Processes what is still pending at the end of the data.
  virtual void finish() = 0;
  /// The current health of the method (nullopt when it has none to tell).
  virtual std::optional<HealthOutput> health() const = 0;
  virtual PipelineSummary summary() const = 0;
};

}  // namespace lion
