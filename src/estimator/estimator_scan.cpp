// LION's keyframes: one lidar scan passes a chain of stages (docs/modules/estimator.md),
// each reading and filling the ScanFrame:
//   predict -> preprocess -> measureLidar -> observe -> aidWithWheels -> linkLongBaseline
//   -> smooth (with divergence recovery) -> keepForNextScan -> reportHealth -> emitKeyframe
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "estimator_impl.h"
#include "lion/core/log_time.h"
#include "lion/lidar/observability.h"

namespace lion {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// An observability result into the output: the configured metric in kappa / eigen*, both
/// variants (kappa_schur: the Schur complement, from the same A).
void setObservability(const ObservabilityResult& o, ObservabilityConfig oc, ObservabilityOutput& obs) {
  oc.metric = (oc.metric == ObservabilityMetric::kPaper) ? ObservabilityMetric::kSchur : ObservabilityMetric::kPaper;
  const ObservabilityResult o2 = observabilityFromInformation(o.A, o.num_points, oc);  // same A, other metric
  obs.kappa = o.kappa;
  obs.eigenvalues = o.eigenvalues;
  obs.eigenvectors = o.eigenvectors;
  obs.kappa_schur = o.schur ? o.kappa : o2.kappa;
  obs.degenerate = o.degenerate;
}

/// Observability of a preprocessed scan (its own frame).
void fillObservability(const PreprocessedCloud& cloud, const ObservabilityConfig& oc, ObservabilityOutput& obs) {
  const ObservabilityResult o = computeObservability(cloud, oc);
  setObservability(o, oc, obs);
  obs.kappa_scan = o.kappa;
}

/// Scan-to-map: the front-end's observability from the map correspondences at the match;
/// the scan's own kappa stays in kappa_scan.
void fillMapObservability(const PreprocessedCloud& cloud, const LocalMap& map, const Gicp& gicp, const Pose& T_W_L,
                          const ObservabilityConfig& oc, ObservabilityOutput& obs) {
  const std::vector<GicpCorrespondence> matches = gicp.correspondences(map, cloud, T_W_L);
  const ObservabilityResult o = computeMapObservability(cloud, map, matches, T_W_L, oc);
  setObservability(o, oc, obs);
  obs.kappa_map = o.kappa;
}

bool hasPoints(const PreprocessedCloudPtr& c) { return c && !c->empty(); }

}  // namespace

void Estimator::Impl::processReadyScans(bool flush) {
  while (!pending_scans.empty()) {
    const LidarScan& scan = pending_scans.front().scan;
    const bool after_gap = pending_scans.front().after_gap;
    const double t_end = pending_scans.front().t_end;
    const double time_offset_applied = pending_scans.front().time_offset_applied;
    if (scan_to_scan && scan_to_scan->withoutImu()) {
      processScanToScan(scan, t_end);
    } else if (!initialized) {
      if (imu.latestTime() < t_end && !flush) return;
      // Scans before the end of initialization cannot be placed in W: skipped.
      spdlog::debug("scan at {} before initialization: skipped", sinceStartAndStamp(scan.stamp));
    } else if (t_end <= init.t) {
      spdlog::debug("scan at {} ends before the initialization time: skipped", sinceStartAndStamp(scan.stamp));
    } else if (imu.latestTime() >= t_end || (flush && imu.latestTime() > scan.stamp) || imuBehindLidar()) {
      // At the end of data the last scan is processed with the IMU held over its last part.
      if (method == EstimatorMethod::kLion) {
        processScan(scan, t_end, after_gap, time_offset_applied);
      } else {
        processScanToScan(scan, t_end);
      }
    } else if (!flush) {
      return;  // wait for IMU data
    }
    pending_scans.pop_front();
  }
}

bool Estimator::Impl::imuBehindLidar() const {
  // The IMU is in a gap when the lidar runs ahead of it by more than kImuBridgeLag: LION
  // goes on with the lidar (predict bridges the gap) instead of waiting.
  constexpr double kImuBridgeLag = 0.5;  // [s]
  return method == EstimatorMethod::kLion && have_keyframe && !pending_scans.empty() &&
         pending_scans.back().scan.stamp - imu.latestTime() > kImuBridgeLag;
}

