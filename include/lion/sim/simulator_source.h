#pragma once
/// The simulator's stream as a MessageSource: IMU, lidar and wheel messages in stream order;
/// ground truth goes to a side channel as the stream passes it. An optional filter sees every
/// message first (fault injection: it may modify a message or drop it).
#include <functional>

#include "lion/core/sensor_message.h"
#include "lion/sim/simulator.h"

namespace lion::sim {

struct SimulatorSourceOptions {
  /// Called with every simulator message before it is handed on; false drops it.
  std::function<bool(SimMessage&)> filter;
  /// Ground-truth samples (after the filter), in stream order.
  std::function<void(const GroundTruthSample&)> on_ground_truth;
};

class SimulatorSource : public MessageSource {
 public:
  /// The simulator must outlive the source.
  SimulatorSource(Simulator& simulator, SimulatorSourceOptions options = {});
  bool next(SensorMessage& out) override;

 private:
  Simulator& simulator_;
  SimulatorSourceOptions options_;
  SimMessage m_;
};

}  // namespace lion::sim
