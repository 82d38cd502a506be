// lion_node: subscribers -> reorder buffer -> worker thread -> pipeline -> publishers.
#include "lion_node.h"

#include <cstdio>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>

#include "lion/io/bag_reader.h"  // bagReaderOptionsFromConfig: the cloud decoding options
#include "lion/pipeline/factory.h"
#include "lion/pipeline/feed.h"
#include "ros_outputs.h"

namespace lion::node {
namespace {

KeyframeCloudOptions cloudOptions(const NodeSettings& s) {
  KeyframeCloudOptions o;
  o.voxel_size = s.cloud_voxel;
  o.min_range = s.config.lidar.min_range;
  o.max_range = s.config.lidar.max_range;
  o.deskew_time_step = s.config.preprocess.deskew_time_step;
  return o;
}

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

LiveInputOptions inputOptions(const NodeSettings& s) {
  LiveInputOptions o;
  o.reorder = s.reorder;
  o.idle_flush = s.idle_flush;
  return o;
}

}  // namespace

LionNode::LionNode(ros::NodeHandle nh, ros::NodeHandle pnh, NodeSettings settings)
    : settings_(std::move(settings)),
      nh_(nh),
      pnh_(pnh),
      decoder_(bagReaderOptionsFromConfig(settings_.config).cloud),
      input_(inputOptions(settings_)),
      cloud_(cloudOptions(settings_)) {
  PipelineSinks sinks;
  sinks.on_odometry = [this](const OdometryOutput& o) { publishOdometry(o); };
  sinks.on_keyframe = [this](const KeyframeOutput& k) { publishKeyframe(k); };
  sinks.on_health = [this](const HealthOutput& h) { onHealth(h); };
  sinks.on_switch = [this](const hero::SwitchRecord& r) {
    if (!r.from.empty()) ++switches_;
    active_source_ = r.to;
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.3f ", r.t);
    last_switch_ = buf + (r.from.empty() ? std::string("none") : r.from) + " -> " + r.to + ": " + r.reason;
    ROS_WARN("lion_node supervisor: %s", last_switch_.c_str());
    publishHealth();
  };
  pipeline_ = makePipeline(settings_.method, settings_.config, std::move(sinks));
  path_.header.frame_id = settings_.odom_frame;

  odom_pub_ = pnh_.advertise<nav_msgs::Odometry>("odometry", 400);
  path_pub_ = pnh_.advertise<nav_msgs::Path>("keyframes", 10, true);
  cloud_pub_ = pnh_.advertise<sensor_msgs::PointCloud2>("cloud", 5);
  health_pub_ = pnh_.advertise<diagnostic_msgs::DiagnosticArray>("health", 20, true);
  if (settings_.publish_tf) tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 400);

  last_health_ = last_period_time_ = WallClock::now();
  worker_ = std::thread([this] { run(); });

  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  const LionConfig& c = settings_.config;
  imu_sub_ = nh_.subscribe(c.imu.topic, static_cast<std::uint32_t>(settings_.imu_queue), &LionNode::onImu, this, hints);
  lidar_sub_ =
      nh_.subscribe(c.lidar.topic, static_cast<std::uint32_t>(settings_.lidar_queue), &LionNode::onLidar, this, hints);
  if (!c.wheel.topic.empty()) {
    wheel_sub_ =
        nh_.subscribe(c.wheel.topic, static_cast<std::uint32_t>(settings_.wheel_queue), &LionNode::onWheel, this, hints);
  }
  std::string overridden;
  for (const std::string& k : settings_.overridden) overridden += " " + k;
  ROS_INFO("lion_node (%s): config %s; imu %s, lidar %s, wheel %s; %s -> %s; reorder window %.3f s, at most %zu "
           "queued scans; overridden by parameters:%s",
           toString(settings_.method), settings_.config_path.empty() ? "(defaults)" : settings_.config_path.c_str(),
           c.imu.topic.c_str(), c.lidar.topic.c_str(), c.wheel.topic.c_str(), settings_.odom_frame.c_str(),
           settings_.base_frame.c_str(), settings_.reorder.window, settings_.reorder.max_queued_scans,
           overridden.empty() ? " none" : overridden.c_str());
}

LionNode::~LionNode() {
  input_.stop();
  if (worker_.joinable()) worker_.join();
}

// ---- subscriber side ---------------------------------------------------------------

