#include "lion/sim/simulator_source.h"

#include <utility>

namespace lion::sim {

SimulatorSource::SimulatorSource(Simulator& simulator, SimulatorSourceOptions options)
    : simulator_(simulator), options_(std::move(options)) {}

bool SimulatorSource::next(SensorMessage& out) {
  while (simulator_.next(m_)) {
    if (options_.filter && !options_.filter(m_)) continue;
    out.t = m_.t;
    switch (m_.kind) {
      case SimMessage::Kind::kImu:
        out.kind = SensorMessage::Kind::kImu;
        out.imu = m_.imu;
        return true;
      case SimMessage::Kind::kLidar:
        out.kind = SensorMessage::Kind::kLidar;
        out.lidar = std::move(m_.lidar);
        return true;
      case SimMessage::Kind::kWheel:
        out.kind = SensorMessage::Kind::kWheel;
        out.wheel = m_.wheel;
        return true;
      case SimMessage::Kind::kGroundTruth:
        if (options_.on_ground_truth) options_.on_ground_truth(m_.ground_truth);
        break;
    }
  }
  return false;
}

}  // namespace lion::sim