void Estimator::Impl::processScan(const LidarScan& scan, double t_end, bool after_gap, double time_offset_applied) {
  if (!have_keyframe) {
    startFirstKeyframe(scan, t_end);
    return;
  }
  ScanFrame f;
  f.t_start = Clock::now();
  f.scan = &scan;
  f.t_end = t_end;
  f.time_offset_applied = time_offset_applied;
  f.after_gap = after_gap;
  predict(f);
  preprocess(f);
  measureLidar(f);
  observe(f);
  aidWithWheels(f);
  linkLongBaseline(f);
  if (smooth(f)) learnWheels(f);
  keepForNextScan(f);
  reportHealth(f);
  updateMap(f);
  emitKeyframe(f);
}

void Estimator::Impl::startFirstKeyframe(const LidarScan& scan, double t_end) {
  // Propagate the initial state to the scan end and start the window.
  PoseTrack track;
  const Preintegration pre = preintegrate(imu, imu_noise, init.state, init.bias, g_W, init.t, t_end, track);
  NavState x0 = pre.predict(init.state, init.bias, g_W);
  x0.t = t_end;
  const RangeLimits range{config.lidar.min_range, config.lidar.max_range};
  PreprocessResult pp = preprocessScan(scan, config.preprocess, range, motionFromTrack(track, t_end, T_B_L));
  startWindow(x0, init.bias);
  prev_cloud = pp.cloud;
  if (hasPoints(pp.cloud)) addKeyframeCloud(t_end, *pp.cloud, x0.T_W_B * T_B_L);
  if (hasPoints(pp.cloud)) long_baseline.add(t_end, pp.cloud);
  prev_kf_time = t_end;
  have_keyframe = true;
  ++summary.keyframes;
  restartOutput(last_kf.state, last_kf.bias, last_kf_cov);
  if (callbacks.on_keyframe) {
    KeyframeOutput k{t_end, last_kf.state.T_W_B, last_kf.state.v_W, last_kf.bias, T_B_L, false};
    fillTimeOffset(k);
    callbacks.on_keyframe(k);
  }
  updateHealth(t_end, HealthState::kOk, HealthEvent::kNone);
}

/// IMU from the previous keyframe to the scan end, from its smoothed state. Across a short
/// IMU gap the readings around it are interpolated and the factor's noise inflated x30. A
/// gap longer than kBridgeMinGap (missing or saturated samples, an IMU that stopped or is
/// behind the lidar) is not interpolated: that part is bridged as constant velocity and
/// attitude (ImuGapBridge), the lidar places the keyframe, and the factor's noise is
/// raised to what a robot's unmeasured acceleration and rotation can be.
void Estimator::Impl::predict(ScanFrame& f) {
  constexpr double kBridgeMinGap = 0.25;       // [s]
  constexpr double kGapNoiseInflation = 30.0;
  constexpr double kBridgeAccelDensity = 0.5;  // [m/s^2/sqrt(Hz)] a robot's unmeasured acceleration
  constexpr double kBridgeGyroDensity = 0.1;   // [rad/s/sqrt(Hz)] its unmeasured rotation rate
  ImuNoise noise = imu_noise;
  const double gap = imu_guard.gapThreshold();
  const ImuGapBridge bridge{std::max(gap, kBridgeMinGap), 1.0 / config.imu.rate};
  const double longest = longestImuInterval(imu, prev_kf_time, f.t_end);
  f.imu_gap = longest > gap;
  if (longest > bridge.gap) {
    noise.accel_noise_density = std::max(kBridgeAccelDensity, kGapNoiseInflation * noise.accel_noise_density);
    noise.gyro_noise_density = std::max(kBridgeGyroDensity, kGapNoiseInflation * noise.gyro_noise_density);
  } else if (f.imu_gap) {
    noise.accel_noise_density *= kGapNoiseInflation;
    noise.gyro_noise_density *= kGapNoiseInflation;
    if (imu_gap_log.allow(f.t_end)) {
      spdlog::warn("IMU gap inside keyframe interval [{:.3f}, {:.3f}]: readings interpolated, IMU factor noise inflated "
                   "x{}{}",
                   prev_kf_time, f.t_end, kGapNoiseInflation, imu_gap_log.suppressedNote());
    }
  }
  double bridged = 0.0;
  f.pre.emplace(preintegrate(imu, noise, last_kf.state, last_kf.bias, g_W, prev_kf_time, f.t_end, f.track, bridge,
                             &bridged));
  f.predicted = f.pre->predict(last_kf.state, last_kf.bias, g_W);
  if (bridged > 0.0) {
    ++summary.imu_bridged_keyframes;
    summary.imu_bridged_seconds += bridged;
    if (imu_gap_log.allow(f.t_end)) {
      spdlog::warn("IMU gap: {:.2f} s of keyframe interval [{:.3f}, {:.3f}] bridged at constant velocity, the lidar "
                   "places the keyframe{}",
                   bridged, prev_kf_time, f.t_end, imu_gap_log.suppressedNote());
    }
  }
}

