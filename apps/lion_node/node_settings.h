#pragma once
/// lion_node's settings: the LION config from the YAML file `lion run` uses (private
/// parameter ~config, a path), every key of which a private ROS parameter of the same
/// dotted path with '/' may override (e.g. ~imu/topic, ~gicp/max_iterations), plus the
/// node's own parameters (frames, method, buffer sizes).
#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "lion/config/lion_config.h"
#include "lion/pipeline/pipeline.h"
#include "reorder_buffer.h"

namespace lion::node {

struct NodeSettings {
  std::string config_path;              ///< "" = built-in defaults
  LionConfig config;
  /// ~method: lion | scan-to-scan | wio | hero (LION and WIO under the HeRO supervisor, hero section).
  PipelineMethod method = PipelineMethod::kLion;
  std::string odom_frame = "odom";      ///< W
  std::string base_frame = "base_link"; ///< B, the IMU body (the estimator's pose is T_W_B)
  bool publish_tf = true;
  ReorderOptions reorder;
  double idle_flush = 0.5;              ///< release held messages after this long without input [s wall]
  double health_period = 1.0;           ///< ~health at least this often [s wall]
  double stale_input = 1.0;             ///< no input for this long: WARN [s wall]
  double cloud_voxel = 0.0;             ///< ~cloud voxel size [m]; 0 = preprocess.voxel_size
  std::size_t max_path_poses = 10000;   ///< ~keyframes keeps the newest this many
  int imu_queue = 2000, lidar_queue = 50, wheel_queue = 1000;  ///< subscriber queues
  std::vector<std::string> overridden;  ///< config keys set from ROS parameters
};

/// Reads the settings from the private node handle; throws ConfigError or
/// std::invalid_argument naming the bad parameter.
NodeSettings loadNodeSettings(const ros::NodeHandle& pnh);

}  // namespace lion::node
