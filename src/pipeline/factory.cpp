#include "lion/pipeline/factory.h"

#include "lion/pipeline/estimator_pipeline.h"
#include "lion/pipeline/hero_pipeline.h"
#include "lion/pipeline/wio_pipeline.h"

namespace lion {

std::unique_ptr<OdometryPipeline> makePipeline(PipelineMethod method, const LionConfig& config, PipelineSinks sinks) {
  switch (method) {
    case PipelineMethod::kLion:
    case PipelineMethod::kScanToScan: return std::make_unique<EstimatorPipeline>(method, config, std::move(sinks));
    case PipelineMethod::kWio: return std::make_unique<WioPipeline>(config, std::move(sinks));
    case PipelineMethod::kHero: return std::make_unique<HeroPipeline>(config, std::move(sinks));
  }
  throw std::invalid_argument("makePipeline: unknown method");
}

std::unique_ptr<OdometryPipeline> makePipeline(const std::string& method, const LionConfig& config,
                                               PipelineSinks sinks) {
  return makePipeline(parsePipelineMethod(method), config, std::move(sinks));
}

}  // namespace lion
