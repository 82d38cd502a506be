// EstimatorMethod::kScanToScan: the scans go through ScanToScanOdometry (scan_to_scan.h);
// the estimator keeps the counters and emits its outputs at the scan rate.
#include <chrono>

#include "estimator_impl.h"

namespace lion {

void Estimator::Impl::processScanToScan(const LidarScan& scan, double t_end) {
  const auto t_start = Clock::now();
  const ScanToScanOdometry::Step step = scan_to_scan->process(scan, t_end, imu, init);
  if (step.first && scan_to_scan->withoutImu()) initialized = true;
  imu.dropBefore(t_end - 0.5);
  ++summary.keyframes;
  if (!step.first && !step.used) ++summary.scans_without_lidar_factor;
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t_start).count();
  frontend_ms_sum += ms;
  health.scans_processed = summary.keyframes;
  health.scans_without_lidar_factor = summary.scans_without_lidar_factor;
  health.kappa = step.observability.kappa;
  health.gicp_ms = ms;
  health.smoother_ms = 0.0;

  if (step.matched) countRegistration(step.outcome);

  OdometryOutput out = step.odometry;
  const bool ok = step.used || step.first;
  if (checkRunHealth(t_end, ok, out.v_W)) {
    out.health = health.state;  // dead reckoning or implausible motion
  } else {
    updateHealth(t_end, out.health, ok ? HealthEvent::kNone : HealthEvent::kScanToScanGicpRejected);
  }
  ++summary.odometry_outputs;
  if (callbacks.on_odometry) callbacks.on_odometry(out);
  if (callbacks.on_observability && !step.first) callbacks.on_observability(step.observability);
  if (callbacks.on_keyframe) callbacks.on_keyframe({t_end, out.T_W_B, out.v_W, init.bias, T_B_L, step.used});
  if (callbacks.on_health) callbacks.on_health(health);
}

}  // namespace lion
