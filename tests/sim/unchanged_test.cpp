// The ground robot's motion and sensors are what they were before the car, handheld and
// street additions: a fixed route (sharp corners turned in place, a stop, pauses that fill
// the duration) over a flat floor, followed with the default (Husky) robot, and the default
// IMU and wheel models sampled along it, hashed and compared with the hash recorded with the
// code before those additions (commit d6ce876). The new keys default to the old behaviour.
// No ray casting is involved (Embree's results depend on the CPU's vector width), only
// IEEE double arithmetic (x86-64 SSE2, no FMA contraction) and libm.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <iostream>

#include "lion/sim/imu_model.h"
#include "lion/sim/planar_motion.h"
#include "lion/sim/random.h"
#include "lion/sim/route.h"
#include "lion/sim/terrain_follower.h"
#include "lion/sim/wheel_model.h"

namespace lion::sim {
namespace {

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(double v) {
    unsigned char b[sizeof(double)];
    std::memcpy(b, &v, sizeof(v));
    for (unsigned char c : b) h = (h ^ c) * 0x100000001b3ull;
  }
  void add(const Vec3& v) {
    for (int i = 0; i < 3; ++i) add(v[i]);
  }
};

TEST(Unchanged, GroundRobotMotionImuAndWheelsMatchTheRecordedHash) {
  RouteConfig rc;
  rc.waypoints = {0, 0, 20, 0, 20, 12, 4, 12, 4, 4, 30, -6};
  rc.stops = {2, 4.0};
  rc.mean_pause = 10.0;
  const RobotConfig robot;  // the Husky defaults
  Rng route_rng(11), motion_rng(12), terrain_rng(13);
  const Route route = makeRoute(rc, nullptr, route_rng);
  const PlanarMotion motion = planMotion(route, rc, robot, 150.0, motion_rng);
  const GroundTruthTrajectory gt = followTerrain(motion, nullptr, robot, 100.0, terrain_rng);
  Fnv motion_hash, imu_hash, wheel_hash;
  for (const PlanarSample& s : motion.samples) {
    motion_hash.add(s.x);
    motion_hash.add(s.y);
    motion_hash.add(s.yaw);
    motion_hash.add(s.v);
  }
  ImuModel imu(ImuModelConfig{}, 3);
  WheelModel wheel(WheelModelConfig{}, robot.track, 3);
  const double t_end = gt.spline.endTime();
  for (long k = 0; 100.0 + k / 200.0 <= t_end; ++k) {
    const double t = 100.0 + k / 200.0;
    const TrajectoryState s = gt.spline.evaluate(t);
    motion_hash.add(s.T_W_B.translation());
    motion_hash.add(s.omega_B);
    const ImuSample m = imu.measure(gt.spline, t);
    imu_hash.add(m.acc_B);
    imu_hash.add(m.omega_B);
    if (k % 4 == 0) {
      const WheelSample w = wheel.measure(gt.spline, t);
      wheel_hash.add(w.v_forward);
      wheel_hash.add(w.yaw_rate);
    }
  }
  std::cout << std::hex << "motion 0x" << motion_hash.h << ", imu 0x" << imu_hash.h << ", wheel 0x" << wheel_hash.h
            << std::dec << " (" << motion.samples.size() << " planar samples, " << motion.driven_length << " m)\n";
  EXPECT_EQ(motion.samples.size(), 15001u);
  EXPECT_EQ(motion_hash.h, 0xa91a4de78e5dffc8ull);
  EXPECT_EQ(imu_hash.h, 0x117af4c9a9baffe0ull);
  EXPECT_EQ(wheel_hash.h, 0x7ee9847de770932cull);
}

}  // namespace
}  // namespace lion::sim
