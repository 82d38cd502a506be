#pragma once
/// A simulation scenario: world, route, robot, sensors, lidar-IMU extrinsic, duration.
/// Read from YAML (config/scenarios/*.yaml); unknown keys are errors, every default lives
/// in the section structs.
#include <string>
#include <vector>

#include "lion/config/field.h"
#include "lion/config/sensor_config.h"
#include "lion/sim/handheld_motion.h"
#include "lion/sim/imu_model.h"
#include "lion/sim/lidar_model.h"
#include "lion/sim/robot_config.h"
#include "lion/sim/route.h"
#include "lion/sim/wheel_model.h"
#include "lion/sim/world_spec.h"

namespace lion::sim {

struct Scenario : cfg::Section {
  std::string name = "scenario";        ///< names the output bag (<name>.bag)
  std::string description;
  double duration = 60.0;               ///< simulated time [s]
  double start_time = 100.0;            ///< time of the first message [s] (ROS time, > 0)
  double ground_truth_rate = 100.0;     ///< [Hz]
  /// Mixed into the route and motion randomness (not the world's): runs of one world differ.
  int variant = 0;
  /// What carries the sensors: `ground` (a wheeled vehicle on the floor: terrain follower,
  /// `robot:` keys) or `handheld` (a walking person: 6-DoF gait and head motion,
  /// `handheld:` keys; needs wheel.enabled: false).
  std::string platform = "ground";
  /// Realism profile (lion/sim/realism.h): `ideal` (no field error sources) or `field`
  /// (every source at its documented magnitude). Applied before the other keys are read.
  std::string realism = "ideal";
  WorldSpec world;
  RouteConfig route;
  RobotConfig robot;
  HandheldConfig handheld;
  ImuModelConfig imu;
  WheelModelConfig wheel;
  LidarModelConfig lidar;
  /// Lidar in the IMU body frame (maps lidar points into B). Default: 0.3 m above the IMU.
  PoseConfig T_B_L = PoseConfig::fromPose(makePose(Mat3::Identity(), Vec3(0.0, 0.0, 0.3)));

  template <class V>
  void visit(V& v) {
    v("name", name);
    v("description", description);
    v("duration", duration, cfg::range(0.1, 1.0e6));
    v("start_time", start_time, cfg::range(1.0e-3, 4.0e9));
    v("ground_truth_rate", ground_truth_rate, cfg::range(1.0, 10000.0));
    v("variant", variant, cfg::range(0, 1000000));
    v("platform", platform, cfg::oneOf({"ground", "handheld"}));
    v("realism", realism, cfg::oneOf({"ideal", "field"}));
    v("world", world);
    v("route", route);
    v("robot", robot);
    v("handheld", handheld);
    v("imu", imu);
    v("wheel", wheel);
    v("lidar", lidar);
    v("T_B_L", T_B_L);
  }
  std::string validate() const;
};

/// Parses a scenario over the defaults and validates it; throws ConfigError. The realism
/// profile (the file's `realism` key, or `realism_override` when not empty) sets its
/// sources' keys first; every key of the file is then read over them.
Scenario loadScenarioString(const std::string& yaml, const std::string& realism_override = "");
/// Throws ConfigError naming the file and key.
Scenario loadScenarioFile(const std::string& path, const std::string& realism_override = "");
std::string dumpScenario(const Scenario& scenario);

/// Directories searched for named scenarios, in order: $LION_SCENARIO_DIR, then
/// <executable dir>/../../config/scenarios (build/bin -> the source tree), then
/// <executable dir>/../config/scenarios, then ./config/scenarios, then `extra`.
std::vector<std::string> scenarioSearchPath(const std::vector<std::string>& extra = {});
/// A path to an existing .yaml file is returned as is; otherwise NAME.yaml is looked up in
/// the search path. Throws std::runtime_error listing the directories tried.
std::string findScenario(const std::string& name_or_path, const std::vector<std::string>& extra_dirs = {});
/// The names findScenario() finds by name (NAME of every NAME.yaml in the search path),
/// sorted, each once.
std::vector<std::string> scenarioNames(const std::vector<std::string>& extra_dirs = {});

}  // namespace lion::sim
