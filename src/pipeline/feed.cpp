#include "lion/pipeline/feed.h"

#include <chrono>

#include "lion/core/log_time.h"

namespace lion {
namespace {

void count(StreamCount& c, double t) {
  if (c.messages == 0) c.t_first = t;
  c.t_last = t;
  ++c.messages;
}

StreamCount& countOf(FeedResult& r, SensorMessage::Kind kind) {
  switch (kind) {
    case SensorMessage::Kind::kImu: return r.imu;
    case SensorMessage::Kind::kLidar: return r.lidar;
    case SensorMessage::Kind::kWheel: return r.wheel;
  }
  return r.imu;
}

void dispatch(const SensorMessage& msg, OdometryPipeline& pipeline, const FeedOptions& options) {
  if (options.on_message) options.on_message(msg);
  switch (msg.kind) {
    case SensorMessage::Kind::kImu: pipeline.addImu(msg.imu); break;
    case SensorMessage::Kind::kLidar: pipeline.addLidar(msg.lidar); break;
    case SensorMessage::Kind::kWheel: pipeline.addWheel(msg.wheel); break;
  }
}

}  // namespace

FeedResult feed(MessageSource& source, OdometryPipeline& pipeline, const FeedOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  FeedResult r;
  SensorMessage msg;
  const auto stopRequested = [&options] { return options.stop_requested && options.stop_requested(); };
  while (!(r.stopped = stopRequested()) && source.next(msg)) {
    if (options.max_duration > 0.0 && r.all.messages > 0 && msg.t - r.all.t_first > options.max_duration) {
      r.reached_max_duration = true;
      break;
    }
    if (r.all.messages == 0) setLogTimeOrigin(msg.t);  // the log lines' "0 s" (lion/core/log_time.h)
    count(r.all, msg.t);
    count(countOf(r, msg.kind), msg.t);
    if (options.on_error) {
      try {
        dispatch(msg, pipeline, options);
      } catch (const std::exception& e) {
        ++r.errors;
        options.on_error(msg, e);
      }
    } else {
      dispatch(msg, pipeline, options);
    }
    if (msg.kind == SensorMessage::Kind::kLidar && options.on_scan) options.on_scan(r);
  }
  if (options.finish) pipeline.finish();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace lion
