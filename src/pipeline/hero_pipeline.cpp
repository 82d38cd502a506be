#include "lion/pipeline/hero_pipeline.h"

namespace lion {
namespace {

hero::HeroCallbacks heroCallbacks(PipelineSinks sinks) {
  hero::HeroCallbacks cb;
  // LION's own IMU-rate output stays inside: the supervised stream is the odometry.
  cb.lion.on_keyframe = std::move(sinks.on_keyframe);
  cb.lion.on_observability = std::move(sinks.on_observability);
  cb.lion.on_health = std::move(sinks.on_health);
  cb.lion.on_map_cloud = std::move(sinks.on_map_cloud);
  cb.on_switch = std::move(sinks.on_switch);
  if (sinks.on_odometry || sinks.on_supervised) {
    cb.on_odometry = [odometry = std::move(sinks.on_odometry),
                      supervised = std::move(sinks.on_supervised)](const hero::SupervisedOutput& o) {
      if (odometry) odometry(o.odometry);
      if (supervised) supervised(o);
    };
  }
  return cb;
}

}  // namespace

HeroPipeline::HeroPipeline(const LionConfig& config, PipelineSinks sinks) : runner_(config, heroCallbacks(std::move(sinks))) {}

PipelineSummary HeroPipeline::summary() const {
  PipelineSummary s;
  s.method = PipelineMethod::kHero;
  s.odometry_outputs = runner_.outputs();
  s.estimator = runner_.lionSummary();
  const hero::Supervisor& sup = runner_.supervisor();
  SupervisorSummary ss;
  ss.switches = sup.switches().empty() ? 0 : sup.switches().size() - 1;
  for (std::size_t i = 0; i < sup.numSources(); ++i)
    ss.active_s.emplace_back(sup.monitor(static_cast<int>(i)).name(), sup.activeTime()[i]);
  s.supervisor = std::move(ss);
  if (runner_.outputs() == 0) s.failure = "the supervisor produced no output (no source initialized)";
  return s;
}

}  // namespace lion
