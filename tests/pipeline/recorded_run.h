#pragma once
// A few seconds of a simulated scenario held in memory, and a MessageSource over messages
// in memory: the pipelines and the feed loop see the same input every time.
#include <string>
#include <utility>
#include <vector>

#include "lion/config/lion_config.h"
#include "lion/core/sensor_message.h"
#include "lion/sim/scenario.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"
#include "lion/sim/simulator_source.h"

namespace lion::test {

class VectorSource : public MessageSource {
 public:
  explicit VectorSource(const std::vector<SensorMessage>& messages) : messages_(messages) {}
  bool next(SensorMessage& out) override {
    if (next_ >= messages_.size()) return false;
    out = messages_[next_++];
    return true;
  }
  std::size_t handedOut() const { return next_; }

 private:
  const std::vector<SensorMessage>& messages_;
  std::size_t next_ = 0;
};

struct RecordedRun {
  LionConfig config;                    ///< the simulator's calibration
  std::vector<SensorMessage> messages;
  std::size_t ground_truth = 0;         ///< ground-truth samples passed to the side channel
};

inline RecordedRun recordSimulation(const std::string& scenario, double duration) {
  sim::SimulatorOptions so;
  so.duration = duration;
  sim::Simulator simulator(
      sim::loadScenarioFile(std::string(LION_SOURCE_DIR) + "/config/scenarios/" + scenario + ".yaml"), so);
  RecordedRun run;
  run.config = sim::calibrationConfig(simulator);
  sim::SimulatorSource source(simulator, {{}, [&run](const sim::GroundTruthSample&) { ++run.ground_truth; }});
  SensorMessage m;
  while (source.next(m)) run.messages.push_back(m);
  return run;
}

/// 6 s of arch-coal-mine (2 s at rest, then moving): every method initializes and outputs.
inline const RecordedRun& recordedMine() {
  static const RecordedRun run = recordSimulation("arch-coal-mine", 6.0);
  return run;
}

}  // namespace lion::test
