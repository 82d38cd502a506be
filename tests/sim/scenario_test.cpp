// Scenario files: every shipped scenario parses and validates; lookup by name; bad keys.
#include <gtest/gtest.h>

#include <filesystem>

#include "lion/sim/scenario.h"

namespace lion::sim {
namespace {
namespace fs = std::filesystem;
const std::string kDir = std::string(LION_SOURCE_DIR) + "/config/scenarios";

TEST(Scenario, ShippedScenariosLoad) {
  const std::vector<std::string> names{"arch-coal-mine", "jpl-corridor", "office-slip", "tunnel-a1", "tunnel-a2",
                                       "tunnel-b1",      "tunnel-b2",    "calibration"};
  for (const auto& n : names) {
    const std::string path = findScenario(n, {kDir});
    const Scenario s = loadScenarioFile(path);
    EXPECT_EQ(s.name, n);
    EXPECT_GT(s.duration, 10.0);
  }
  // Paper Table 1: durations and lengths of the four tunnel runs.
  EXPECT_DOUBLE_EQ(loadScenarioFile(findScenario("tunnel-a1", {kDir})).duration, 1520.0);
  EXPECT_DOUBLE_EQ(loadScenarioFile(findScenario("tunnel-a1", {kDir})).route.explore_length, 685.0);
  EXPECT_DOUBLE_EQ(loadScenarioFile(findScenario("tunnel-b2", {kDir})).duration, 246.0);
  // Calibration: the lidar 0.1 m along the IMU y axis.
  const Pose T = loadScenarioFile(findScenario("calibration", {kDir})).T_B_L.toPose();
  EXPECT_NEAR(T.translation().y(), 0.1, 1e-12);
}

TEST(Scenario, UnknownKeysAndBadValuesAreErrors) {
  EXPECT_THROW(loadScenarioString("name: x\nroute:\n  waypoint: [0, 0, 1, 1]\n"), ConfigError);
  EXPECT_THROW(loadScenarioString("name: x\nroute:\n  waypoints: [0, 0, 1]\n"), ConfigError);
  EXPECT_THROW(loadScenarioString("name: x\nlidar:\n  model: hdl64\n"), ConfigError);
  EXPECT_THROW(loadScenarioString("name: x\nroute:\n  waypoints: [0, 0, 1, 1]\n  start_still: 1\n"), ConfigError);
  EXPECT_NO_THROW(loadScenarioString("name: x\nroute:\n  waypoints: [0, 0, 1, 1]\n"));
}

TEST(Scenario, LookupErrorsNameTheDirectoriesTried) {
  try {
    findScenario("definitely-not-there", {kDir});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(kDir), std::string::npos);
  }
  EXPECT_THROW(findScenario("/no/such/file.yaml"), std::runtime_error);
}

}  // namespace
}  // namespace lion::sim
