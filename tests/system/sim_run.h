#pragma once
// Runs the estimator on a simulated scenario in-process (streaming, no bag) with optional
// fault injection, and evaluates the IMU-rate output against the simulator's ground truth.
#include <functional>
#include <string>
#include <vector>

#include "lion/estimator/estimator.h"
#include "lion/eval/evaluate.h"
#include "lion/io/tum.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"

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

/// Streams a simulation into a consumer with addImu / addLidar / addWheel / finish (the
/// Estimator, the HeroRunner), applying the fault injection; collects the ground truth and
/// counts the IMU samples sent.
template <class Consumer>
void streamSimulation(sim::Simulator& simulator, Consumer& consumer, const Mutator& mutate, Trajectory& gt,
                      std::size_t& imu_sent) {
  sim::SimMessage m;
  while (simulator.next(m)) {
    if (mutate && !mutate(m)) continue;
    switch (m.kind) {
      case sim::SimMessage::Kind::kImu:
        consumer.addImu(m.imu);
        ++imu_sent;
        break;
      case sim::SimMessage::Kind::kLidar: consumer.addLidar(m.lidar); break;
      case sim::SimMessage::Kind::kWheel: consumer.addWheel(m.wheel); break;
      case sim::SimMessage::Kind::kGroundTruth: gt.push_back({m.ground_truth.t, m.ground_truth.T_W_B}); break;
    }
  }
  consumer.finish();
}

inline SimRun runOnSimulation(const sim::Scenario& scenario, double duration, EstimatorMethod method,
                              const std::function<void(LionConfig&)>& tweak = {}, const Mutator& mutate = {},
                              std::uint64_t seed = 1) {
  sim::SimulatorOptions so;
  so.seed = seed;
  so.duration = duration;
  sim::Simulator simulator(scenario, so);
  LionConfig config = sim::calibrationConfig(simulator);
  if (tweak) tweak(config);
  SimRun run;
  EstimatorCallbacks cb;
  cb.on_odometry = [&](const OdometryOutput& o) { run.odometry.push_back({o.t, o.T_W_B}); };
  cb.on_keyframe = [&](const KeyframeOutput& k) {
    run.keyframes.push_back({k.t, k.T_W_B});
    run.keyframe_outputs.push_back(k);
  };
  cb.on_health = [&](const HealthOutput& h) { run.health.push_back(h); };
  cb.on_observability = [&](const ObservabilityOutput& o) { run.observability.push_back(o); };
  Estimator estimator(config, method, cb);
  streamSimulation(simulator, estimator, mutate, run.gt, run.imu_sent);
  run.summary = estimator.summary();
  return run;
}

inline EvalResult evaluateRun(const Trajectory& gt, const Trajectory& est) {
  EvalConfig ec;
  return evaluate(gt, est, ec);
}

}  // namespace lion::test
