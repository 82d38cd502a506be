#include "scan_to_scan.h"

#include "lion/imu/imu_noise_config.h"
#include "lion/lidar/imu_guess.h"
#include "lion/lidar/observability.h"

namespace lion {

ScanToScanOdometry::ScanToScanOdometry(const LionConfig& c)
    : preprocess_(c.preprocess),
      range_{c.lidar.min_range, c.lidar.max_range},
      acceptance_(c.lidar_acceptance, c.degeneracy),
      observability_(c.observability),
      imu_noise_(imuNoiseFromConfig(c.imu)),
      g_W_(0.0, 0.0, -c.imu.gravity),
      T_B_L_(c.extrinsics.T_B_L.toPose()),
      gicp_(c.gicp),
      registration_(c.registration, c.gicp.max_correspondence_distance) {}

ScanToScanOdometry::Step ScanToScanOdometry::process(const LidarScan& scan, double t_end, const ImuBuffer& imu,
                                                     const InitialState& init) {
  Step step;
  step.first = !started_;
  const double dt = step.first ? 0.0 : t_end - prev_t_;
  if (step.first && without_imu_) T_W_L_chain_ = T_B_L_;  // body starts at identity
  const Prediction p = without_imu_ ? predictWithoutImu(t_end, dt) : predictWithImu(t_end, imu, init);

  // The chain's predicted lidar pose at the scan end anchors the voxel grid (first scan: T_W_L_chain itself).
  const Vec3 grid_shift = preprocess_.world_anchored_grid
                              ? Vec3(-((step.first ? T_W_L_chain_ : T_W_L_chain_ * p.guess).inverse().translation()))
                              : Vec3::Zero();
  PreprocessResult pp = preprocessScan(scan, preprocess_, range_, p.motion, grid_shift);

  step.observability.t = t_end;
  if (!step.first && prev_cloud_ && !prev_cloud_->empty() && pp.cloud && !pp.cloud->empty()) {
    step.matched = true;
    step.outcome = extendChain(*pp.cloud, p.guess, dt, step.observability);
    step.used = step.outcome != RegistrationOutcome::kFailed;
  }
  prev_cloud_ = pp.cloud;
  prev_t_ = t_end;
  started_ = true;

  step.odometry.t = t_end;
  step.odometry.T_W_B = T_W_L_chain_ * T_B_L_.inverse();
  step.odometry.v_W = v_W_;
  step.odometry.health = step.used || step.first ? HealthState::kOk : HealthState::kWarn;
  return step;
}

ScanToScanOdometry::Prediction ScanToScanOdometry::predictWithoutImu(double t_end, double dt) const {
  // Constant velocity: the previous relative motion, as a twist over time.
  Prediction p;
  const Pose rel = last_rel_L_;
  const double rel_dt = last_rel_dt_;
  p.guess = constantVelocityGuess(rel, rel_dt, dt);
  if (rel_dt > 0.0 && preprocess_.deskew) {
    const Vec6 xi = logSE3(rel) / rel_dt;  // per second, in L
    p.motion = [xi, t_end](double t) { return expSE3(xi * (t - t_end)); };
  }
  return p;
}

ScanToScanOdometry::Prediction ScanToScanOdometry::predictWithImu(double t_end, const ImuBuffer& imu,
                                                                  const InitialState& init) {
  const bool first = !started_;
  Prediction p;
  NavState start;
  start.T_W_B = first ? init.state.T_W_B : T_W_L_chain_ * T_B_L_.inverse();
  start.v_W = first ? init.state.v_W : v_W_;
  const double t_from = first ? init.t : prev_t_;
  PoseTrack track;
  const Preintegration pre = preintegrate(imu, imu_noise_, start, init.bias, g_W_, t_from, t_end, track);
  const NavState predicted = pre.predict(start, init.bias, g_W_);
  p.motion = motionFromTrack(track, t_end, T_B_L_);
  if (first) {
    T_W_L_chain_ = predicted.T_W_B * T_B_L_;
  } else {
    p.guess = (start.T_W_B * T_B_L_).inverse() * (predicted.T_W_B * T_B_L_);
  }
  return p;
}

RegistrationOutcome ScanToScanOdometry::extendChain(const PreprocessedCloud& cloud, const Pose& guess, double dt,
                                                   ObservabilityOutput& obs) {
  const auto align = [&](const Pose& g) { return gicp_.align(*prev_cloud_, cloud, g); };
  const auto check = [&](const GicpResult& r) {
    LidarCheck c;
    c.inliers = r.num_inliers;
    if (!acceptance_.enoughInliers(r, cloud.size())) {
      c.rejection = LidarRejection::kTooFewInliers;
    } else if (!r.T_target_source.matrix().allFinite()) {
      c.rejection = LidarRejection::kHessianNotFinite;
    } else {
      c.measurement = LidarMeasurement{r.T_target_source, Mat6::Identity()};
    }
    return c;
  };
  const RegistrationResult reg = registration_.align(gicp_, guess, {Pose::Identity()}, align, check);
  const bool used = reg.outcome != RegistrationOutcome::kFailed;
  const Pose rel = used ? reg.gicp.T_target_source : guess;
  const Vec3 p_before = (T_W_L_chain_ * T_B_L_.inverse()).translation();
  T_W_L_chain_ = T_W_L_chain_ * rel;
  T_W_L_chain_.linear() = orthonormalize(T_W_L_chain_.linear());  // no drift off SO(3) over long chains
  const Vec3 p_after = (T_W_L_chain_ * T_B_L_.inverse()).translation();
  v_W_ = dt > 0.0 ? Vec3((p_after - p_before) / dt) : Vec3::Zero();
  last_rel_L_ = rel;
  last_rel_dt_ = dt;
  const ObservabilityResult o = computeObservability(cloud, observability_);
  obs.kappa = o.kappa;
  obs.eigenvalues = o.eigenvalues;
  obs.eigenvectors = o.eigenvectors;
  obs.degenerate = o.degenerate;
  obs.kappa_scan = o.kappa;
  return reg.outcome;
}

}  // namespace lion