void LionNode::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  SensorMessage s;
  s.kind = SensorMessage::Kind::kImu;
  s.t = stampSeconds(msg->header.stamp, ros::Time::now());
  s.imu = imuFromMsg(*msg, s.t);
  input_.push(std::move(s));
}

void LionNode::onWheel(const nav_msgs::Odometry::ConstPtr& msg) {
  SensorMessage s;
  s.kind = SensorMessage::Kind::kWheel;
  s.t = stampSeconds(msg->header.stamp, ros::Time::now());
  s.wheel = wheelFromMsg(*msg, s.t, settings_.config.wheel.speed_noise, settings_.config.wheel.yaw_rate_noise);
  input_.push(std::move(s));
}

void LionNode::onLidar(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  SensorMessage s;
  s.kind = SensorMessage::Kind::kLidar;
  s.t = stampSeconds(msg->header.stamp, ros::Time::now());
  try {
    RawPointCloud raw = rawCloudFromMsg(*msg);
    raw.stamp = s.t;
    s.lidar = decoder_.decode(raw, "topic " + settings_.config.lidar.topic);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "lion_node: cloud on %s at %.3f s cannot be decoded (scan skipped): %s",
                      settings_.config.lidar.topic.c_str(), s.t, e.what());
    ++decode_errors_;
    return;
  }
  input_.push(std::move(s));
}

// ---- worker side -------------------------------------------------------------------

void LionNode::run() {
  input_.on_poll = [this] {
    if (WallClock::now() - last_health_ >= std::chrono::duration<double>(settings_.health_period)) publishHealth();
  };
  FeedOptions fo;
  fo.finish = false;  // the input ends on shutdown
  fo.on_message = [this](const SensorMessage& msg) { onMessage(msg); };
  fo.on_error = [this](const SensorMessage& msg, const std::exception& e) {
    ++estimator_exceptions_;
    ROS_ERROR_THROTTLE(5.0, "lion_node: estimator failed on a message at %.3f s: %s", msg.t, e.what());
  };
  feed(input_, *pipeline_, fo);
}

void LionNode::onMessage(const SensorMessage& msg) {
  latest_stamp_ = std::max(latest_stamp_, msg.t);
  if (msg.kind == SensorMessage::Kind::kLidar && cloud_pub_.getNumSubscribers() > 0) cloud_.addScan(msg.lidar);
}

void LionNode::publishOdometry(const OdometryOutput& o) {
  odom_pub_.publish(toOdometryMsg(o, settings_.odom_frame, settings_.base_frame));
  ++odometry_published_;
  if (settings_.publish_tf) {
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(toTransformMsg(o.t, o.T_W_B, settings_.odom_frame, settings_.base_frame));
    tf_pub_.publish(tf);
  }
}

void LionNode::publishKeyframe(const KeyframeOutput& k) {
  path_.header.stamp = ros::Time(k.t);
  path_.poses.push_back(toPoseStampedMsg(k.t, k.T_W_B, settings_.odom_frame));
  if (path_.poses.size() > settings_.max_path_poses) {
    path_.poses.erase(path_.poses.begin(),
                      path_.poses.begin() + static_cast<std::ptrdiff_t>(path_.poses.size() - settings_.max_path_poses));
  }
  if (path_pub_.getNumSubscribers() > 0) path_pub_.publish(path_);
  const auto cloud = cloud_.onKeyframe(k);
  if (cloud && cloud_pub_.getNumSubscribers() > 0) cloud_pub_.publish(toCloudMsg(k.t, *cloud, settings_.odom_frame));
}

void LionNode::onHealth(const HealthOutput& h) {
  health_ = h;
  have_health_ = true;
  if (h.state == HealthState::kError) ++error_events_;
  if (h.event == HealthEvent::kSmootherReinitialized) ++smoother_resets_;
  // State changes go out at once; the periodic report carries the rest.
  if (h.state != last_published_state_) publishHealth();
}

