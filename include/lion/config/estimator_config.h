#pragma once
/// Estimator sections of the config: preprocess, gicp, observability, smoother, init.
#include <array>
#include <string>

#include "lion/config/field.h"

namespace lion {

/// Robust kernel of a least-squares residual.
enum class RobustKernel { kNone, kHuber, kCauchy };
constexpr std::array<const char*, 3> enumNames(RobustKernel) { return {"none", "huber", "cauchy"}; }

/// Which matrix the observability score kappa is the condition number of: kPaper A_tt,
/// kSchur its Schur complement A_tt - A_rt^T A_rr^-1 A_rt (rotation eliminated).
enum class ObservabilityMetric { kPaper, kSchur };
constexpr std::array<const char*, 2> enumNames(ObservabilityMetric) { return {"paper", "schur"}; }

/// Scan preprocessing: deskew, voxel grid, per-point covariances.
struct PreprocessConfig : cfg::Section {
  double voxel_size = 0.5;
  bool deskew = true;
  double deskew_time_step = 1.0e-4;
  int covariance_neighbors = 10;
  double covariance_epsilon = 1.0e-3;
  bool world_anchored_grid = true;

  template <class V>
  void visit(V& v) {
    v("voxel_size", voxel_size, cfg::range(0.01, 10.0), "voxel-grid leaf size for registration [m]");
    v("world_anchored_grid", world_anchored_grid, cfg::any(),
      "anchor the voxel grid in the world (shifted by the predicted lidar position), not in the sensor: "
      "a sensor-fixed grid biases scan matching on plain walls towards zero motion");
    v("deskew", deskew, cfg::any(), "undistort each point to the scan end time");
    v("deskew_time_step", deskew_time_step, cfg::range(0.0, 0.01),
      "deskew evaluates the motion at knots this far apart (nearest knot per point); 0: at every point time [s]");
    v("covariance_neighbors", covariance_neighbors, cfg::range(5, 100), "nearest neighbours for a point's covariance");
    v("covariance_epsilon", covariance_epsilon, cfg::range(1.0e-6, 1.0),
      "GICP regularization: covariance eigenvalues become (1, 1, epsilon) (plane-like)");
  }
};

/// What the LION estimator registers each scan against: the previous keyframe's scan (the
/// paper's front-end) or the local map of recent keyframes (lion/lidar/local_map.h).
enum class FrontendRegistration { kScanToScan, kScanToMap };
constexpr std::array<const char*, 2> enumNames(FrontendRegistration) { return {"scan-to-scan", "scan-to-map"}; }

/// The LION estimator's lidar front-end.
struct FrontendConfig : cfg::Section {
  FrontendRegistration registration = FrontendRegistration::kScanToMap;

  template <class V>
  void visit(V& v) {
    v("registration", registration, cfg::any(),
      "scan-to-map: GICP against the local map (local_map), an absolute lidar factor in W; scan-to-scan: GICP "
      "against the previous keyframe, a relative factor (the paper's front-end; needed by extrinsics.estimate_online)");
  }
};

/// The local map of the scan-to-map front-end: the deskewed keyframe points in W with their
/// GICP covariances, in a voxel hash (lion/lidar/local_map.h).
struct LocalMapConfig : cfg::Section {
  double voxel_size = 1.0;
  int max_points_per_voxel = 20;
  double min_point_distance = 0.2;
  double radius = 60.0;
  int max_points = 200000;

  template <class V>
  void visit(V& v) {
    v("voxel_size", voxel_size, cfg::range(0.05, 20.0), "edge of a map voxel (the hash cell) [m]");
    v("max_points_per_voxel", max_points_per_voxel, cfg::range(1, 20), "points a voxel keeps at most (the first ones)");
    v("min_point_distance", min_point_distance, cfg::range(0.0, 20.0),
      "a new point closer than this to a point of its voxel is not added [m]");
    v("radius", radius, cfg::range(1.0, 10000.0),
      "voxels farther than this from the latest keyframe's lidar position are removed [m]");
    v("max_points", max_points, cfg::range(100, 100000000),
      "point budget: beyond it the voxels farthest from the lidar are removed");
  }
};

/// Scan registration (generalized ICP), against the previous scan or the local map.
struct GicpConfig : cfg::Section {
  double max_correspondence_distance = 1.0;
  int max_iterations = 30;
  double rotation_epsilon = 1e-4;
  double translation_epsilon = 1e-4;
  RobustKernel robust_kernel = RobustKernel::kHuber;
  double robust_kernel_width = 1.0;
  int num_threads = 1;

