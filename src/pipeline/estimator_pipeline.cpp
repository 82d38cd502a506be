#include "lion/pipeline/estimator_pipeline.h"

#include <stdexcept>

namespace lion {
namespace {

EstimatorMethod estimatorMethod(PipelineMethod m) {
  if (m == PipelineMethod::kLion) return EstimatorMethod::kLion;
  if (m == PipelineMethod::kScanToScan) return EstimatorMethod::kScanToScan;
  throw std::invalid_argument(std::string("EstimatorPipeline: '") + toString(m) + "' is not an estimator method");
}

EstimatorCallbacks estimatorCallbacks(PipelineSinks sinks) {
  EstimatorCallbacks cb;
  cb.on_odometry = std::move(sinks.on_odometry);
  cb.on_keyframe = std::move(sinks.on_keyframe);
  cb.on_observability = std::move(sinks.on_observability);
  cb.on_health = std::move(sinks.on_health);
  cb.on_map_cloud = std::move(sinks.on_map_cloud);
  return cb;
}

}  // namespace

EstimatorPipeline::EstimatorPipeline(PipelineMethod method, const LionConfig& config, PipelineSinks sinks)
    : method_(method), estimator_(config, estimatorMethod(method), estimatorCallbacks(std::move(sinks))) {}

PipelineSummary EstimatorPipeline::summary() const {
  PipelineSummary s;
  s.method = method_;
  s.estimator = estimator_.summary();
  s.odometry_outputs = s.estimator->odometry_outputs;
  if (s.estimator->no_imu) {
    s.failure = "no IMU data: LION needs the IMU on imu.topic (--method scan-to-scan runs without one)";
  } else if (!s.estimator->initialized) {
    s.failure = "the estimator never initialized (no or too little IMU data?)";
  }
  return s;
}

}  // namespace lion
