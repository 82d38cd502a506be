#pragma once
/// Estimator sections of the config: preprocess, gicp, observability, smoother, init.
#include <string>

#include "lion/config/field.h"

namespace lion {

struct PreprocessConfig : cfg::Section {
  double voxel_size = 0.5;              ///< voxel-grid leaf size for registration [m]
  bool deskew = true;                   ///< undistort each point to the scan end time
  /// Deskew evaluates the motion at knots this far apart and moves each point with its
  /// nearest knot; 0 evaluates it at every distinct point time (exact, slower) [s].
  double deskew_time_step = 1.0e-4;
  int covariance_neighbors = 10;        ///< k nearest neighbours for per-point covariances
  /// GICP regularization: covariance eigenvalues become (1, 1, eps) (plane-like) [-].
  double covariance_epsilon = 1.0e-3;
  /// Anchor the voxel grid in the world (shifted by the predicted lidar position) instead
  /// of the sensor: a sensor-fixed grid samples plain walls at the same sensor-frame
  /// places every scan, which biases scan matching towards zero motion (lidar slip).
  bool world_anchored_grid = true;

  template <class V>
  void visit(V& v) {
    v("voxel_size", voxel_size, cfg::range(0.01, 10.0));
    v("world_anchored_grid", world_anchored_grid);
    v("deskew", deskew);
    v("deskew_time_step", deskew_time_step, cfg::range(0.0, 0.01));
    v("covariance_neighbors", covariance_neighbors, cfg::range(5, 100));
    v("covariance_epsilon", covariance_epsilon, cfg::range(1.0e-6, 1.0));
  }
};

struct GicpConfig : cfg::Section {
  double max_correspondence_distance = 1.0;  ///< [m]
  int max_iterations = 30;
  double rotation_epsilon = 1e-4;       ///< convergence: rotation increment [rad]
  double translation_epsilon = 1e-4;    ///< convergence: translation increment [m]
  std::string robust_kernel = "huber";  ///< none | huber | cauchy
  double robust_kernel_width = 1.0;     ///< on the Mahalanobis residual norm
  int num_threads = 1;                  ///< TBB threads (results identical for any count)

  template <class V>
  void visit(V& v) {
    v("max_correspondence_distance", max_correspondence_distance, cfg::positive());
    v("max_iterations", max_iterations, cfg::range(1, 1000));
    v("rotation_epsilon", rotation_epsilon, cfg::positive());
    v("translation_epsilon", translation_epsilon, cfg::positive());
    v("robust_kernel", robust_kernel, cfg::oneOf({"none", "huber", "cauchy"}));
    v("robust_kernel_width", robust_kernel_width, cfg::positive());
    v("num_threads", num_threads, cfg::range(1, 256));
  }
};

struct ObservabilityConfig : cfg::Section {
  /// "paper": kappa of A_tt; "schur": kappa of A_tt - A_rt^T A_rr^-1 A_rt.
  std::string metric = "paper";
  double kappa_threshold = 10.0;        ///< above this LION reports low observability

  template <class V>
  void visit(V& v) {
    v("metric", metric, cfg::oneOf({"paper", "schur"}));
    v("kappa_threshold", kappa_threshold, cfg::atLeast(1.0));
  }
};

struct SmootherConfig : cfg::Section {
  double window = 3.0;                  ///< fixed-lag window [s]
  int max_iterations = 10;              ///< Ceres iterations per scan
  int num_threads = 1;
  /// Multiplies the GICP-Hessian covariance. The Hessian treats every point's error as
  /// independent, which over-states the information (measured: with 1 the online
  /// extrinsic drifts 1 m off in tunnel-a1, LION drifts 10.6 % in its first 60 s; with 100:
  /// 2.4 %, extrinsic within 7 cm). Until session 3 the estimator divided by this scale and
  /// the smoother divided again: the configured 10 acted as 100, which is what was
  /// measured; the default is now the 100 that was in effect.
  double lidar_covariance_scale = 100.0;
  /// true: states leaving the window are marginalized into a prior (Schur complement);
  /// false: they are dropped and the oldest remaining pose is held fixed (a baseline).
  bool marginalize = true;
  bool compute_covariance = false;      ///< 6x6 covariance of the latest pose after each solve (~2.5 ms)
  /// Robust kernel of the lidar relative-pose factor, on the whitened residual norm [sigmas].
  std::string lidar_robust_kernel = "none";  ///< none | huber | cauchy
  double lidar_robust_width = 3.0;

  template <class V>
  void visit(V& v) {
    v("window", window, cfg::range(0.2, 60.0));
    v("max_iterations", max_iterations, cfg::range(1, 1000));
    v("num_threads", num_threads, cfg::range(1, 256));
    v("lidar_covariance_scale", lidar_covariance_scale, cfg::positive());
    v("marginalize", marginalize);
    v("compute_covariance", compute_covariance);
    v("lidar_robust_kernel", lidar_robust_kernel, cfg::oneOf({"none", "huber", "cauchy"}));
    v("lidar_robust_width", lidar_robust_width, cfg::positive());
  }
};

struct InitConfig : cfg::Section {
  double static_duration = 1.0;         ///< IMU data used for gravity and gyro bias [s]
  double static_gyro_threshold = 0.05;  ///< max angular-rate std for a static start [rad/s]
  double static_accel_threshold = 0.2;  ///< max specific-force std for a static start [m/s^2]
  /// |mean specific force| may differ from imu.gravity by this much, else a warning [m/s^2]
  double accel_magnitude_tolerance = 0.5;

  template <class V>
  void visit(V& v) {
    v("static_duration", static_duration, cfg::range(0.1, 30.0));
    v("static_gyro_threshold", static_gyro_threshold, cfg::positive());
    v("static_accel_threshold", static_accel_threshold, cfg::positive());
    v("accel_magnitude_tolerance", accel_magnitude_tolerance, cfg::positive());
  }
};

}  // namespace lion
