// LION with the scan-to-map front-end end to end on the simulator (the oracle): without
// wheels it holds the mine shaft that slips scan-to-scan, kappa comes from the map
// correspondences, and the run recovers from a lidar blackout.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_run.h"

namespace lion::test {
namespace {

const sim::Scenario& mine() {
  static const sim::Scenario s = loadTestScenario("arch-coal-mine");
  return s;
}

void scanToScan(LionConfig& c) {
  c.wheel_factor.enabled = false;
  c.frontend.registration = FrontendRegistration::kScanToScan;
}
void scanToMap(LionConfig& c) {
  c.wheel_factor.enabled = false;
  c.frontend.registration = FrontendRegistration::kScanToMap;
}

TEST(LionMapSim, ScanToMapHoldsTheShaftWithoutWheels) {
  const SimRun s2s = runOnSimulation(mine(), 40.0, PipelineMethod::kLion, scanToScan);
  const SimRun map = runOnSimulation(mine(), 40.0, PipelineMethod::kLion, scanToMap);
  const EvalResult es = evaluateRun(s2s.gt, s2s.odometry);
  const EvalResult em = evaluateRun(map.gt, map.odometry);
  std::printf("40 s shaft, lidar-inertial: scan-to-scan t(%%) %.2f final %.3f m | scan-to-map t(%%) %.3f final %.3f m, "
              "map %zu points (%.1f MB at most)\n",
              es.paper.t_percent, es.paper.final_position_error, em.paper.t_percent, em.paper.final_position_error,
              map.summary.map_points, map.summary.map_peak_bytes / 1e6);
  EXPECT_LT(map.summary.scans_without_lidar_factor, map.summary.keyframes / 50);
  EXPECT_EQ(map.summary.map_resets, 0u);
  EXPECT_GT(map.summary.map_points, 1000u);
  EXPECT_LT(em.paper.t_percent, 0.5);
  EXPECT_LT(em.paper.t_percent, 0.25 * es.paper.t_percent);
  EXPECT_LT(em.paper.R_rad, 0.01);
  // kappa of the map correspondences on every matched keyframe; the scan's own alongside.
  std::size_t with_map_kappa = 0;
  for (const ObservabilityOutput& o : map.observability) {
    if (std::isnan(o.kappa_map)) continue;
    ++with_map_kappa;
    EXPECT_EQ(o.kappa, o.kappa_map);
    EXPECT_GT(o.kappa_scan, 0.0);
  }
  EXPECT_GT(with_map_kappa, map.observability.size() * 9 / 10);
  for (const ObservabilityOutput& o : s2s.observability) EXPECT_TRUE(std::isnan(o.kappa_map));
}

TEST(LionMapSim, RecoversFromALidarBlackout) {
  const double t0 = mine().start_time;
  // 4 s of a blinded lidar mid-run (every return closer than lidar.min_range): IMU only
  // meanwhile.
  const Mutator blackout = [&](sim::SimMessage& m) {
    if (m.kind == sim::SimMessage::Kind::kLidar && m.t > t0 + 15.0 && m.t < t0 + 19.0) {
      for (LidarPoint& p : m.lidar.points) p.p_L = Eigen::Vector3f(0.05f, 0.0f, 0.0f);
    }
    return true;
  };
  const SimRun run = runOnSimulation(mine(), 30.0, PipelineMethod::kLion, scanToMap, blackout);
  const EvalResult e = evaluateRun(run.gt, run.odometry);
  std::printf("30 s with a 4 s lidar blackout: t(%%) %.3f final %.3f m, %zu keyframes without lidar, %zu map restarts\n",
              e.paper.t_percent, e.paper.final_position_error, run.summary.scans_without_lidar_factor,
              run.summary.map_resets);
  EXPECT_GT(run.summary.scans_without_lidar_factor, 30u);
  EXPECT_LE(run.summary.map_resets, 1u);  // the old map matches again if the IMU drifted little
  EXPECT_LT(e.paper.final_position_error, 1.0);
  ASSERT_FALSE(run.health.empty());
  EXPECT_NE(run.health.back().state, HealthState::kError);
}

}  // namespace
}  // namespace lion::test
