#pragma once
// Helpers shared by the io tests: temp paths, small scans, and the stock `rosbag info`
// (run with popen, parsed from its --yaml output) as an oracle.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "common/run_command.h"
#include "lion/core/types.h"

namespace lion::test {

/// A file name in a per-process temporary directory (created on first use).
inline std::string tempPath(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("lion_io_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

/// A scan of n points with distinct, exactly representable values.
inline LidarScan makeScan(double stamp, int n) {
  LidarScan scan;
  scan.stamp = stamp;
  for (int i = 0; i < n; ++i) {
    LidarPoint p;
    p.p_L = Eigen::Vector3f(1.0f + 0.5f * static_cast<float>(i), -2.0f + 0.25f * static_cast<float>(i), 0.125f * static_cast<float>(i % 3));
    p.dt = 0.001f * static_cast<float>(i);
    p.intensity = 10.0f + static_cast<float>(i);
    p.ring = static_cast<std::uint16_t>(i % 16);
    scan.points.push_back(p);
  }
  return scan;
}

struct RosbagTopicInfo {
  std::string type;
  std::size_t count = 0;
  double frequency = 0.0;  ///< [Hz], median of record-time periods; 0 when absent
};
struct RosbagInfo {
  bool ok = false;
  std::string raw;
  double duration = 0.0;
  std::map<std::string, RosbagTopicInfo> topics;
};

/// `/usr/bin/rosbag info --yaml --freq BAG`, parsed.
inline RosbagInfo rosbagInfo(const std::string& bag) {
  RosbagInfo info;
  const CommandResult r = runCommand("PATH=/usr/bin:/bin /usr/bin/rosbag info --yaml --freq '" + bag + "' 2>&1");
  info.raw = r.out;
  if (r.status != 0) return info;
  try {
    const YAML::Node root = YAML::Load(r.out);
    info.duration = root["duration"].as<double>();
    for (const auto& t : root["topics"]) {
      RosbagTopicInfo ti;
      ti.type = t["type"].as<std::string>();
      ti.count = t["messages"].as<std::size_t>();
      if (t["frequency"]) ti.frequency = t["frequency"].as<double>();
      info.topics[t["topic"].as<std::string>()] = ti;
    }
    info.ok = true;
  } catch (const YAML::Exception& e) {
    info.raw += std::string("\n(yaml: ") + e.what() + ")";
  }
  return info;
}

}  // namespace lion::test
