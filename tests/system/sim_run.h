#pragma once
// Runs a pipeline on a simulated scenario in-process (streaming, no bag) with optional
// fault injection, and evaluates the IMU-rate output against the simulator's ground truth.
#include <functional>
#include <string>
#include <vector>

#include "lion/estimator/estimator.h"
#include "lion/eval/evaluate.h"
#include "lion/io/tum.h"
#include "lion/pipeline/factory.h"
#include "lion/pipeline/feed.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"
#include "lion/sim/simulator_source.h"

namespace lion::test {

struct SimRun {
  Trajectory gt, odometry, keyframes;
  std::vector<HealthOutput> health;
  std::vector<ObservabilityOutput> observability;
  std::vector<KeyframeOutput> keyframe_outputs;
  EstimatorSummary summary;
  std::size_t imu_sent = 0;
};

/// Fault injection: return false to drop a message; may modify it.
using Mutator = std::function<bool(sim::SimMessage&)>;

inline sim::Scenario loadTestScenario(const std::string& name) {
  return sim::loadScenarioFile(std::string(LION_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
}

/// Feeds a simulation into a pipeline (lion/pipeline/feed.h), applying the fault injection;
/// collects the ground truth. Returns what was fed.
inline FeedResult streamSimulation(sim::Simulator& simulator, OdometryPipeline& pipeline, const Mutator& mutate,
                                   Trajectory& gt) {
  sim::SimulatorSource source(simulator, {mutate, [&gt](const sim::GroundTruthSample& g) { gt.push_back({g.t, g.T_W_B}); }});
  return feed(source, pipeline);
}

/// method: lion or scan-to-scan (the methods with an EstimatorSummary).
inline SimRun runOnSimulation(const sim::Scenario& scenario, double duration, PipelineMethod method,
                              const std::function<void(LionConfig&)>& tweak = {}, const Mutator& mutate = {},
                              std::uint64_t seed = 1) {
  sim::SimulatorOptions so;
  so.seed = seed;
  so.duration = duration;
  sim::Simulator simulator(scenario, so);
  LionConfig config = sim::calibrationConfig(simulator);
  if (tweak) tweak(config);
  SimRun run;
  PipelineSinks sinks;
  sinks.on_odometry = [&](const OdometryOutput& o) { run.odometry.push_back({o.t, o.T_W_B}); };
  sinks.on_keyframe = [&](const KeyframeOutput& k) {
    run.keyframes.push_back({k.t, k.T_W_B});
    run.keyframe_outputs.push_back(k);
  };
  sinks.on_health = [&](const HealthOutput& h) { run.health.push_back(h); };
  sinks.on_observability = [&](const ObservabilityOutput& o) { run.observability.push_back(o); };
  const auto pipeline = makePipeline(method, config, sinks);
  run.imu_sent = streamSimulation(simulator, *pipeline, mutate, run.gt).imu.messages;
  run.summary = *pipeline->summary().estimator;
  return run;
}

inline EvalResult evaluateRun(const Trajectory& gt, const Trajectory& est) {
  EvalConfig ec;
  return evaluate(gt, est, ec);
}

}  // namespace lion::test