/// Deskew with the IMU motion, downsample on the voxel grid (anchored in W at the
/// predicted lidar position with preprocess.world_anchored_grid); the IMU guess for GICP.
void Estimator::Impl::preprocess(ScanFrame& f) const {
  const Vec3 grid_shift = config.preprocess.world_anchored_grid
                              ? Vec3(-(f.predicted.T_W_B * T_B_L).inverse().translation())
                              : Vec3::Zero();
  const RangeLimits range{config.lidar.min_range, config.lidar.max_range};
  f.cloud = preprocessScan(*f.scan, config.preprocess, range, motionFromTrack(f.track, f.t_end, T_B_L), grid_shift).cloud;
  f.guess = (last_kf.state.T_W_B * T_B_L).inverse() * (f.predicted.T_W_B * T_B_L);
  f.have_scan = hasPoints(f.cloud);
  f.have_prev = local_map ? !local_map->empty() : hasPoints(prev_cloud);
}

/// The zero-velocity update when standing still, else GICP against the previous scan
/// with the acceptance checks.
void Estimator::Impl::measureLidar(ScanFrame& f) {
  // Across an IMU gap the detector lacks the samples to tell.
  f.standstill = !f.imu_gap && standstill.standstill(prev_kf_time, f.t_end, last_kf.state.v_W, imu, wheel);
  if (f.standstill) {
    // The scene did not move relative to the robot; no scan matching (an empty scan does
    // not matter then). No zero-velocity factor on top: the IMU factor over a zero-motion
    // interval already pins the velocity, and a hard v = 0 at the newest keyframe against
    // lidar factors that had drifted moved the whole window by 0.8 m in z through the
    // marginalization prior's position-velocity correlation (measured on office-slip at
    // the far-end stop).
    f.lidar.measurement = standstill.zeroMotion();
    ++summary.scans_standstill;
  } else if (f.have_scan && f.have_prev) {
    // Scan-to-map: T_W_Lcurr from the map. The acceptance checks see it relative to the
    // previous keyframe, like a scan-to-scan result (GICP's H is on the right perturbation
    // of the scan pose, the same for both); the smoother gets it as an absolute factor.
    const Pose T_W_Lprev = last_kf.state.T_W_B * T_B_L;
    // Guesses and results in the target's frame: W for the map, the previous scan's L else.
    const Pose T_target_Lprev = local_map ? T_W_Lprev : Pose::Identity();
    const auto align = [&](const Pose& T_target_L) {
      return local_map ? gicp.align(*local_map, *f.cloud, T_target_L) : gicp.align(*prev_cloud, *f.cloud, T_target_L);
    };
    const auto check = [&](GicpResult r) {
      if (local_map) r.T_target_source = T_W_Lprev.inverse() * r.T_target_source;
      return lidar_acceptance.check(r, f.guess, f.cloud->size());
    };
    const RegistrationResult reg =
        registration.align(gicp, T_target_Lprev * f.guess, {T_target_Lprev}, align, check);
    countRegistration(reg.outcome);
    if (reg.gicp.converged && 2 * reg.gicp.num_inliers >= f.cloud->size()) {
      checkGyroAgainstLidar(f, reg.gicp.T_target_source, local_map != nullptr);
    }
    if (reg.check.measurement) addRegisteredRotation(f, reg.gicp.T_target_source, local_map != nullptr);
    f.lidar = reg.check;
    if (local_map) {
      f.map_matched = true;
      f.T_W_L_map = reg.gicp.T_target_source;
      if (f.lidar.measurement) f.map_measurement = LidarMapMeasurement{f.T_W_L_map, f.lidar.measurement->information};
    }
    if (f.lidar.degenerate_removed) ++summary.scans_degenerate;
  } else {
    f.lidar.rejection = LidarRejection::kEmptyScan;
  }
}

