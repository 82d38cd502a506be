#include "extrinsic_source.h"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "lion/io/bag_reader.h"
#include "lion/io/static_tf.h"

namespace lion::cli {

bool configSetsExtrinsic(const std::string& file) {
  if (file.empty()) return false;
  const YAML::Node root = YAML::LoadFile(file);
  return root.IsMap() && root["extrinsics"] && root["extrinsics"].IsMap() && root["extrinsics"]["T_B_L"];
}

void resolveExtrinsic(const std::string& recording, const std::string& config_file, LionConfig& config) {
  StaticExtrinsic tf;
  try {
    tf = readStaticExtrinsic(recording, config.imu.topic, config.lidar.topic);
  } catch (const BagError& e) {
    tf.why_not = e.what();
  }
  const ExtrinsicChoice c = chooseExtrinsic(config, configSetsExtrinsic(config_file), tf);
  config.extrinsics.T_B_L = PoseConfig::fromPose(c.T_B_L);
  spdlog::info("extrinsic T_B_L from {}: {}", c.source, describeExtrinsic(c.T_B_L));
  if (!c.warning.empty()) spdlog::warn("{}", c.warning);
  if (!tf.found && config.extrinsics.from_tf && c.source != "config file") {
    spdlog::warn("no extrinsic in the recording ({}): T_B_L is the identity; set extrinsics.T_B_L in a config file "
                 "if the lidar is not at the IMU", tf.why_not);
  }
}

}  // namespace lion::cli
