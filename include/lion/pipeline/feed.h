#pragma once
/// The one loop that drains a MessageSource (lion/core/sensor_message.h) into an
/// OdometryPipeline: each message goes to addImu / addLidar / addWheel in the order the
/// source hands it out, and finish() follows the end of the source. The first message's
/// stamp becomes the origin of the log lines' time (setLogTimeOrigin, lion/core/log_time.h).
#include <cstddef>
#include <exception>
#include <functional>

#include "lion/core/sensor_message.h"
#include "lion/pipeline/pipeline.h"

namespace lion {

/// Messages of one kind (or of all) handed to the pipeline.
struct StreamCount {
  std::size_t messages = 0;
  double t_first = 0.0, t_last = 0.0;   ///< stamps of the first and the last [s]
  /// t_last - t_first; 0 without messages.
  double span() const { return messages > 0 ? t_last - t_first : 0.0; }
};

struct FeedResult {
  StreamCount all, imu, lidar, wheel;
  double wall_seconds = 0.0;            ///< the whole loop, finish() included
  bool reached_max_duration = false;    ///< stopped by FeedOptions::max_duration
  bool stopped = false;                 ///< stopped by FeedOptions::stop_requested
  std::size_t errors = 0;               ///< messages whose processing threw (FeedOptions::on_error)
};

struct FeedOptions {
  /// Stop at the first message stamped more than this after the first one [s] (0: all).
  double max_duration = 0.0;
  /// Call pipeline.finish() when the source ends (false for a live source that ends on
  /// shutdown: what is pending is dropped).
  bool finish = true;
  /// Polled after each message (e.g. a flag a signal handler sets): when it returns true the
  /// loop stops there, after the current message, and finish() runs as at the end of the
  /// source, so the outputs end at the last message handed in.
  std::function<bool()> stop_requested;
  /// Called with each message just before the pipeline gets it.
  std::function<void(const SensorMessage&)> on_message;
  /// Called after each lidar scan the pipeline got, with the counts so far (progress).
  std::function<void(const FeedResult&)> on_scan;
  /// When set, an exception thrown by on_message or the pipeline on one message is handed
  /// here and the loop goes on with the next message; when empty, it propagates.
  std::function<void(const SensorMessage&, const std::exception&)> on_error;
};

FeedResult feed(MessageSource& source, OdometryPipeline& pipeline, const FeedOptions& options = {});

}  // namespace lion
