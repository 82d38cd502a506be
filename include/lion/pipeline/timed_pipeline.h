#pragma once
/// A pipeline that times every call into the method it wraps, for `lion bench pipeline`:
/// the wall time of each call that processed a scan (it emitted a keyframe: deskew,
/// downsampling, covariances, GICP, smoother, marginalization), with the time of handing
/// in that scan added, and of each IMU call that processed none. Time spent in the sinks
/// (file writing) is not counted. The wrapped method gets the same calls with the same
/// data as it would unwrapped.
#include <chrono>
#include <memory>
#include <vector>

#include "lion/config/lion_config.h"
#include "lion/pipeline/pipeline.h"

namespace lion {

struct PipelineTiming {
  std::vector<double> scan_ms;   ///< per processed scan [ms]
  std::vector<double> imu_us;    ///< per IMU call that processed no scan [us]
};

class TimedPipeline final : public OdometryPipeline {
 public:
  /// Builds the method through makePipeline; throws as it does.
  TimedPipeline(PipelineMethod method, const LionConfig& config, PipelineSinks sinks);

  PipelineMethod method() const override { return inner_->method(); }
  void addImu(const ImuSample& imu) override;
  void addLidar(const LidarScan& scan) override;
  void addWheel(const WheelSample& wheel) override { inner_->addWheel(wheel); }
  void finish() override { inner_->finish(); }
  std::optional<HealthOutput> health() const override { return inner_->health(); }
  PipelineSummary summary() const override { return inner_->summary(); }

  const PipelineTiming& timing() const { return timing_; }

 private:
  using Clock = std::chrono::steady_clock;
  PipelineSinks timedSinks(PipelineSinks sinks);
  template <class T>
  std::function<void(const T&)> untimed(std::function<void(const T&)> sink);
  /// Wall time of one call into the method [ms], the sinks' time excluded.
  template <class F>
  double timed(F&& call);
  /// When the call processed a scan: records it (with the pending hand-in time) and returns true.
  bool recordScan(double ms);

  PipelineTiming timing_;
  bool scan_done_ = false;          ///< the current call emitted a keyframe
  double pending_lidar_ms_ = 0.0;   ///< hand-in time of scans not processed yet
  double sink_ms_ = 0.0;            ///< time spent in the sinks during the current call
  std::unique_ptr<OdometryPipeline> inner_;
};

}  // namespace lion
