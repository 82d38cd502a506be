// Routes and the route follower: waypoints, out-and-back, stops, duration filling, explore.
#include <gtest/gtest.h>

#include <cmath>

#include "lion/sim/planar_motion.h"
#include "lion/sim/random.h"
#include "lion/sim/route.h"
#include "lion/sim/world.h"
#include "test_meshes.h"

namespace lion::sim {
namespace {

TEST(Route, OutAndBackReturnsToTheStartAndStopsWhereAsked) {
  RouteConfig rc;
  rc.waypoints = {0, 0, 30, 0, 30, 10};
  rc.stops = {1, 4.0};
  rc.out_and_back = true;
  rc.fill_duration = false;
  Rng rng(1);
  const Route r = makeRoute(rc, nullptr, rng);
  ASSERT_EQ(r.points.size(), 5u);
  EXPECT_NEAR(r.length(), 80.0, 1e-9);
  const PlanarMotion m = planMotion(r, rc, RobotConfig{}, 10.0, rng);
  const PlanarSample& end = m.samples.back();
  EXPECT_LT(std::hypot(end.x, end.y), 0.1) << "the robot is not back at the start";
  EXPECT_EQ(end.v, 0.0);
  // It stood still at least start_still at the start and 4 s at (30, 0), twice (out and back).
  int still_near_stop = 0;
  for (const auto& s : m.samples) still_near_stop += std::hypot(s.x - 30.0, s.y) < 0.1 && s.v == 0.0;
  EXPECT_GE(still_near_stop * m.dt, 7.5);
  for (std::size_t i = 0; i < static_cast<std::size_t>(rc.start_still / m.dt); ++i) EXPECT_EQ(m.samples[i].v, 0.0);
  double v_max = 0.0;
  for (const auto& s : m.samples) v_max = std::max(v_max, s.v);
  EXPECT_LE(v_max, RobotConfig{}.max_speed + 1e-9);
  EXPECT_GE(v_max, RobotConfig{}.min_speed);
}

TEST(Route, PausesFillTheDurationExactly) {
  RouteConfig rc;
  rc.waypoints = {0, 0, 40, 0};
  Rng rng(2);
  const Route r = makeRoute(rc, nullptr, rng);
  const PlanarMotion m = planMotion(r, rc, RobotConfig{}, 200.0, rng);
  EXPECT_NEAR(m.duration(), 200.0, 0.011);
  EXPECT_NEAR(m.driven_length, 40.0, 0.5);
}

TEST(Route, ExploreStaysInFreeSpaceAndHasTheRequestedLength) {
  const auto world = World::fromMesh(test::boxRoom());
  RouteConfig rc;
  rc.mode = "explore";
  rc.start = {-9.0, -3.0};
  rc.explore_length = 80.0;
  rc.explore_grid = 0.5;
  rc.explore_min_leg = 8.0;
  rc.clearance = 0.6;
  Rng rng(3);
  const Route r = makeRoute(rc, world.get(), rng);
  EXPECT_NEAR(r.length(), 80.0, 1e-6);
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    for (double a = 0.0; a <= 1.0; a += 0.05) {
      const Eigen::Vector2d p = r.points[i - 1] + a * (r.points[i] - r.points[i - 1]);
      EXPECT_TRUE(world->isNavigable(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.4f))
          << "route passes through an obstacle at " << p.transpose();
    }
  }
}

TEST(Route, BadRoutesAreErrors) {
  RouteConfig rc;
  rc.waypoints = {1, 1, 1, 1};
  Rng rng(4);
  EXPECT_THROW(makeRoute(rc, nullptr, rng), std::runtime_error);
  rc.mode = "explore";
  EXPECT_THROW(makeRoute(rc, nullptr, rng), std::runtime_error);
}

}  // namespace
}  // namespace lion::sim
