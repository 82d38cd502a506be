#pragma once
/// Builds the pipeline of a method (lion/pipeline/pipeline.h) from the config.
#include <memory>
#include <string>

#include "lion/config/lion_config.h"
#include "lion/pipeline/pipeline.h"

namespace lion {

/// Throws ConfigError for an invalid config.
std::unique_ptr<OdometryPipeline> makePipeline(PipelineMethod method, const LionConfig& config, PipelineSinks sinks);
/// The method by name; throws std::invalid_argument for an unknown name.
std::unique_ptr<OdometryPipeline> makePipeline(const std::string& method, const LionConfig& config,
                                               PipelineSinks sinks);

}  // namespace lion
