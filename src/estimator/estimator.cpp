#include "lion/estimator/estimator.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <string>

#include "estimator_impl.h"
#include "lion/core/log_time.h"
#include "lion/imu/imu_limits.h"
#include "lion/imu/imu_noise_config.h"
#include "lion/lidar/deskew.h"

namespace lion {
namespace {
LionConfig validated(LionConfig c) {
  validateConfig(c);
  return c;
}

ImuPropagatorOptions propagatorOptions(const LionConfig& c) {
  ImuPropagatorOptions o;
  o.noise = imuNoiseFromConfig(c.imu);
  o.g_W = Vec3(0.0, 0.0, -c.imu.gravity);
  o.max_dt = ImuGapRule::fromConfig(c.imu).max_interval;
  return o;
}
TimeOffsetEstimatorOptions timeOffsetOptions(const ExtrinsicsConfig& e, double gap) {
  TimeOffsetEstimatorOptions o;
  o.prior = e.time_offset;
  o.prior_sigma = e.time_offset_sigma;
  o.apply_sigma = e.time_offset_apply_sigma;
  o.max_reading_gap = gap;
  return o;
}
}  // namespace

Estimator::Impl::Impl(const LionConfig& c, EstimatorMethod m, EstimatorCallbacks cb)
    : config(validated(c)),
      method(m),
      callbacks(std::move(cb)),
      g_W(0.0, 0.0, -c.imu.gravity),
      // A gap is an interval much longer than the nominal period (but at least 50 ms / 0.25 s).
      imu_guard("IMU", ImuGapRule::fromConfig(c.imu).max_interval),
      // The lidar's period is learned from the stream (a 2 Hz lidar is not one long gap).
      lidar_guard(StreamGuard::learning("lidar", 0.25, 2.5)),
      wheel_guard("wheel", 0.5),
      gicp(c.gicp),
      registration(c.registration, c.gicp.max_correspondence_distance),
      lidar_acceptance(c.lidar_acceptance, c.degeneracy),
      standstill(c.zero_velocity, c.smoother.lidar_covariance_scale),
      wheel_aiding(c.wheel_factor, c.wheel.T_B_wheel.toPose(), c.wheel.speed_scale),
      long_baseline(c.long_baseline, c.lidar.rate, c.smoother.window),
      T_B_L(c.extrinsics.T_B_L.toPose()),
      time_offset(c.extrinsics.time_offset),
      time_offset_estimator(timeOffsetOptions(c.extrinsics, ImuGapRule::fromConfig(c.imu).max_interval)),
      propagator(propagatorOptions(c)),
      monitor(c.health),
      health_log(kNumHealthEvents, LogLimiter(3, 10.0)) {
  imu_noise = imuNoiseFromConfig(c.imu);
  if (c.imu.accel_unit == AccelUnit::kG) accel_scale = kStandardGravity;
  if (c.imu.accel_unit == AccelUnit::kMetersPerSecond2) accel_scale = 1.0;
  if (m == EstimatorMethod::kScanToScan) scan_to_scan = std::make_unique<ScanToScanOdometry>(config);
  if (m == EstimatorMethod::kLion && config.frontend.registration == FrontendRegistration::kScanToMap) {
    local_map = std::make_unique<LocalMap>(config.local_map);
  }
  health.state = HealthState::kInitializing;
  health.event = HealthEvent::kWaitingForImu;
  health.reason = healthReason(health.event);
}

Estimator::Estimator(const LionConfig& config, EstimatorMethod method, EstimatorCallbacks callbacks)
    : impl_(std::make_unique<Impl>(config, method, std::move(callbacks))) {}

Estimator::~Estimator() = default;

void Estimator::addImu(const ImuSample& input) {
  Impl& d = *impl_;
  ImuSample s = input;
  if (d.accel_scale > 0.0 && d.accel_scale != 1.0) s.acc_B *= d.accel_scale;
  if (d.imu_guard.check(s.t, isFinite(s)) != InputVerdict::kAccept) return;
  if (d.summary.imu_samples == 0 && d.summary.scans == 0) d.summary.data_start = s.t;
  if (d.summary.no_imu) {
    // The IMU starts late: LION starts now (the scans before it were dropped and counted).
    spdlog::warn("IMU data from {} on, after {} lidar scans without: LION starts", sinceStartAndStamp(s.t),
                 d.summary.scans_dropped_no_imu);
    d.summary.no_imu = false;
  }
  d.summary.data_end = std::max(d.summary.data_end, s.t);
  if (ImuSaturationRule::fromConfig(d.config.imu).saturated(s)) {
    // A saturated reading is not the motion: not integrated, the samples around it bound a
    // gap that the lidar bridges.
    ++d.summary.imu_saturated;
    d.updateHealth(s.t, HealthState::kWarn, HealthEvent::kImuSaturated);
    return;
  }
  if (d.imu_guard.stats().in_gap) d.updateHealth(s.t, HealthState::kWarn, HealthEvent::kImuGap);
  d.imu.push(s);
  if (d.config.extrinsics.estimate_time_offset) d.time_offset_estimator.addGyro(s.t, s.omega_B);
  ++d.summary.imu_samples;
  if (!d.initialized) {
    d.tryInitialize();
  } else {
    d.emitImuOutput(s);
  }
  d.processReadyScans(false);
}

void Estimator::addLidar(const LidarScan& input) {
  Impl& d = *impl_;
  LidarScan scan = input;
  // Into the IMU clock (t_imu = t_lidar_stamp + time_offset) before anything uses the stamp;
  // the per-point times are relative to it.
  const double time_offset_applied = d.time_offset;
  if (time_offset_applied != 0.0) scan.stamp += time_offset_applied;
  d.checkPointTimes(scan);
  const bool valid = !scan.points.empty();
  const InputVerdict v = d.lidar_guard.check(scan.stamp, valid);
  if (v != InputVerdict::kAccept) {
    // An empty scan is a WARN, unless the estimate is already dead reckoning (an ERROR that stays).
    const bool dead_reckoning = d.initialized && d.monitor.deadReckoning(scan.stamp);
    if (v == InputVerdict::kInvalid && !dead_reckoning) {
      d.updateHealth(scan.stamp, HealthState::kWarn, HealthEvent::kEmptyLidarScan);
    }
    return;
  }
  ++d.summary.scans;
  if (d.summary.scans == 1 && d.summary.imu_samples == 0) d.summary.data_start = scan.stamp;
  d.summary.data_end = std::max(d.summary.data_end, scan.stamp);
  if (d.summary.no_imu) {
    ++d.summary.scans_dropped_no_imu;
    return;  // LION without IMU: reported once, nothing to estimate
  }
  const double t_end = scanEndTime(scan);
  d.pending_scans.push_back({std::move(scan), d.lidar_guard.stats().in_gap, t_end, time_offset_applied});
  // Bound the queue: with no IMU coming, scans must not pile up.
  if (d.pending_scans.size() > 50) {
    if (d.scan_to_scan && d.imu.empty()) {
      if (!d.scan_to_scan->withoutImu()) {
        spdlog::warn("no IMU data after 50 scans: scan-to-scan runs without IMU (constant-velocity guess)");
      }
      d.scan_to_scan->runWithoutImu();
    } else if (d.summary.imu_samples == 0) {
      // LION cannot run without the IMU: say so once and stop.
      spdlog::error("no IMU data after {} lidar scans: LION needs the IMU on imu.topic ('{}'); its scans are dropped "
                    "(--method scan-to-scan runs without an IMU)",
                    d.pending_scans.size(), d.config.imu.topic);
      d.summary.no_imu = true;
      d.summary.scans_dropped_no_imu += d.pending_scans.size();
      d.pending_scans.clear();
      d.updateHealth(scan.stamp, HealthState::kError, HealthEvent::kNoImu);
      return;
    } else {
      ++d.summary.scans_dropped_no_imu;
      if (d.no_imu_log.allow(scan.stamp)) {
        const std::string imu_end =
            d.imu.empty() ? std::string("no IMU sample is buffered") : fmt::format("the IMU data ends at {}", sinceStart(d.imu.latestTime()));
        spdlog::warn("lidar scan at {} dropped: {} and does not reach it{}", sinceStartAndStamp(d.pending_scans.front().scan.stamp),
                     imu_end, d.no_imu_log.suppressedNote());
      }
      d.pending_scans.pop_front();
      d.updateHealth(scan.stamp, HealthState::kError, HealthEvent::kImuBehindLidar);
    }
  }
  if (d.initialized && d.method == EstimatorMethod::kLion && d.monitor.starving(scan.stamp)) {
    d.updateHealth(scan.stamp, HealthState::kError, HealthEvent::kKeyframeStarvation,
                   fmt::format("no keyframe for more than {:.1f} s (health.max_keyframe_interval)",
                               d.config.health.max_keyframe_interval));
  }
  d.processReadyScans(false);
}

void Estimator::addWheel(const WheelSample& w) {
  Impl& d = *impl_;
  const InputVerdict v = d.wheel_guard.check(w.t, isFinite(w));
  if (v == InputVerdict::kAccept && (d.config.wheel_factor.enabled || d.config.zero_velocity.enabled)) {
    d.wheel.push_back(w);
    while (d.wheel.size() > 2 && d.wheel.front().t < w.t - 2.0) d.wheel.pop_front();
  }
}

void Estimator::finish() {
  Impl& d = *impl_;
  if (d.scan_to_scan && d.imu.empty() && !d.pending_scans.empty()) d.scan_to_scan->runWithoutImu();
  d.processReadyScans(true);
  if (d.summary.data_end > d.summary.data_start) d.monitor.finish(d.summary.data_end);
  d.summary.final_state = d.health.state;
  if (!d.finished) d.episodes.finish();
  if (!d.finished && d.config.extrinsics.estimate_time_offset && d.time_offset_estimator.pairs() > 0) {
    d.time_offset_estimator.solve(d.T_B_L.linear());  // with the pairs since the last solve
  }
  d.finished = true;
  d.summary.health_episodes = d.episodes.totals();
}

EstimatorSummary Estimator::summary() const {
  EstimatorSummary s = impl_->summary;
  const std::size_t n = std::max<std::size_t>(1, s.keyframes);
  s.mean_frontend_ms = impl_->frontend_ms_sum / static_cast<double>(n);
  s.mean_backend_ms = impl_->backend_ms_sum / static_cast<double>(n);
  s.final_state = impl_->health.state;
  s.initialized = impl_->initialized;
  s.moving_start = impl_->moving_start;
  s.T_B_L = impl_->T_B_L;
  s.T_B_L_sigma = impl_->T_B_L_sigma;
  if (impl_->local_map) s.map_points = impl_->local_map->size();
  s.extrinsic_online = impl_->method == EstimatorMethod::kLion && impl_->config.extrinsics.estimate_online;
  s.time_offset_online = impl_->method == EstimatorMethod::kLion && impl_->config.extrinsics.estimate_time_offset;
  s.time_offset_applied = impl_->time_offset;
  s.time_offset = impl_->time_offset;
  if (s.time_offset_online) {
    const TimeOffsetEstimate& e = impl_->time_offset_estimator.estimate();
    s.time_offset = e.offset;
    if (e.solved) s.time_offset_sigma = e.sigma;
    s.time_offset_pairs = e.pairs;
    s.time_offset_observed = e.usable;
    s.time_offset_axes = e.axis_offset;
    s.time_offset_axes_sigma = e.axis_sigma;
    s.time_offset_axes_disagree = e.axes_disagree;
    s.time_offset_worse_fit = e.worse_fit;
    s.time_offset_departs = e.departs_from_prior;
  }
  s.health = impl_->monitor.totals();
  s.lidar_gaps = impl_->lidar_guard.stats().gaps;
  s.lidar_period = impl_->lidar_guard.stats().period;
  return s;
}

HealthOutput Estimator::health() const { return impl_->health; }

void Estimator::Impl::checkPointTimes(LidarScan& scan) {
  // A few sweep periods (the learned one, or lidar.rate's before it is known), at least 0.5 s.
  const double period = std::max(lidar_guard.stats().period, 1.0 / config.lidar.rate);
  const double bound = std::max(0.5, 3.0 * period);
  const PointTimeCheck c = sanitizePointTimes(scan, bound);
  if (c.out_of_range == 0) return;
  summary.point_time_bound = bound;
  summary.max_bad_point_time = std::max(summary.max_bad_point_time, c.max_abs_dt);
  if (c.times_ignored) {
    ++summary.scans_bad_times;
    updateHealth(scan.stamp, HealthState::kWarn, HealthEvent::kBadPointTimes,
                 fmt::format("times up to {:.3g} s, beyond +-{:.2f} s: the scan is used without them (a wrong time "
                             "unit or field? lidar.time_field)",
                             c.max_abs_dt, bound));
  } else {
    summary.points_bad_time += c.out_of_range;
    updateHealth(scan.stamp, HealthState::kWarn, HealthEvent::kBadPointTimes,
                 fmt::format("{} point(s) with a time beyond +-{:.2f} s dropped", c.out_of_range, bound));
  }
}

void Estimator::Impl::updateHealth(double t, HealthState state, HealthEvent event, const std::string& detail,
                                   LidarRejection rejection) {
  const auto& is = imu_guard.stats();
  const auto& ls = lidar_guard.stats();
  health.t = t;
  health.imu_rate = is.rate();
  health.lidar_rate = ls.rate();
  health.wheel_rate = wheel_guard.stats().rate();
  health.imu_max_gap = is.max_gap;
  health.lidar_max_gap = ls.max_gap;
  health.imu_dropped = is.duplicates + is.out_of_order + is.invalid;
  health.lidar_dropped = ls.duplicates + ls.out_of_order + ls.invalid;
  std::string reason = healthReason(event, detail);
  // The detail (inlier count, initializer message) counts as a change too.
  const bool changed = health.state != state || health.event != event || health.reason != reason;
  health.state = state;
  health.event = event;
  health.lidar_rejection = rejection;
  health.reason = std::move(reason);
  // The scan-level states are logged as stretches (HealthEpisodes, in reportHealth).
  if (changed && state != HealthState::kOk && !isScanEpisodeEvent(event)) {
    LogLimiter& lim = health_log[static_cast<std::size_t>(event)];
    if (lim.allow(t)) {
      spdlog::warn("health {} at {}: {}{}", toString(state), sinceStartAndStamp(t), health.reason, lim.suppressedNote());
    }
  }
  if (changed && callbacks.on_health) callbacks.on_health(health);
}

}  // namespace lion
