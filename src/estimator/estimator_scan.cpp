// Lidar scans: IMU pre-integration to the scan end, deskew, GICP against the previous
// scan, observability, smoother update (LION) or the GICP chain (scan-to-scan).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "estimator_impl.h"
#include "lion/lidar/degeneracy.h"
#include "lion/imu/interval_integration.h"
#include "lion/lidar/deskew.h"
#include "lion/lidar/imu_guess.h"
#include "lion/lidar/observability.h"

namespace lion {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// Body poses along an interval, for deskewing: (t, T_W_B) at every IMU piece boundary.
struct PoseTrack {
  std::vector<std::pair<double, Pose>> knots;
  Pose at(double t) const {
    if (knots.empty()) return Pose::Identity();
    if (t <= knots.front().first) return knots.front().second;
    if (t >= knots.back().first) return knots.back().second;
    auto it = std::lower_bound(knots.begin(), knots.end(), t,
                               [](const std::pair<double, Pose>& k, double x) { return k.first < x; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double alpha = (t - a.first) / std::max(1e-12, b.first - a.first);
    return interpolatePose(a.second, b.second, alpha);
  }
};

/// Pre-integrates [a, b] from `start` (imu/interval_integration.h) and records the
/// predicted body pose at every IMU sample time inside, for deskewing.
Preintegration integrateInterval(const ImuBuffer& imu, const ImuNoise& noise, const NavState& start,
                                 const ImuBias& bias, const Vec3& g_W, double a, double b, PoseTrack* track) {
  Preintegration pre(noise, bias);
  const auto& samples = imu.samples();
  if (!track) {
    lion::integrateInterval(pre, samples.begin(), samples.end(), a, b);
    return pre;
  }
  track->knots.emplace_back(a, start.T_W_B);
  double from = a;
  for (const ImuSample& s : samples) {
    if (s.t <= a) continue;
    const double to = std::min(s.t, b);
    lion::integrateInterval(pre, samples.begin(), samples.end(), from, to);
    track->knots.emplace_back(to, pre.predict(start, bias, g_W).T_W_B);
    from = to;
    if (to >= b) break;
  }
  if (from < b) {
    lion::integrateInterval(pre, samples.begin(), samples.end(), from, b);
    track->knots.emplace_back(b, pre.predict(start, bias, g_W).T_W_B);
  }
  return pre;
}

/// True when two consecutive IMU samples bounding part of [a, b] are more than gap apart.
bool imuGapWithin(const ImuBuffer& imu, double a, double b, double gap) {
  const auto& samples = imu.samples();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].t <= a) continue;
    if (samples[i - 1].t >= b) break;
    if (samples[i].t - samples[i - 1].t > gap) return true;
  }
  return false;
}

/// Observability of a preprocessed scan (its own frame), both variants: the configured
/// metric in kappa / eigen*, the Schur complement in kappa_schur.
void fillObservability(const PreprocessedCloud& cloud, ObservabilityConfig oc, ObservabilityOutput& obs) {
  const ObservabilityResult o = computeObservability(cloud, oc);
  oc.metric = (oc.metric == ObservabilityMetric::kPaper) ? ObservabilityMetric::kSchur : ObservabilityMetric::kPaper;
  const ObservabilityResult o2 = observabilityFromInformation(o.A, o.num_points, oc);  // same A, other metric
  obs.kappa = o.kappa;
  obs.eigenvalues = o.eigenvalues;
  obs.eigenvectors = o.eigenvectors;
  obs.kappa_schur = o.schur ? o.kappa : o2.kappa;
  obs.degenerate = o.degenerate;
}

LidarMotion motionFromTrack(const PoseTrack& track, double t_end, const Pose& T_B_L) {
  const Pose T_W_Lend_inv = (track.at(t_end) * T_B_L).inverse();
  return [track, T_W_Lend_inv, T_B_L](double t) { return T_W_Lend_inv * track.at(t) * T_B_L; };
}

}  // namespace

