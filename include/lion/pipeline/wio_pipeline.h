#pragma once
/// Wheel-inertial odometry (lion::WheelInertialOdometry) as a pipeline: IMU and wheel
/// samples in, its IMU-rate output on on_odometry; lidar scans are not used.
#include "lion/baselines/wio.h"
#include "lion/config/lion_config.h"
#include "lion/pipeline/pipeline.h"

namespace lion {

class WioPipeline final : public OdometryPipeline {
 public:
  /// Throws ConfigError.
  WioPipeline(const LionConfig& config, PipelineSinks sinks);

  PipelineMethod method() const override { return PipelineMethod::kWio; }
  void addImu(const ImuSample& imu) override;
  void addLidar(const LidarScan&) override {}
  void addWheel(const WheelSample& wheel) override { wio_.addWheel(wheel); }
  void finish() override {}
  /// The filter's state (t: the filter time); no rates or counters.
  std::optional<HealthOutput> health() const override;
  PipelineSummary summary() const override;

 private:
  WheelInertialOdometry wio_;
  std::function<void(const OdometryOutput&)> on_odometry_;
  std::size_t outputs_ = 0;
};

}  // namespace lion
