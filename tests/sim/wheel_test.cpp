// Wheel odometry: exact when noiseless, and dead reckoning that drifts like a real Husky.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lion/sim/planar_motion.h"
#include "lion/sim/random.h"
#include "lion/sim/terrain_follower.h"
#include "lion/sim/wheel_model.h"

namespace lion::sim {
namespace {

/// A flat-floor trajectory through random waypoints (a few hundred metres).
GroundTruthTrajectory randomDrive(std::uint64_t seed, double length) {
  Rng rng(seed);
  Route route;
  route.points.emplace_back(0.0, 0.0);
  double len = 0.0;
  while (len < length) {
    const Eigen::Vector2d p = route.points.back() + Eigen::Vector2d(rng.uniform(-25, 25), rng.uniform(-25, 25));
    len += (p - route.points.back()).norm();
    route.points.push_back(p);
  }
  route.stops.push_back({route.points.size() - 1, 0.0});
  RobotConfig robot;
  const SpeedProfile speeds = makeSpeedProfile(route.length(), robot, rng);
  const PlanarMotion m = followRoute(route, speeds, robot, 2.0, 2.0);
  return followTerrain(m, nullptr, robot, 10.0, rng);
}

/// Final dead-reckoning position error / path length.
double deadReckoningDrift(const GroundTruthTrajectory& gt, const WheelModelConfig& c, std::uint64_t seed) {
  WheelModel wheel(c, 0.555, seed);
  double x = 0.0, y = 0.0, yaw = 0.0, t_prev = gt.start_time;
  for (double t = gt.start_time; t <= gt.end_time; t += 1.0 / c.rate) {
    const WheelSample w = wheel.measure(gt.spline, t);
    const double dt = t - t_prev;
    yaw += w.yaw_rate * dt;
    x += w.v_forward * std::cos(yaw) * dt;
    y += w.v_forward * std::sin(yaw) * dt;
    t_prev = t;
  }
  const Vec3 p = gt.spline.pose(gt.end_time).translation();
  return std::hypot(p.x() - x, p.y() - y) / gt.path_length;
}

TEST(WheelModel, NoiselessDeadReckoningFollowsGroundTruth) {
  const GroundTruthTrajectory gt = randomDrive(1, 200.0);
  WheelModelConfig c;
  c.noiseless = true;
  EXPECT_LT(deadReckoningDrift(gt, c, 1), 0.005);
}

TEST(WheelModel, DeadReckoningDriftsTensOfPercentOverHundredsOfMetres) {
  std::vector<double> drift;
  for (std::uint64_t seed = 1; seed <= 7; ++seed) {
    const GroundTruthTrajectory gt = randomDrive(100 + seed, 400.0);
    ASSERT_GT(gt.path_length, 350.0);
    drift.push_back(deadReckoningDrift(gt, WheelModelConfig{}, seed));
  }
  std::sort(drift.begin(), drift.end());
  const double median = drift[drift.size() / 2];
  EXPECT_GT(median, 0.05) << "wheel odometry is too good for a skid-steer robot";
  EXPECT_LT(median, 0.6) << "wheel odometry is implausibly bad";
  RecordProperty("median_drift_percent", std::to_string(100.0 * median));
  std::printf("wheel dead-reckoning drift over ~400 m, 7 seeds: min %.1f %%, median %.1f %%, max %.1f %%\n",
              100 * drift.front(), 100 * median, 100 * drift.back());
}

TEST(WheelModel, ReadsZeroAtRest) {
  const SplineTrajectory still(0.0, 0.01, std::vector<Vec6>(10, Vec6::Zero()));
  WheelModel wheel(WheelModelConfig{}, 0.555, 3);
  for (int k = 0; k < 100; ++k) {
    const WheelSample w = wheel.measure(still, 0.02 * k);
    EXPECT_EQ(w.v_forward, 0.0);
    EXPECT_EQ(w.yaw_rate, 0.0);
  }
}

}  // namespace
}  // namespace lion::sim