void Estimator::Impl::processReadyScans(bool flush) {
  while (!pending_scans.empty()) {
    const LidarScan& scan = pending_scans.front().scan;
    const bool after_gap = pending_scans.front().after_gap;
    const double t_end = pending_scans.front().t_end;
    if (no_imu_mode) {
      processScanToScan(scan, t_end);
    } else if (!initialized) {
      if (imu.latestTime() < t_end && !flush) return;
      // Scans before the end of initialization cannot be placed in W: skipped.
      spdlog::debug("scan at t={:.3f} before initialization: skipped", scan.stamp);
    } else if (t_end <= init_time) {
      spdlog::debug("scan at t={:.3f} ends before the initialization time: skipped", scan.stamp);
    } else if (imu.latestTime() >= t_end || (flush && imu.latestTime() > scan.stamp)) {
      // At the end of data the last scan is processed with the IMU held over its last part.
      if (method == EstimatorMethod::kLion) {
        processScan(scan, after_gap);
      } else {
        processScanToScan(scan, t_end);
      }
    } else if (!flush) {
      return;  // wait for IMU data
    }
    pending_scans.pop_front();
  }
}

void Estimator::Impl::processScan(const LidarScan& scan, bool after_gap) {
  const auto t_start = Clock::now();
  const double t_end = scanEndTime(scan);
  const RangeLimits range{config.lidar.min_range, config.lidar.max_range};

  if (!have_keyframe) {
    // First keyframe: propagate the initial state to the scan end and start the window.
    PoseTrack track;
    const Preintegration pre =
        integrateInterval(imu, imu_noise, init_state, init_bias, g_W, init_time, t_end, &track);
    NavState x0 = pre.predict(init_state, init_bias, g_W);
    x0.t = t_end;
    PreprocessResult pp = preprocessScan(scan, config.preprocess, range, motionFromTrack(track, t_end, T_B_L));
    startWindow(x0, init_bias);
    prev_cloud = pp.cloud;
    if (pp.cloud && !pp.cloud->empty()) keyframe_clouds.emplace_back(t_end, pp.cloud);
    prev_kf_time = t_end;
    have_keyframe = true;
    ++summary.keyframes;
    restartOutput(last_kf.state, last_kf.bias, last_kf_cov);
    if (callbacks.on_keyframe) callbacks.on_keyframe({t_end, last_kf.state.T_W_B, last_kf.state.v_W, last_kf.bias, T_B_L, false});
    updateHealth(t_end, "", HealthState::kOk);
    return;
  }

  // IMU from the previous keyframe to this scan's end, from the smoothed previous state.
  // Across an IMU gap the readings are interpolated, not measured: the factor's noise is
  // inflated there, so a made-up acceleration cannot pin a wrong velocity (which the lidar
  // could not correct along a shaft).
  ImuNoise noise = imu_noise;
  const bool imu_gap = imuGapWithin(imu, prev_kf_time, t_end, imu_guard.gapThreshold());
  if (imu_gap) {
    constexpr double kGapNoiseInflation = 30.0;
    noise.accel_noise_density *= kGapNoiseInflation;
    noise.gyro_noise_density *= kGapNoiseInflation;
    spdlog::warn("IMU gap inside keyframe interval [{:.3f}, {:.3f}]: IMU factor noise inflated x{}", prev_kf_time, t_end,
                 kGapNoiseInflation);
  }
  PoseTrack track;
  const Preintegration pre =
      integrateInterval(imu, noise, last_kf.state, last_kf.bias, g_W, prev_kf_time, t_end, &track);
  const NavState predicted = pre.predict(last_kf.state, last_kf.bias, g_W);

  // Front-end: deskew with the IMU motion, GICP from the IMU guess.
  const Vec3 grid_shift = config.preprocess.world_anchored_grid
                              ? Vec3(-(predicted.T_W_B * T_B_L).inverse().translation())
                              : Vec3::Zero();
  PreprocessResult pp =
      preprocessScan(scan, config.preprocess, range, motionFromTrack(track, t_end, T_B_L), grid_shift);
  const Pose guess = (last_kf.state.T_W_B * T_B_L).inverse() * (predicted.T_W_B * T_B_L);
  std::optional<LidarMeasurement> lidar;
  std::string reject_reason;
  ObservabilityOutput obs;
  obs.t = t_end;
  const bool standstill = config.zero_velocity.enabled && standstillWithin(prev_kf_time, t_end);
  const bool have_scan = pp.cloud && !pp.cloud->empty();
  const bool have_prev = prev_cloud && !prev_cloud->empty();
  if (standstill) {
    // Zero-velocity update: the scene did not move relative to the robot; no scan matching
    // (an empty scan does not matter then).
    const ZeroVelocityConfig& o = config.zero_velocity;
    LidarMeasurement m;
    m.information.setZero();
    // (Pre-multiplied by the scale the smoother divides every lidar information by.)
    const double k = config.smoother.lidar_covariance_scale;
    m.information.topLeftCorner<3, 3>() = k * Mat3::Identity() / (o.sigma_rotation * o.sigma_rotation);
    m.information.bottomRightCorner<3, 3>() = k * Mat3::Identity() / (o.sigma_translation * o.sigma_translation);
    lidar = m;
    // No zero-velocity factor on top: the IMU factor over a zero-motion interval already
    // pins the velocity, and a hard v = 0 at the newest keyframe against lidar factors that
    // had drifted moved the whole window by 0.8 m in z through the marginalization prior's
    // position-velocity correlation (measured on office-slip at the far-end stop).
    ++summary.scans_standstill;
  } else if (have_scan && have_prev) {
    const GicpResult r = gicp.align(*prev_cloud, *pp.cloud, guess);
    bool degenerate_removed = false;
    lidar = lidarMeasurement(r, guess, pp.cloud->size(), &reject_reason, &degenerate_removed);
    if (degenerate_removed) ++summary.scans_degenerate;
  } else {
    reject_reason = "empty scan after preprocessing";
  }
  if (have_scan && (standstill || have_prev)) fillObservability(*pp.cloud, config.observability, obs);
  double frontend_ms = msSince(t_start);

  // Wheel factor: on every keyframe with wheel data (with wheel_factor.only_degenerate
  // only where kappa is above observability.kappa_threshold), unless the slip gate skips it.
  const WheelFactorConfig& oc = config.wheel_factor;
  if (wheel_ref) wheel_ref->imu_dv += forwardSpeed(predicted) - forwardSpeed(last_kf.state);
  const std::optional<double> wheel_speed = wheelSpeedOver(t_end - oc.window, t_end + oc.window);
  std::optional<WheelVelocityMeasurement> velocity;
  if (wheel_speed && (!oc.only_degenerate || obs.degenerate)) {
    if (wheelGateAccepts(t_end, *wheel_speed, imu_gap)) {
      velocity = makeWheelVelocity(*wheel_speed, config.wheel.T_B_wheel.toPose().linear(), oc.speed_sigma,
                                   oc.lateral_sigma, oc.vertical_sigma);
      ++summary.wheel_factors;
    } else {
      ++summary.wheel_factors_gated;
      obs.wheel_slip = true;
    }
  }
  obs.wheel_aided = velocity.has_value();

  // Long-baseline lidar factor (long_baseline.keyframes).
  std::vector<LidarLink> links;
  if (!standstill && have_scan) {
    const auto t_link = Clock::now();
    if (std::optional<LidarLink> link = longBaselineLink(*pp.cloud, lidar ? lidar->T_Lprev_Lcurr : guess)) {
      links.push_back(std::move(*link));
    }
    frontend_ms += msSince(t_link);
  }

  // Back-end.
  const auto t_back = Clock::now();
  const SmootherResult res = smoother->addKeyframe(t_end, pre, lidar, velocity, links);
  summary.long_baseline_factors += static_cast<std::size_t>(res.links_added);
  summary.long_baseline_rejected += static_cast<std::size_t>(res.links_ignored);
  const double backend_ms = msSince(t_back);
  frontend_ms_sum += frontend_ms;
  backend_ms_sum += backend_ms;
  ++summary.keyframes;
  if (!lidar) ++summary.scans_without_lidar_factor;

  if (!res.ok || res.latest.state.v_W.norm() > config.smoother.max_speed || !res.latest.state.T_W_B.matrix().allFinite()) {
    // Divergence or a rejected keyframe: restart the window from the IMU prediction.
    spdlog::error("smoother failed at t={:.3f} ({}): re-initializing from the IMU prediction", t_end,
                  res.ok ? "speed or state out of bounds" : res.message);
    NavState x = predicted;
    x.t = t_end;
    if (x.v_W.norm() > config.smoother.max_speed) x.v_W.setZero();
    startWindow(x, last_kf.bias);
    if (config.extrinsics.estimate_online) {
      spdlog::warn("the online extrinsic restarts from its prior (extrinsics.T_B_L)");
      T_B_L = smoother->extrinsic();
      T_B_L_sigma.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    updateHealth(t_end, "smoother re-initialized", HealthState::kError);
  } else {
    last_kf = res.latest;
    T_B_L = res.T_B_L;
    if (res.extrinsic_covariance_valid) T_B_L_sigma = res.extrinsic_covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    if (res.covariance_valid) last_kf_cov = res.covariance;
    if (velocity) wheel_ref = WheelGateReference{t_end, *wheel_speed, 0.0};
  }
  if (have_scan || !standstill) prev_cloud = pp.cloud;  // standing still, an empty scan keeps the last target
  if (have_scan) {
    keyframe_clouds.emplace_back(t_end, pp.cloud);
    const std::size_t keep = static_cast<std::size_t>(std::max(1, config.long_baseline.keyframes));
    while (keyframe_clouds.size() > keep) keyframe_clouds.pop_front();
  }
  prev_kf_time = t_end;
  imu.dropBefore(t_end - 0.5);
  restartOutput(last_kf.state, last_kf.bias, last_kf_cov);

  if (lidar) {
    consecutive_lidar_failures = 0;
  } else {
    ++consecutive_lidar_failures;
  }
  health.kappa = obs.kappa;
  health.gicp_ms = frontend_ms;
  health.smoother_ms = backend_ms;
  health.scans_processed = summary.keyframes;
  health.scans_without_lidar_factor = summary.scans_without_lidar_factor;
  HealthState state = HealthState::kOk;
  std::string reason;
  if (!lidar) {
    state = consecutive_lidar_failures >= static_cast<std::size_t>(config.lidar_acceptance.max_consecutive_failures)
                ? HealthState::kError
                : HealthState::kWarn;
    reason = "lidar measurement rejected: " + reject_reason;
  } else if (after_gap) {
    state = HealthState::kWarn;
    reason = "lidar gap before this scan";
  } else if (obs.degenerate) {
    state = HealthState::kWarn;
    reason = "low observability (kappa above threshold)";
  }
  updateHealth(t_end, reason, state);
  if (callbacks.on_health) callbacks.on_health(health);
  if (callbacks.on_observability) callbacks.on_observability(obs);
  if (callbacks.on_keyframe) {
    callbacks.on_keyframe(
        {t_end, last_kf.state.T_W_B, last_kf.state.v_W, last_kf.bias, T_B_L, lidar.has_value(), standstill, T_B_L_sigma});
  }
}

void Estimator::Impl::processScanToScan(const LidarScan& scan, double t_end) {
  const auto t_start = Clock::now();
  const RangeLimits range{config.lidar.min_range, config.lidar.max_range};
  const bool first = !have_keyframe;
  const double dt = first ? 0.0 : t_end - prev_kf_time;

  LidarMotion motion;
  Pose guess = Pose::Identity();
  if (no_imu_mode) {
    if (first) {
      initialized = true;
      T_W_L_chain = T_B_L;  // body starts at identity
    }
    // Constant velocity: the previous relative motion, as a twist over time.
    const Pose rel = last_rel_L;
    const double rel_dt = last_rel_dt;
    guess = constantVelocityGuess(rel, rel_dt, dt);
    if (rel_dt > 0.0 && config.preprocess.deskew) {
      const Vec6 xi = logSE3(rel) / rel_dt;  // per second, in L
      motion = [xi, t_end](double t) { return expSE3(xi * (t - t_end)); };
    }
  } else {
    NavState start;
    start.T_W_B = first ? init_state.T_W_B : T_W_L_chain * T_B_L.inverse();
    start.v_W = first ? init_state.v_W : s2s_v_W;
    const double t_from = first ? init_time : prev_kf_time;
    PoseTrack track;
    const Preintegration pre = integrateInterval(imu, imu_noise, start, init_bias, g_W, t_from, t_end, &track);
    const NavState predicted = pre.predict(start, init_bias, g_W);
    motion = motionFromTrack(track, t_end, T_B_L);
    if (first) {
      T_W_L_chain = predicted.T_W_B * T_B_L;
    } else {
      guess = (start.T_W_B * T_B_L).inverse() * (predicted.T_W_B * T_B_L);
    }
  }
  // The chain's predicted lidar pose at the scan end anchors the voxel grid (first scan: T_W_L_chain itself).
  const Vec3 grid_shift = config.preprocess.world_anchored_grid
                              ? Vec3(-((first ? T_W_L_chain : T_W_L_chain * guess).inverse().translation()))
                              : Vec3::Zero();
  PreprocessResult pp = preprocessScan(scan, config.preprocess, range, motion, grid_shift);

  bool used = false;
  ObservabilityOutput obs;
  obs.t = t_end;
  if (!first && prev_cloud && !prev_cloud->empty() && pp.cloud && !pp.cloud->empty()) {
    const GicpResult r = gicp.align(*prev_cloud, *pp.cloud, guess);
    const double ratio = static_cast<double>(r.num_inliers) / static_cast<double>(pp.cloud->size());
    Pose rel = guess;
    if (static_cast<int>(r.num_inliers) >= config.lidar_acceptance.min_inliers && ratio >= config.lidar_acceptance.min_inlier_ratio) {
      rel = r.T_target_source;
      used = true;
    }
    const Vec3 p_before = (T_W_L_chain * T_B_L.inverse()).translation();
    T_W_L_chain = T_W_L_chain * rel;
    T_W_L_chain.linear() = orthonormalize(T_W_L_chain.linear());  // no drift off SO(3) over long chains
    const Vec3 p_after = (T_W_L_chain * T_B_L.inverse()).translation();
    s2s_v_W = dt > 0.0 ? Vec3((p_after - p_before) / dt) : Vec3::Zero();
    last_rel_L = rel;
    last_rel_dt = dt;
    const ObservabilityResult o = computeObservability(*pp.cloud, config.observability);
    obs.kappa = o.kappa;
    obs.eigenvalues = o.eigenvalues;
    obs.eigenvectors = o.eigenvectors;
    obs.degenerate = o.degenerate;
  }
  prev_cloud = pp.cloud;
  prev_kf_time = t_end;
  have_keyframe = true;
  imu.dropBefore(t_end - 0.5);
  ++summary.keyframes;
  if (!first && !used) ++summary.scans_without_lidar_factor;
  frontend_ms_sum += msSince(t_start);

  // Scan-to-scan outputs at the scan rate.
  OdometryOutput out;
  out.t = t_end;
  out.T_W_B = T_W_L_chain * T_B_L.inverse();
  out.v_W = s2s_v_W;
  out.health = used || first ? HealthState::kOk : HealthState::kWarn;
  ++summary.odometry_outputs;
  if (callbacks.on_odometry) callbacks.on_odometry(out);
  if (callbacks.on_observability && !first) callbacks.on_observability(obs);
  if (callbacks.on_keyframe) callbacks.on_keyframe({t_end, out.T_W_B, out.v_W, init_bias, T_B_L, used});
  updateHealth(t_end, used || first ? "" : "GICP rejected: constant-velocity/IMU guess used", out.health);
}

void Estimator::Impl::startWindow(const NavState& x, const ImuBias& bias) {
  smoother->initialize(x, bias);
  wheel_ref.reset();
  keyframe_clouds.clear();
  last_kf = smoother->latest();
}

std::optional<LidarMeasurement> Estimator::Impl::lidarMeasurement(const GicpResult& r, const Pose& guess,
                                                                  std::size_t source_size, std::string* reject_reason,
                                                                  bool* degenerate_removed) const {
  const Vec6 dev = boxMinus(guess, r.T_target_source);
  const double ratio = static_cast<double>(r.num_inliers) / static_cast<double>(std::max<std::size_t>(1, source_size));
  if (static_cast<int>(r.num_inliers) < config.lidar_acceptance.min_inliers || ratio < config.lidar_acceptance.min_inlier_ratio) {
    *reject_reason = "too few GICP inliers (" + std::to_string(r.num_inliers) + ")";
    return std::nullopt;
  }
  if (dev.tail<3>().norm() > config.lidar_acceptance.max_guess_deviation_translation ||
      dev.head<3>().norm() > config.lidar_acceptance.max_guess_deviation_rotation) {
    *reject_reason = "GICP result far from the IMU guess";
    return std::nullopt;
  }
  if (!r.H.allFinite()) {
    *reject_reason = "GICP Hessian not finite";
    return std::nullopt;
  }
  LidarMeasurement m;
  m.T_Lprev_Lcurr = r.T_target_source;
  m.information = 0.5 * (r.H + r.H.transpose());  // the smoother applies smoother.lidar_covariance_scale
  if (config.degeneracy.enabled) {
    const DegeneracyResult dr =
        removeDegenerateInformation(m.information, config.degeneracy.ratio, config.degeneracy.weight);
    if (!dr.degenerate_directions.empty()) {
      m.information = dr.information;
      if (degenerate_removed) *degenerate_removed = true;
    }
  }
  return m;
}

std::optional<LidarLink> Estimator::Impl::longBaselineLink(const PreprocessedCloud& cloud, const Pose& T_Lprev_Lcurr) {
  const LongBaselineConfig& o = config.long_baseline;
  const std::size_t n = static_cast<std::size_t>(o.keyframes);
  if (n < 2 || keyframe_clouds.size() < n || cloud.empty()) return std::nullopt;
  if ((summary.keyframes + 1) % static_cast<std::size_t>(o.every) != 0) return std::nullopt;
  const auto& [t_from, target] = keyframe_clouds[keyframe_clouds.size() - n];
  // The older keyframe's smoothed pose (it must still be in the window).
  std::optional<Pose> T_W_Bfrom;
  for (const KeyframeEstimate& k : smoother->keyframes()) {
    if (k.state.t == t_from) T_W_Bfrom = k.state.T_W_B;
  }
  if (!T_W_Bfrom) return std::nullopt;
  const Pose guess = (*T_W_Bfrom * T_B_L).inverse() * (last_kf.state.T_W_B * T_B_L) * T_Lprev_Lcurr;
  const GicpResult r = gicp.align(*target, cloud, guess);
  std::string why;
  const std::optional<LidarMeasurement> m = lidarMeasurement(r, guess, cloud.size(), &why, nullptr);
  if (!m) {
    spdlog::debug("long-baseline lidar factor from t={:.3f} rejected: {}", t_from, why);
    ++summary.long_baseline_rejected;
    return std::nullopt;
  }
  return LidarLink{t_from, *m};
}

std::optional<double> Estimator::Impl::wheelSpeedOver(double a, double b) const {
  if (!config.wheel_factor.enabled) return std::nullopt;
  double sum = 0.0;
  std::size_t n = 0;
  for (const WheelSample& w : wheel) {
    if (w.t >= a && w.t <= b) {
      sum += w.v_forward;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return config.wheel.speed_scale * sum / static_cast<double>(n);
}

bool Estimator::Impl::wheelGateAccepts(double t, double v_wheel, bool imu_gap) const {
  const WheelFactorConfig& o = config.wheel_factor;
  // No test without a recent reference or across an IMU gap (no prediction to test against).
  if (o.gate_speed <= 0.0 || imu_gap || !wheel_ref || t - wheel_ref->t > o.gate_max_duration) return true;
  const double innovation = (v_wheel - wheel_ref->v_wheel) - wheel_ref->imu_dv;
  if (std::abs(innovation) <= o.gate_speed) return true;
  spdlog::debug("wheel factor at t={:.3f} skipped: the wheel speed changed {:.3f} m/s more than the IMU's since t={:.3f}",
                t, innovation, wheel_ref->t);
  return false;
}

double Estimator::Impl::forwardSpeed(const NavState& x) const {
  const Vec3 v_B = x.T_W_B.linear().transpose() * x.v_W;
  return (config.wheel.T_B_wheel.toPose().linear().transpose() * v_B).x();
}

bool Estimator::Impl::standstillWithin(double a, double b) const {
  const ZeroVelocityConfig& o = config.zero_velocity;
  if (last_kf.state.v_W.norm() > o.max_speed) return false;
  // IMU: every sample of the interval close to the interval's mean.
  Vec3 w_mean = Vec3::Zero(), a_mean = Vec3::Zero();
  std::size_t n = 0;
  for (const ImuSample& s : imu.samples()) {
    if (s.t < a || s.t > b) continue;
    w_mean += s.omega_B;
    a_mean += s.acc_B;
    ++n;
  }
  if (n < 3) return false;
  w_mean /= static_cast<double>(n);
  a_mean /= static_cast<double>(n);
  for (const ImuSample& s : imu.samples()) {
    if (s.t < a || s.t > b) continue;
    if ((s.omega_B - w_mean).norm() > o.max_gyro_deviation) return false;
    if ((s.acc_B - a_mean).norm() > o.max_accel_deviation) return false;
  }
  // Wheels, when they cover the interval: all at rest.
  std::size_t nw = 0;
  for (const WheelSample& w : wheel) {
    if (w.t < a - 0.05 || w.t > b + 0.05) continue;
    if (std::abs(w.v_forward) > o.max_wheel_speed || std::abs(w.yaw_rate) > o.max_wheel_yaw_rate) return false;
    ++nw;
  }
  if (nw == 0 && o.require_wheels) return false;
  return true;
}

}  // namespace lion
