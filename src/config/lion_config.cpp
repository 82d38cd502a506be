#include "lion/config/lion_config.h"

#include <fstream>
#include <sstream>

#include "lion/config/yaml_io.h"

namespace lion {

std::string LionConfig::validate() const {
  if (extrinsics.estimate_online && frontend.registration == FrontendRegistration::kScanToMap) {
    return "extrinsics.estimate_online needs frontend.registration: scan-to-scan (scan-to-map ties each scan to a "
           "map built with the extrinsic being estimated, which biases the estimate and its sigma)";
  }
  return "";
}


const cfg::MovedKeys& movedConfigKeys() {
  static const cfg::MovedKeys table = {
      {"wio.T_B_wheel", "wheel.T_B_wheel"},
      {"wio.wheel_speed_scale", "wheel.speed_scale"},
      {"wio.max_imu_gap", "imu.rate"},  // one IMU gap rule: longer than max(0.05 s, 10 / imu.rate)
      {"odometry.min_inlier_ratio", "lidar_acceptance.min_inlier_ratio"},
      {"odometry.min_inliers", "lidar_acceptance.min_inliers"},
      {"odometry.max_guess_deviation_translation", "lidar_acceptance.max_guess_deviation_translation"},
      {"odometry.max_guess_deviation_rotation", "lidar_acceptance.max_guess_deviation_rotation"},
      {"odometry.max_consecutive_lidar_failures", "lidar_acceptance.max_consecutive_failures"},
      {"odometry.max_speed", "smoother.max_speed"},
      {"odometry.long_baseline_keyframes", "long_baseline.keyframes"},
      {"odometry.long_baseline_every", "long_baseline.every"},
      {"odometry.degeneracy_aware", "degeneracy.enabled"},
      {"odometry.degeneracy_ratio", "degeneracy.ratio"},
      {"odometry.degenerate_weight", "degeneracy.weight"},
      {"odometry.wheel_factor", "wheel_factor.enabled"},
      {"odometry.wheel_factor_only_degenerate", "wheel_factor.only_degenerate"},
      {"odometry.wheel_speed_sigma", "wheel_factor.speed_sigma"},
      {"odometry.wheel_lateral_sigma", "wheel_factor.lateral_sigma"},
      {"odometry.wheel_vertical_sigma", "wheel_factor.vertical_sigma"},
      {"odometry.wheel_window", "wheel_factor.window"},
      {"odometry.wheel_gate_speed", "wheel_factor.gate_speed"},
      {"odometry.wheel_gate_max_duration", "wheel_factor.gate_max_duration"},
      {"odometry.zero_velocity_update", "zero_velocity.enabled"},
      {"odometry.zupt_max_speed", "zero_velocity.max_speed"},
      {"odometry.zupt_max_gyro_deviation", "zero_velocity.max_gyro_deviation"},
      {"odometry.zupt_max_accel_deviation", "zero_velocity.max_accel_deviation"},
      {"odometry.zupt_max_wheel_speed", "zero_velocity.max_wheel_speed"},
      {"odometry.zupt_max_wheel_yaw_rate", "zero_velocity.max_wheel_yaw_rate"},
      {"odometry.zupt_require_wheels", "zero_velocity.require_wheels"},
      {"odometry.zupt_sigma_translation", "zero_velocity.sigma_translation"},
      {"odometry.zupt_sigma_rotation", "zero_velocity.sigma_rotation"},
  };
  return table;
}

namespace {
YAML::Node parse(const std::string& yaml) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError("<root>", std::string("invalid YAML: ") + e.what());
  }
}

/// Reads `node` over `config` (keys it does not name keep their values) and validates.
void readOver(const YAML::Node& node, LionConfig& config) {
  LionConfig out = config;
  cfg::readSection(node, out, &movedConfigKeys());
  config = out;
}
}  // namespace

LionConfig loadConfigString(const std::string& yaml) {
  LionConfig config;
  readOver(parse(yaml), config);
  return config;
}

LionConfig loadConfigFile(const std::string& path) {
  LionConfig config;
  overlayConfigFile(config, path);
  return config;
}

void overlayConfigFile(LionConfig& config, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("<file>", "cannot open config file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    readOver(parse(ss.str()), config);
  } catch (const ConfigError& e) {
    throw e.withContext(" (in " + path + ")");
  }
}

std::string dumpConfig(const LionConfig& config) { return cfg::dumpSection(config, true); }

}  // namespace lion
