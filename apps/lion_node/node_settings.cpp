// lion_node's settings from ~config and ROS parameters (see node_settings.h).
#include "node_settings.h"

#include <stdexcept>
#include <type_traits>

namespace lion::node {
namespace {

/// Walks the config (cfg::Section::visit) and copies every private ROS parameter named
/// after a key ("section/key") over it.
class RosParamOverride {
 public:
  RosParamOverride(const ros::NodeHandle& nh, std::string prefix, std::vector<std::string>& applied)
      : nh_(nh), prefix_(std::move(prefix)), applied_(applied) {}

  template <class T>
  void operator()(const char* key, T& value, const cfg::Constraint& = {}, const char* /*doc*/ = "") {
    const std::string name = prefix_.empty() ? key : prefix_ + "/" + key;
    bool set = false;
    if constexpr (cfg::kIsSection<T>) {
      RosParamOverride sub(nh_, name, applied_);
      value.visit(sub);
    } else if constexpr (cfg::kIsEnum<T>) {
      std::string s;
      if ((set = nh_.getParam(name, s))) value = cfg::enumFromName<T>(name, s);
    } else if constexpr (cfg::kIsEnumList<T>) {
      std::vector<std::string> names;
      if ((set = nh_.getParam(name, names))) {
        value.clear();
        for (const auto& s : names) value.push_back(cfg::enumFromName<typename T::value_type>(name, s));
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      set = nh_.getParam(name, value);
    } else if constexpr (std::is_integral_v<T>) {
      int i = 0;
      if ((set = nh_.getParam(name, i))) {
        if constexpr (std::is_unsigned_v<T>) {
          if (i < 0) throw std::invalid_argument("ROS parameter ~" + name + " must not be negative");
        }
        value = static_cast<T>(i);
      }
    } else if constexpr (std::is_floating_point_v<T>) {
      double d = 0.0;
      if ((set = nh_.getParam(name, d))) value = static_cast<T>(d);
    } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<double>> ||
                         std::is_same_v<T, std::vector<std::string>>) {
      set = nh_.getParam(name, value);
    } else {
      static_assert(!sizeof(T*), "config field type without a ROS parameter mapping");
    }
    if (set) applied_.push_back(name);
  }

 private:
  const ros::NodeHandle& nh_;
  std::string prefix_;
  std::vector<std::string>& applied_;
};

template <class T>
void param(const ros::NodeHandle& nh, const std::string& name, T& value) {
  nh.param(name, value, value);
}

double positiveParam(const ros::NodeHandle& nh, const std::string& name, double value, bool allow_zero = false) {
  nh.param(name, value, value);
  if (!(value > 0.0 || (allow_zero && value == 0.0))) {
    throw std::invalid_argument("ROS parameter ~" + name + " must be " + (allow_zero ? ">= 0" : "> 0"));
  }
  return value;
}

std::size_t countParam(const ros::NodeHandle& nh, const std::string& name, std::size_t value) {
  int i = static_cast<int>(value);
  nh.param(name, i, i);
  if (i < 1) throw std::invalid_argument("ROS parameter ~" + name + " must be >= 1");
  return static_cast<std::size_t>(i);
}

}  // namespace

NodeSettings loadNodeSettings(const ros::NodeHandle& pnh) {
  NodeSettings s;
  pnh.param<std::string>("config", s.config_path, "");
  if (!s.config_path.empty()) s.config = loadConfigFile(s.config_path);

  RosParamOverride over(pnh, "", s.overridden);
  s.config.visit(over);
  // Short names for what is changed most often.
  const std::pair<const char*, std::string*> topics[] = {
      {"imu_topic", &s.config.imu.topic}, {"lidar_topic", &s.config.lidar.topic}, {"wheel_topic", &s.config.wheel.topic}};
  for (const auto& [name, topic] : topics) {
    if (pnh.getParam(name, *topic)) s.overridden.push_back(name);
  }
  validateConfig(s.config);

  std::string method = toString(s.method);
  pnh.param<std::string>("method", method, method);
  s.method = parsePipelineMethod(method);
  param(pnh, "odom_frame", s.odom_frame);
  param(pnh, "base_frame", s.base_frame);
  param(pnh, "publish_tf", s.publish_tf);
  if (s.odom_frame.empty() || s.base_frame.empty()) throw std::invalid_argument("~odom_frame and ~base_frame must not be empty");

  s.reorder.window = positiveParam(pnh, "reorder_window", s.reorder.window, true);
  s.reorder.max_held = countParam(pnh, "reorder_max_messages", s.reorder.max_held);
  s.reorder.max_queued_scans = countParam(pnh, "max_queued_scans", s.reorder.max_queued_scans);
  s.idle_flush = positiveParam(pnh, "idle_flush", s.idle_flush);
  s.health_period = positiveParam(pnh, "health_period", s.health_period);
  s.stale_input = positiveParam(pnh, "stale_input", s.stale_input);
  s.cloud_voxel = positiveParam(pnh, "cloud_voxel", s.cloud_voxel, true);
  if (s.cloud_voxel == 0.0) s.cloud_voxel = s.config.preprocess.voxel_size;
  s.max_path_poses = countParam(pnh, "max_path_poses", s.max_path_poses);
  s.imu_queue = static_cast<int>(countParam(pnh, "imu_queue", static_cast<std::size_t>(s.imu_queue)));
  s.lidar_queue = static_cast<int>(countParam(pnh, "lidar_queue", static_cast<std::size_t>(s.lidar_queue)));
  s.wheel_queue = static_cast<int>(countParam(pnh, "wheel_queue", static_cast<std::size_t>(s.wheel_queue)));
  return s;
}

}  // namespace lion::node
