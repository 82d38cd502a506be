#pragma once
/// The HeRO supervisor (lion::hero::HeroRunner) as a pipeline: the supervised stream on
/// on_odometry / on_supervised, switches on on_switch, and LION's keyframes,
/// observability and health when LION is one of config.hero.sources.
#include "lion/config/lion_config.h"
#include "lion/hero/hero_runner.h"
#include "lion/pipeline/pipeline.h"

namespace lion {

class HeroPipeline final : public OdometryPipeline {
 public:
  /// Throws ConfigError / std::invalid_argument (bad sources).
  HeroPipeline(const LionConfig& config, PipelineSinks sinks);

  PipelineMethod method() const override { return PipelineMethod::kHero; }
  void addImu(const ImuSample& imu) override { runner_.addImu(imu); }
  void addLidar(const LidarScan& scan) override { runner_.addLidar(scan); }
  void addWheel(const WheelSample& wheel) override { runner_.addWheel(wheel); }
  void finish() override { runner_.finish(); }
  /// LION's health (nullopt when LION is not a source).
  std::optional<HealthOutput> health() const override { return runner_.lionHealth(); }
  PipelineSummary summary() const override;

 private:
  hero::HeroRunner runner_;
};

}  // namespace lion