/// kappa(A_tt) of the scan, when it has points and was (or could have been) matched.
void Estimator::Impl::observe(ScanFrame& f) const {
  f.obs.t = f.t_end;
  if (f.have_scan && (f.standstill || f.have_prev)) fillObservability(*f.cloud, config.observability, f.obs);
  if (f.map_matched) fillMapObservability(*f.cloud, *local_map, gicp, f.T_W_L_map, config.observability, f.obs);
  f.frontend_ms = msSince(f.t_start);
}

/// The wheel factor: on every keyframe with wheel data (with
/// wheel_factor.only_degenerate only where the scan is degenerate), unless the
/// slip gate skips it.
void Estimator::Impl::aidWithWheels(ScanFrame& f) {
  f.wheel = wheel_aiding.keyframe(f.t_end, wheel, last_kf.state, f.predicted, f.obs.degenerate, f.imu_gap);
  if (f.wheel.velocity) ++summary.wheel_factors;
  if (f.wheel.slip) {
    ++summary.wheel_factors_gated;
    f.obs.wheel_slip = true;
  }
  f.obs.wheel_aided = f.wheel.velocity.has_value();
}

/// After a smoothed keyframe: a wheel factor's speed becomes the slip gate's reference, and
/// where the lidar observed the motion (a lidar factor, not degenerate, no IMU gap) the
/// wheels are compared with the smoothed state (wheel_factor.learn).
void Estimator::Impl::learnWheels(const ScanFrame& f) {
  if (f.wheel.velocity) wheel_aiding.accepted(f.t_end, *f.wheel.speed);
  // Not from a keyframe whose wheel factor the slip gate skipped: a slip is not the wheels' scale.
  const bool lidar_observed = (f.map_measurement || f.lidar.measurement) && !f.obs.degenerate;
  if (f.wheel.raw_speed && lidar_observed && !f.wheel.slip && !f.standstill && !f.imu_gap) {
    wheel_aiding.learn(*f.wheel.raw_speed, last_kf.state);
    const WheelTrust& trust = wheel_aiding.trust();
    summary.wheel_learned = trust.samples();
    summary.wheel_scale = trust.scale();
    summary.wheel_forward_residual = trust.forwardResidual();
    summary.wheel_lateral_residual = trust.lateralResidual();
  }
}

/// The long-baseline lidar factor (long_baseline.keyframes), not while standing still.
void Estimator::Impl::linkLongBaseline(ScanFrame& f) {
  if (f.standstill || !f.have_scan) return;
  const auto t_link = Clock::now();
  const Pose& T_Lprev_Lcurr = f.lidar.measurement ? f.lidar.measurement->T_Lprev_Lcurr : f.guess;
  LongBaselineLinks::Result r = long_baseline.link(*f.cloud, T_Lprev_Lcurr, summary.keyframes + 1, *smoother,
                                                   last_kf.state.T_W_B, T_B_L, gicp, lidar_acceptance);
  if (r.rejected) ++summary.long_baseline_rejected;
  if (r.link) f.links.push_back(std::move(*r.link));
  f.frontend_ms += msSince(t_link);
}

