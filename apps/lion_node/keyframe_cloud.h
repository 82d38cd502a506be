#pragma once
/// The `~cloud` output of lion_node (ROS-free): the scan of each keyframe, range-cropped,
/// deskewed to the scan end, voxel-downsampled and put in the odometry frame W.
///
/// The Estimator does not hand out its preprocessed cloud, so this redoes the cheap part
/// of lidar/preprocess (crop, deskew, voxel grid; no covariances) on the input scan. The
/// deskew motion is interpolated between the previous and this keyframe's smoothed poses
/// (the estimator deskews with the IMU prediction instead), and the scan end pose is the
/// keyframe's T_W_B * T_B_L: what rviz shows is the map as the smoother placed it.
#include <Eigen/Core>
#include <deque>
#include <optional>
#include <vector>

#include "lion/core/types.h"
#include "lion/estimator/outputs.h"

namespace lion::node {

struct KeyframeCloudOptions {
  double voxel_size = 0.5;        ///< [m]
  double min_range = 0.5;         ///< [m]
  double max_range = 100.0;       ///< [m]
  double deskew_time_step = 0.0;  ///< as PreprocessConfig::deskew_time_step [s]
  std::size_t max_pending = 20;   ///< scans kept while waiting for their keyframe
};

class KeyframeCloud {
 public:
  explicit KeyframeCloud(KeyframeCloudOptions options);
  /// Keeps the scan until the keyframe at its end time arrives.
  void addScan(const LidarScan& scan);
  /// The cloud of the scan ending at kf.t, in W (empty optional when that scan was not
  /// kept). Always call it for every keyframe: it tracks the previous keyframe pose.
  std::optional<std::vector<Eigen::Vector3f>> onKeyframe(const KeyframeOutput& kf);

 private:
  KeyframeCloudOptions options_;
  std::deque<std::pair<double, LidarScan>> scans_;  ///< (scanEndTime, scan)
  bool have_prev_ = false;
  double prev_t_ = 0.0;
  Pose prev_T_W_L_ = Pose::Identity();
};

}  // namespace lion::node
