#include "lion/pipeline/wio_pipeline.h"

namespace lion {

WioPipeline::WioPipeline(const LionConfig& config, PipelineSinks sinks)
    : wio_(config.wio, config.imu, config.wheel), on_odometry_(std::move(sinks.on_odometry)) {}

void WioPipeline::addImu(const ImuSample& imu) {
  if (const auto out = wio_.addImu(imu)) {
    ++outputs_;
    if (on_odometry_) on_odometry_(*out);
  }
}

std::optional<HealthOutput> WioPipeline::health() const {
  HealthOutput h;
  h.t = wio_.time();
  h.state = wio_.health();
  return h;
}

PipelineSummary WioPipeline::summary() const {
  PipelineSummary s;
  s.method = PipelineMethod::kWio;
  s.odometry_outputs = outputs_;
  s.wio = WioSummary{wio_.stats(), wio_.initialized(), wio_.health()};
  if (!wio_.initialized()) s.failure = "WIO never initialized (no IMU or wheel data?)";
  return s;
}

}  // namespace lion
