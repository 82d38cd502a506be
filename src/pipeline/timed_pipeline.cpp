#include "lion/pipeline/timed_pipeline.h"

#include "lion/pipeline/factory.h"

namespace lion {
namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

TimedPipeline::TimedPipeline(PipelineMethod method, const LionConfig& config, PipelineSinks sinks)
    : inner_(makePipeline(method, config, timedSinks(std::move(sinks)))) {}

template <class T>
std::function<void(const T&)> TimedPipeline::untimed(std::function<void(const T&)> sink) {
  if (!sink) return {};
  return [this, sink = std::move(sink)](const T& x) {
    const auto t0 = Clock::now();
    sink(x);
    sink_ms_ += msSince(t0);
  };
}

PipelineSinks TimedPipeline::timedSinks(PipelineSinks sinks) {
  PipelineSinks s;
  s.on_odometry = untimed(std::move(sinks.on_odometry));
  s.on_observability = untimed(std::move(sinks.on_observability));
  s.on_health = untimed(std::move(sinks.on_health));
  s.on_map_cloud = untimed(std::move(sinks.on_map_cloud));
  s.on_switch = untimed(std::move(sinks.on_switch));
  s.on_supervised = untimed(std::move(sinks.on_supervised));
  s.on_keyframe = [this, keyframe = untimed(std::move(sinks.on_keyframe))](const KeyframeOutput& k) {
    scan_done_ = true;
    if (keyframe) keyframe(k);
  };
  return s;
}

template <class F>
double TimedPipeline::timed(F&& call) {
  scan_done_ = false;
  sink_ms_ = 0.0;
  const auto t0 = Clock::now();
  call();
  return msSince(t0) - sink_ms_;
}

bool TimedPipeline::recordScan(double ms) {
  if (!scan_done_) return false;
  timing_.scan_ms.push_back(ms + pending_lidar_ms_);
  pending_lidar_ms_ = 0.0;
  return true;
}

void TimedPipeline::addImu(const ImuSample& imu) {
  const double ms = timed([&] { inner_->addImu(imu); });
  if (!recordScan(ms)) timing_.imu_us.push_back(ms * 1e3);
}

void TimedPipeline::addLidar(const LidarScan& scan) {
  const double ms = timed([&] { inner_->addLidar(scan); });
  if (!recordScan(ms)) pending_lidar_ms_ += ms;  // counted with the scan when it is processed
}

}  // namespace lion