  template <class V>
  void visit(V& v) {
    v("max_correspondence_distance", max_correspondence_distance, cfg::positive(), "nearest-neighbour search radius [m]");
    v("max_iterations", max_iterations, cfg::range(1, 1000), "Gauss-Newton iterations at most");
    v("rotation_epsilon", rotation_epsilon, cfg::positive(), "convergence: rotation increment below this [rad]");
    v("translation_epsilon", translation_epsilon, cfg::positive(), "convergence: translation increment below this [m]");
    v("robust_kernel", robust_kernel, cfg::any(), "robust kernel on the Mahalanobis residual norm");
    v("robust_kernel_width", robust_kernel_width, cfg::positive(), "robust kernel width on the Mahalanobis residual norm");
    v("num_threads", num_threads, cfg::range(1, 256), "TBB threads (results identical for any count)");
  }
};

/// The observability score kappa(A_tt) of a scan.
struct ObservabilityConfig : cfg::Section {
  ObservabilityMetric metric = ObservabilityMetric::kPaper;
  double kappa_threshold = 10.0;

  template <class V>
  void visit(V& v) {
    v("metric", metric, cfg::any(), "paper: kappa of A_tt; schur: kappa of A_tt - A_rt^T A_rr^-1 A_rt");
    v("kappa_threshold", kappa_threshold, cfg::atLeast(1.0), "a scan with kappa above this is degenerate (low observability)");
  }
};

/// The fixed-lag smoother (Ceres) over keyframes: IMU, lidar and wheel factors.
struct SmootherConfig : cfg::Section {
  double window = 3.0;
  int max_iterations = 10;
  int num_threads = 1;
  double lidar_covariance_scale = 100.0;
  bool marginalize = true;
  bool compute_covariance = false;
  RobustKernel lidar_robust_kernel = RobustKernel::kNone;
  double lidar_robust_width = 3.0;
  double max_speed = 80.0;

  template <class V>
  void visit(V& v) {
    v("window", window, cfg::range(0.2, 60.0), "fixed-lag window [s]");
    v("max_iterations", max_iterations, cfg::range(1, 1000), "Ceres iterations per keyframe");
    v("num_threads", num_threads, cfg::range(1, 256), "Ceres threads");
    v("lidar_covariance_scale", lidar_covariance_scale, cfg::positive(),
      "multiplies the GICP-Hessian covariance of a lidar factor (the Hessian treats every point's error as "
      "independent and over-states the information)");
    v("marginalize", marginalize, cfg::any(),
      "states leaving the window are marginalized into a prior (false: dropped, the oldest pose held fixed)");
    v("compute_covariance", compute_covariance, cfg::any(), "6x6 covariance of the latest pose after each solve");
    v("lidar_robust_kernel", lidar_robust_kernel, cfg::any(), "robust kernel of the lidar factor, on the whitened residual norm");
    v("lidar_robust_width", lidar_robust_width, cfg::positive(), "width of the lidar factor's robust kernel [sigmas]");
    v("max_speed", max_speed, cfg::positive(),
      "a solution faster than this is divergence: the window restarts from the IMU prediction [m/s]");
  }
};

/// Static initialization from the first IMU data: gravity direction and gyro bias.
struct InitConfig : cfg::Section {
  double static_duration = 1.0;
  double static_gyro_threshold = 0.05;
  double static_accel_threshold = 0.2;
  double accel_magnitude_tolerance = 0.5;
  double max_gyro_bias = 0.025;

  template <class V>
  void visit(V& v) {
    v("static_duration", static_duration, cfg::range(0.1, 30.0), "IMU data used for gravity and gyro bias [s]");
    v("static_gyro_threshold", static_gyro_threshold, cfg::positive(), "max angular-rate std for a static start [rad/s]");
    v("static_accel_threshold", static_accel_threshold, cfg::positive(), "max specific-force std for a static start [m/s^2]");
    v("accel_magnitude_tolerance", accel_magnitude_tolerance, cfg::positive(),
      "|mean specific force| may differ from imu.gravity by this much, else a warning [m/s^2]");
    v("max_gyro_bias", max_gyro_bias, cfg::positive(),
      "a static start's mean angular rate above this is reported (WARN): a steady turn at the start looks like a "
      "gyro bias [rad/s]");
  }
};

/// What the run's health calls trouble (lion/estimator/health_monitor.h): how long the
/// estimate may coast on the IMU without a lidar factor, how long lidar scans may arrive
/// without a keyframe, and the speed and acceleration no platform reaches.
struct HealthConfig : cfg::Section {
  double max_dead_reckoning = 3.0;
  double max_keyframe_interval = 3.0;
  double max_speed = 60.0;
  double max_acceleration = 50.0;

  template <class V>
  void visit(V& v) {
    v("max_dead_reckoning", max_dead_reckoning, cfg::positive(),
      "longer without a lidar factor (IMU or constant-velocity dead reckoning) is an ERROR [s]");
    v("max_keyframe_interval", max_keyframe_interval, cfg::positive(),
      "longer without a keyframe while lidar scans arrive (keyframe starvation) is an ERROR [s]");
    v("max_speed", max_speed, cfg::positive(), "a keyframe faster than this is implausible: WARN [m/s]");
    v("max_acceleration", max_acceleration, cfg::positive(),
      "a velocity change between keyframes faster than this is implausible: WARN [m/s^2]");
  }
};

}  // namespace lion