bool Estimator::Impl::smooth(ScanFrame& f) {
  const auto t_back = Clock::now();
  // Scan-to-map: the lidar factor ties the keyframe to the map instead of the previous keyframe.
  const auto& lidar_prev = f.map_measurement ? std::optional<LidarMeasurement>() : f.lidar.measurement;
  const SmootherResult res =
      smoother->addKeyframe(f.t_end, *f.pre, lidar_prev, f.wheel.velocity, f.links, f.map_measurement);
  summary.long_baseline_factors += static_cast<std::size_t>(res.links_added);
  summary.long_baseline_rejected += static_cast<std::size_t>(res.links_ignored);
  f.backend_ms = msSince(t_back);
  frontend_ms_sum += f.frontend_ms;
  backend_ms_sum += f.backend_ms;
  ++summary.keyframes;
  if (!f.lidar.measurement) ++summary.scans_without_lidar_factor;

  const double max_speed = config.smoother.max_speed;
  const bool diverged =
      !res.ok || res.latest.state.v_W.norm() > max_speed || !res.latest.state.T_W_B.matrix().allFinite();
  if (!diverged) {
    last_kf = res.latest;
    T_B_L = res.T_B_L;
    if (res.extrinsic_covariance_valid) T_B_L_sigma = res.extrinsic_covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    if (res.covariance_valid) last_kf_cov = res.covariance;
    return true;
  }
  // Divergence or a rejected keyframe: restart the window from the IMU prediction.
  ++summary.smoother_restarts;
  if (smoother_log.allow(f.t_end)) {
    spdlog::error("smoother failed at {} ({}): re-initializing from the IMU prediction{}", sinceStartAndStamp(f.t_end),
                  res.ok ? "speed or state out of bounds" : res.message, smoother_log.suppressedNote());
  }
  NavState x = f.predicted;
  x.t = f.t_end;
  if (x.v_W.norm() > max_speed) x.v_W.setZero();
  startWindow(x, last_kf.bias);
  if (config.extrinsics.estimate_online) {
    spdlog::warn("the online extrinsic restarts from its prior (extrinsics.T_B_L)");
    T_B_L = smoother->extrinsic();
    T_B_L_sigma.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  updateHealth(f.t_end, HealthState::kError, HealthEvent::kSmootherReinitialized);
  return false;
}

/// The next alignment's target, the keyframe cloud for later links, the IMU still
/// needed, and the IMU-rate output restarted from the new keyframe.
void Estimator::Impl::keepForNextScan(const ScanFrame& f) {
  if (f.have_scan || !f.standstill) prev_cloud = f.cloud;  // standing still, an empty scan keeps the last target
  if (f.have_scan) long_baseline.add(f.t_end, f.cloud);
  prev_kf_time = f.t_end;
  imu.dropBefore(f.t_end - 0.5);
  restartOutput(last_kf.state, last_kf.bias, last_kf_cov);
}

void Estimator::Impl::reportHealth(const ScanFrame& f) {
  const bool lidar_used = f.lidar.measurement.has_value();
  consecutive_lidar_failures = lidar_used ? 0 : consecutive_lidar_failures + 1;
  health.kappa = f.obs.kappa;
  health.gicp_ms = f.frontend_ms;
  health.smoother_ms = f.backend_ms;
  health.scans_processed = summary.keyframes;
  health.scans_without_lidar_factor = summary.scans_without_lidar_factor;
  if (checkRunHealth(f.t_end, lidar_used, last_kf.state.v_W)) {
    // dead reckoning or implausible motion: checkRunHealth set the health
  } else if (!lidar_used) {
    const auto max_failures = static_cast<std::size_t>(config.lidar_acceptance.max_consecutive_failures);
    updateHealth(f.t_end, consecutive_lidar_failures >= max_failures ? HealthState::kError : HealthState::kWarn,
                 HealthEvent::kLidarRejected, f.lidar.describe(), f.lidar.rejection);
  } else if (f.after_gap) {
    updateHealth(f.t_end, HealthState::kWarn, HealthEvent::kLidarGap);
  } else if (f.obs.degenerate) {
    updateHealth(f.t_end, HealthState::kWarn, HealthEvent::kLowObservability);
  } else {
    updateHealth(f.t_end, HealthState::kOk, HealthEvent::kNone);
  }
  const std::string why = health.event == HealthEvent::kLowObservability
                              ? fmt::format("kappa {:.1f} above observability.kappa_threshold {:.1f}", f.obs.kappa,
                                            config.observability.kappa_threshold)
                              : health.reason;
  episodes.scan(f.t_end, health.state, health.event, why);
  if (callbacks.on_health) callbacks.on_health(health);
}

bool Estimator::Impl::checkRunHealth(double t, bool lidar_used, const Vec3& v_W) {
  const std::string implausible = monitor.keyframe(t, lidar_used, v_W);
  if (!lidar_used && monitor.deadReckoning(t)) {
    reportDeadReckoning(t);
    return true;
  }
  if (!implausible.empty()) {
    updateHealth(t, HealthState::kWarn, HealthEvent::kImplausibleMotion, implausible);
    return true;
  }
  return false;
}

void Estimator::Impl::reportDeadReckoning(double t) {
  updateHealth(t, HealthState::kError, HealthEvent::kDeadReckoning,
               fmt::format("no lidar factor for more than {:.1f} s (health.max_dead_reckoning)",
                           config.health.max_dead_reckoning));
}

void Estimator::Impl::checkGyroAgainstLidar(const ScanFrame& f, const Pose& T_target_L, bool map_target) {
  if (f.imu_gap || gyro_check.disagrees()) return;  // across a gap the guess is not the gyroscope's
  const Pose T_Lprev_L = map_target ? (last_kf.state.T_W_B * T_B_L).inverse() * T_target_L : T_target_L;
  const double imu_angle = Eigen::AngleAxisd(f.guess.linear()).angle();
  const double lidar_angle = Eigen::AngleAxisd(T_Lprev_L.linear()).angle();
  gyro_check.add(imu_angle, lidar_angle);
  if (!gyro_check.disagrees()) return;
  summary.gyro_problem = gyro_check.describe();
  spdlog::error("{}: {}", sinceStartAndStamp(f.t_end), summary.gyro_problem);
  updateHealth(f.t_end, HealthState::kError, HealthEvent::kImuUnits, summary.gyro_problem);
}

void Estimator::Impl::addRegisteredRotation(const ScanFrame& f, const Pose& T_target_L, bool map_target) {
  if (!config.extrinsics.estimate_time_offset) return;
  const std::size_t keyframe = summary.keyframes + 1;  // this scan's keyframe number
  point_dt_scratch.clear();
  for (const LidarPoint& p : f.scan->points) point_dt_scratch.push_back(p.dt);
  const TimeOffsetEstimator::ScanTimes times =
      TimeOffsetEstimator::scanTimes(point_dt_scratch, f.scan->stamp, f.t_end, f.time_offset_applied);
  // A pair needs the previous keyframe registered too and no IMU gap between.
  if (last_registered && last_registered->keyframe + 1 == keyframe && !f.imu_gap) {
    const Mat3 R_La_Lb = map_target ? Mat3(last_registered->R_W_L.transpose() * T_target_L.linear())
                                    : Mat3(T_target_L.linear());
    if (time_offset_estimator.addRotation(last_registered->times, times, R_La_Lb, T_B_L.linear())) {
      const TimeOffsetEstimate& e = time_offset_estimator.estimate();
      if ((e.worse_fit || e.axes_disagree) && time_offset != config.extrinsics.time_offset) {
        const std::string why =
            e.worse_fit ? fmt::format("made the registrations fit the gyroscope worse (residuals x{:.2f})", e.fit_ratio)
                        : fmt::format("is not what the lidar axes tell alike ({:.2f}, {:.2f}, {:.2f} ms)",
                                      1e3 * e.axis_offset.x(), 1e3 * e.axis_offset.y(), 1e3 * e.axis_offset.z());
        spdlog::warn("{}: the lidar-IMU time offset estimate {:.2f} ms {}: back to extrinsics.time_offset {:.2f} ms "
                     "until an estimate passes",
                     sinceStartAndStamp(f.t_end), 1e3 * e.offset, why, 1e3 * config.extrinsics.time_offset);
        time_offset = config.extrinsics.time_offset;
        time_offset_logged.reset();  // applied again only where an estimate departs from the prior
      }
      if (config.extrinsics.apply_time_offset && e.usable && (e.departs_from_prior || time_offset_logged)) {
        // Applied first where the data reject the prior; logged then and where it moved by
        // more than its std since.
        if (!time_offset_logged || std::abs(e.offset - *time_offset_logged) > e.sigma) {
          spdlog::info("{}: lidar-IMU time offset {:.2f} ms +- {:.2f} ms from {} registration pairs ({:.0f} s): applied "
                       "to the scans from now on (was {:.2f} ms)",
                       sinceStartAndStamp(f.t_end), 1e3 * e.offset, 1e3 * e.sigma, e.pairs, e.span, 1e3 * time_offset);
          time_offset_logged = e.offset;
        }
        time_offset = e.offset;  // the scans that arrive from now on
      }
    }
  }
  last_registered = RegisteredScan{times, keyframe, T_target_L.linear()};
}

void Estimator::Impl::countRegistration(RegistrationOutcome o) {
  switch (o) {
    case RegistrationOutcome::kFirstTry: ++summary.gicp_first_try; break;
    case RegistrationOutcome::kRecovered: ++summary.gicp_recovered; break;
    case RegistrationOutcome::kFailed: ++summary.gicp_failed; break;
  }
  health.gicp_first_try = summary.gicp_first_try;
  health.gicp_recovered = summary.gicp_recovered;
  health.gicp_failed = summary.gicp_failed;
}

void Estimator::Impl::updateMap(const ScanFrame& f) {
  if (!f.have_scan) return;
  const auto max_failures = static_cast<std::size_t>(config.lidar_acceptance.max_consecutive_failures);
  if (consecutive_lidar_failures == 0) map_restarted_in_failure_streak = false;
  if (local_map && consecutive_lidar_failures >= max_failures && !map_restarted_in_failure_streak &&
      !local_map->empty()) {
    map_restarted_in_failure_streak = true;
    if (map_log.allow(f.t_end)) {
      spdlog::warn("{}: {} scans in a row did not match the local map: the map restarts from this scan{}",
                   sinceStartAndStamp(f.t_end), consecutive_lidar_failures, map_log.suppressedNote());
    }
    local_map->clear();
    ++summary.map_resets;
    last_registered.reset();
  }
  // A keyframe placed by the IMU alone (its scan rejected) would put its points where the
  // prediction drifted to: it does not go into the map (unless the map is empty).
  const bool placed_by_lidar = f.lidar.measurement.has_value();
  if (local_map && !placed_by_lidar && !local_map->empty()) return;
  addKeyframeCloud(f.t_end, *f.cloud, last_kf.state.T_W_B * T_B_L);
}

void Estimator::Impl::addKeyframeCloud(double t, const PreprocessedCloud& cloud, const Pose& T_W_L) {
  if (local_map) {
    local_map->insert(cloud, T_W_L);
    summary.map_peak_bytes = std::max(summary.map_peak_bytes, local_map->memoryBytes());
  }
  if (callbacks.on_map_cloud) {
    MapCloudOutput out;
    out.t = t;
    out.points_W.reserve(cloud.size());
    for (const Vec3& p : cloud.points()) out.points_W.push_back(T_W_L * p);
    callbacks.on_map_cloud(out);
  }
}

void Estimator::Impl::emitKeyframe(const ScanFrame& f) {
  if (callbacks.on_observability) callbacks.on_observability(f.obs);
  if (callbacks.on_keyframe) {
    KeyframeOutput k{f.t_end, last_kf.state.T_W_B, last_kf.state.v_W, last_kf.bias, T_B_L,
                     f.lidar.measurement.has_value(), f.standstill, T_B_L_sigma};
    fillTimeOffset(k);
    callbacks.on_keyframe(k);
  }
}

void Estimator::Impl::fillTimeOffset(KeyframeOutput& k) const {
  k.time_offset_applied = time_offset;
  k.time_offset = time_offset;
  k.time_offset_sigma = std::numeric_limits<double>::quiet_NaN();
  if (!config.extrinsics.estimate_time_offset || method != EstimatorMethod::kLion) return;
  const TimeOffsetEstimate& e = time_offset_estimator.estimate();
  k.time_offset = e.offset;
  if (e.solved) k.time_offset_sigma = e.sigma;
}

void Estimator::Impl::startWindow(const NavState& x, const ImuBias& bias) {
  smoother->initialize(x, bias);
  last_registered.reset();  // the next registration is against a new map: no pair across it
  wheel_aiding.reset();
  long_baseline.clear();
  if (local_map && !local_map->empty()) {  // a restarted window is not tied to the old map
    local_map->clear();
    ++summary.map_resets;
  }
  last_kf = smoother->latest();
}

}  // namespace lion