void LionNode::publishHealth() {
  const LiveInputState input = input_.state();
  const ReorderStats& st = input.stats;
  const std::size_t decode_errors = decode_errors_;
  const auto now = WallClock::now();
  const double period = std::max(1e-3, seconds(now - last_period_time_));
  HealthOutput h = health_;  // the last one reported (the supervisor may run without LION)
  if (const auto ph = pipeline_->health()) h = *ph;
  last_published_state_ = h.state;

  diagnostic_msgs::DiagnosticArray arr;
  arr.header.stamp = latest_stamp_ > 0.0 ? ros::Time(latest_stamp_) : ros::Time::now();

  diagnostic_msgs::DiagnosticStatus est;
  est.name = "lion: odometry";
  est.hardware_id = "lion";
  est.level = diagnosticLevel(h.state);
  est.message = std::string(toString(h.state)) + (h.reason.empty() ? "" : ": " + h.reason);
  addValue(est, "state", std::string(toString(h.state)));
  addValue(est, "method", std::string(toString(settings_.method)));
  addValue(est, "active_source", activeSource());
  addValue(est, "supervisor", std::string(supervised() ? "on" : "off"));
  if (supervised()) {
    addValue(est, "switches", switches_);
    addValue(est, "last_switch", last_switch_);
  }
  addValue(est, "kappa", h.kappa);
  addValue(est, "imu_rate", h.imu_rate);
  addValue(est, "lidar_rate", h.lidar_rate);
  addValue(est, "wheel_rate", h.wheel_rate);
  addValue(est, "imu_max_gap", h.imu_max_gap);
  addValue(est, "lidar_max_gap", h.lidar_max_gap);
  addValue(est, "imu_dropped", h.imu_dropped);
  addValue(est, "lidar_dropped", h.lidar_dropped);
  addValue(est, "scans_processed", h.scans_processed);
  addValue(est, "scans_without_lidar_factor", h.scans_without_lidar_factor);
  addValue(est, "gicp_recovered", h.gicp_recovered);
  addValue(est, "gicp_failed", h.gicp_failed);
  addValue(est, "gicp_ms", h.gicp_ms);
  addValue(est, "smoother_ms", h.smoother_ms);
  addValue(est, "error_events", error_events_);
  addValue(est, "smoother_resets", smoother_resets_);
  addValue(est, "estimator_exceptions", estimator_exceptions_);
  addValue(est, "odometry_published", odometry_published_);
  addValue(est, "data_time", latest_stamp_);

  diagnostic_msgs::DiagnosticStatus in;
  in.name = "lion: input";
  in.hardware_id = "lion";
  const char* kinds[] = {"imu", "lidar", "wheel"};
  std::string problems;
  const std::size_t new_overload = st.dropped_overload - last_period_stats_.dropped_overload;
  const std::size_t new_out_of_order = st.dropped_out_of_order - last_period_stats_.dropped_out_of_order;
  const std::size_t new_decode = decode_errors - last_period_decode_errors_;
  if (new_overload > 0) problems += "estimator behind: " + std::to_string(new_overload) + " lidar scans skipped; ";
  if (new_out_of_order > 0) problems += std::to_string(new_out_of_order) + " out-of-order messages dropped; ";
  if (new_decode > 0) problems += std::to_string(new_decode) + " undecodable clouds; ";
  const double input_age = input.any_input ? seconds(now - input.last_input) : -1.0;
  if (!input.any_input) problems += "no sensor data yet; ";
  else if (input_age > settings_.stale_input) problems += "no sensor data for " + std::to_string(input_age) + " s; ";
  in.level = problems.empty() ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::WARN;
  in.message = problems.empty() ? "OK" : problems.substr(0, problems.size() - 2);
  for (std::size_t k = 0; k < 3; ++k) {
    addValue(in, std::string(kinds[k]) + "_received", st.received[k]);
    addValue(in, std::string(kinds[k]) + "_arrival_rate",
             static_cast<double>(st.received[k] - last_period_stats_.received[k]) / period);
  }
  addValue(in, "late", st.late);
  addValue(in, "dropped_out_of_order", st.dropped_out_of_order);
  addValue(in, "dropped_overload", st.dropped_overload);
  addValue(in, "drop_policy", "oldest queued lidar scan beyond max_queued_scans=" +
                                  std::to_string(settings_.reorder.max_queued_scans) + "; IMU and wheel never");
  addValue(in, "forced_releases", st.forced_releases);
  addValue(in, "decode_errors", decode_errors);
  addValue(in, "held", input.held);
  addValue(in, "queued", input.queued);
  addValue(in, "queued_scans", input.queued_scans);
  addValue(in, "max_queued_seen", st.max_queued_seen);
  addValue(in, "reorder_window", settings_.reorder.window);
  addValue(in, "input_age", input_age);

  arr.status.push_back(est);
  arr.status.push_back(in);
  health_pub_.publish(arr);

  last_health_ = now;
  last_period_time_ = now;
  last_period_stats_ = st;
  last_period_decode_errors_ = decode_errors;
}

}  // namespace lion::node
