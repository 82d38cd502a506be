#pragma once
/// The whole configuration of LION: one section per module. Load with loadConfigFile().
#include <string>

#include "lion/config/estimator_config.h"
#include "lion/config/field.h"
#include "lion/config/hero_config.h"
#include "lion/config/odometry_config.h"
#include "lion/config/sensor_config.h"
#include "lion/config/wio_config.h"

namespace lion {

struct LionConfig : cfg::Section {
  ImuConfig imu;
  LidarConfig lidar;
  WheelConfig wheel;
  ExtrinsicsConfig extrinsics;
  PreprocessConfig preprocess;
  GicpConfig gicp;
  ObservabilityConfig observability;
  SmootherConfig smoother;
  InitConfig init;
  OdometryConfig odometry;
  WioConfig wio;
  HeroConfig hero;

  template <class V>
  void visit(V& v) {
    v("imu", imu);
    v("lidar", lidar);
    v("wheel", wheel);
    v("extrinsics", extrinsics);
    v("preprocess", preprocess);
    v("gicp", gicp);
    v("observability", observability);
    v("smoother", smoother);
    v("init", init);
    v("odometry", odometry);
    v("wio", wio);
    v("hero", hero);
  }
};

/// Reads a YAML file over the defaults; throws ConfigError (naming file and key).
LionConfig loadConfigFile(const std::string& path);
/// Parses YAML text over the defaults; throws ConfigError.
LionConfig loadConfigString(const std::string& yaml);
/// Reads a YAML file over an existing configuration (keys it does not name keep their
/// values), then validates; throws ConfigError (naming file and key).
void overlayConfigFile(LionConfig& config, const std::string& path);
/// The effective configuration as YAML.
std::string dumpConfig(const LionConfig& config);

}  // namespace lion
