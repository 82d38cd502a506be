// Scenario files: every shipped scenario parses and validates; lookup by name; bad keys.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "common/mesh_normal_kappa.h"
#include "lion/sim/scenario.h"
#include "lion/sim/world.h"

namespace lion::sim {
namespace {
namespace fs = std::filesystem;
const std::string kDir = std::string(LION_SOURCE_DIR) + "/config/scenarios";

TEST(Scenario, ShippedScenariosLoad) {
  const std::vector<std::string> names{"arch-coal-mine", "jpl-corridor", "office-slip", "tunnel-a1", "tunnel-a2",
                                       "tunnel-b1",      "tunnel-b2",    "calibration", "handheld",  "handheld-2hz",
                                       "road",           "road-compensated", "handheld-calibration"};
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

using lion::test::meshNormalKappa;

// The shipped arch-coal-mine world (paper's observability figure): kappa > 10 in the shaft,
// much lower at the intersection. Mesh normals measure 90-180 in the shaft and 2-3 at the
// intersection (the estimator, `lion run`, reads ~20 and ~4 there); 20-30 m long cross
// arms instead of the short stubs make the intersection isotropic (mesh normals ~1.25).
TEST(Scenario, ArchCoalMineShaftIsDegenerateIntersectionIsNot) {
  const Scenario s = loadScenarioFile(findScenario("arch-coal-mine", {kDir}));
  const auto w = World::build(s.world, 1);
  double shaft_min = 1e9;
  for (float x : {30.0f, 40.0f, 50.0f, 60.0f}) {
    const double k = meshNormalKappa(*w, x, 0.0f);
    std::cout << "arch-coal-mine mesh-normal kappa at x = " << x << ": " << k << "\n";
    EXPECT_GT(k, 10.0) << "shaft x = " << x;
    shaft_min = std::min(shaft_min, k);
  }
  for (float x : {78.0f, 80.0f, 82.0f}) {
    const double k = meshNormalKappa(*w, x, 0.0f);
    std::cout << "arch-coal-mine mesh-normal kappa at x = " << x << ": " << k << "\n";
    EXPECT_GT(k, 1.6) << "intersection x = " << x << " (isotropic: long cross arms?)";
    EXPECT_LT(k, 5.0) << "intersection x = " << x;
    EXPECT_GT(shaft_min, 3.0 * k);
  }
}

TEST(Scenario, UnknownKeysAndBadValuesAreErrors) {
  EXPECT_THROW(loadScenarioString("name: x\nroute:\n  waypoint: [0, 0, 1, 1]\n"), ConfigError);
  EXPECT_THROW(loadScenarioString("name: x\nroute:\n  waypoints: [0, 0, 1]\n"), ConfigError);
  EXPECT_THROW(loadScenarioString("name: x\nlidar:\n  model: hdl32\n"), ConfigError);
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
