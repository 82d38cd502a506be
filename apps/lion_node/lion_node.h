#pragma once
/// lion_node: LION on live ROS1 topics. Subscriber callbacks convert the messages
/// (lion/io/ros_convert.h) into the reordering buffer (LiveInput); one worker thread feeds
/// it (lion/pipeline/feed.h) into the pipeline of ~method (lion, scan-to-scan, wio, hero)
/// and publishes what the pipeline emits:
///   ~odometry  nav_msgs/Odometry at IMU rate (pose covariance from the estimator)
///   /tf        odom_frame -> base_frame (tf2_msgs/TFMessage, as tf2_ros would send it)
///   ~keyframes nav_msgs/Path of the smoothed keyframe poses
///   ~cloud     each keyframe's scan, deskewed and downsampled, in odom_frame
///   ~health    diagnostic_msgs/DiagnosticArray: estimator health, kappa, input rates,
///              gaps, buffer and drop counters, active source
#include <ros/ros.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "keyframe_cloud.h"
#include "lion/io/ros_convert.h"
#include "lion/pipeline/pipeline.h"
#include "live_input.h"
#include "node_settings.h"

namespace lion::node {

class LionNode {
 public:
  LionNode(ros::NodeHandle nh, ros::NodeHandle pnh, NodeSettings settings);
  ~LionNode();
  LionNode(const LionNode&) = delete;
  LionNode& operator=(const LionNode&) = delete;

 private:
  using WallClock = std::chrono::steady_clock;

  // Subscriber side (ROS spinner thread).
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onLidar(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void onWheel(const nav_msgs::Odometry::ConstPtr& msg);

  // Pipeline side (worker thread).
  void run();
  void onMessage(const SensorMessage& msg);
  void publishOdometry(const OdometryOutput& o);
  void publishKeyframe(const KeyframeOutput& k);
  void onHealth(const HealthOutput& h);
  void publishHealth();
  bool supervised() const { return settings_.method == PipelineMethod::kHero; }
  /// The odometry source on the output: the supervisor's active source with ~method hero,
  /// else the method.
  std::string activeSource() const { return supervised() ? active_source_ : std::string(toString(settings_.method)); }

  NodeSettings settings_;
  ros::NodeHandle nh_, pnh_;
  ros::Subscriber imu_sub_, lidar_sub_, wheel_sub_;
  ros::Publisher odom_pub_, tf_pub_, path_pub_, cloud_pub_, health_pub_;

  CloudDecoder decoder_;                 ///< spinner thread only
  std::atomic<std::size_t> decode_errors_{0};

  LiveInput input_;

  // Worker-thread state.
  std::unique_ptr<OdometryPipeline> pipeline_;
  std::string active_source_ = "none";
  std::size_t switches_ = 0;
  std::string last_switch_;
  KeyframeCloud cloud_;
  nav_msgs::Path path_;
  HealthOutput health_;
  bool have_health_ = false;
  HealthState last_published_state_ = HealthState::kInitializing;
  std::size_t error_events_ = 0, smoother_resets_ = 0;
  std::size_t estimator_exceptions_ = 0;
  double latest_stamp_ = 0.0;            ///< newest stamp fed to the estimator [s]
  std::size_t odometry_published_ = 0;
  WallClock::time_point last_health_;
  ReorderStats last_period_stats_;       ///< counters at the previous ~health
  WallClock::time_point last_period_time_;
  std::size_t last_period_decode_errors_ = 0;
  std::thread worker_;
};

}  // namespace lion::node
