#pragma once
/// LION and scan-to-scan as pipelines: lion::Estimator (EstimatorMethod kLion /
/// kScanToScan) behind the OdometryPipeline interface.
#include "lion/config/lion_config.h"
#include "lion/estimator/estimator.h"
#include "lion/pipeline/pipeline.h"

namespace lion {

class EstimatorPipeline final : public OdometryPipeline {
 public:
  /// method: kLion or kScanToScan (else std::invalid_argument); throws ConfigError.
  EstimatorPipeline(PipelineMethod method, const LionConfig& config, PipelineSinks sinks);

  PipelineMethod method() const override { return method_; }
  void addImu(const ImuSample& imu) override { estimator_.addImu(imu); }
  void addLidar(const LidarScan& scan) override { estimator_.addLidar(scan); }
  void addWheel(const WheelSample& wheel) override { estimator_.addWheel(wheel); }
  void finish() override { estimator_.finish(); }
  std::optional<HealthOutput> health() const override { return estimator_.health(); }
  PipelineSummary summary() const override;

 private:
  PipelineMethod method_;
  Estimator estimator_;
};

}  // namespace lion
