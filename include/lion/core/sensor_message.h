#pragma once
/// One time-stamped sensor message (IMU, lidar or wheel) and the interface of anything that
/// hands out a stream of them: a bag (lion/io/bag_reader.h), the simulator
/// (lion/sim/simulator_source.h), the ROS node's reorder buffer (apps/lion_node). The feed
/// loop (lion/pipeline/feed.h) drains a source into an odometry pipeline.
#include <cstdint>

#include "lion/core/types.h"

namespace lion {

struct SensorMessage {
  enum class Kind : std::uint8_t { kImu, kLidar, kWheel };
  Kind kind = Kind::kImu;
  double t = 0.0;                            ///< stamp used for ordering [s]
  ImuSample imu;                             ///< kind kImu
  LidarScan lidar;                           ///< kind kLidar
  WheelSample wheel;                         ///< kind kWheel
};

/// A stream of sensor messages, in the order they are to be processed.
class MessageSource {
 public:
  virtual ~MessageSource() = default;
  /// The next message; false at the end of the stream. May block (a live source).
  virtual bool next(SensorMessage& out) = 0;
};

}  // namespace lion
