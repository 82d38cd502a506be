// The road scenarios: a car at 10-20 m/s through the street world, the HDL-64E-class lidar,
// and motion-compensated (deskewed, no time field) output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <vector>

#include "lion/config/lion_config.h"
#include "lion/io/bag_reader.h"
#include "lion/io/pointcloud2.h"
#include "lion/sim/imu_model.h"
#include "lion/sim/lidar_model.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"
#include "lion/sim/street.h"

namespace lion::sim {
namespace {
namespace fs = std::filesystem;
const std::string kDir = std::string(LION_SOURCE_DIR) + "/config/scenarios";
constexpr double kPi = 3.14159265358979323846;

Scenario road(const std::string& name = "road") { return loadScenarioFile(findScenario(name, {kDir})); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(Road, ScenariosLoad) {
  for (const char* n : {"road", "road-compensated"}) {
    const Scenario s = road(n);
    EXPECT_EQ(s.platform, "ground");
    EXPECT_EQ(s.world.kind, "street");
    EXPECT_EQ(s.lidar.model, "hdl64");
    EXPECT_TRUE(s.wheel.enabled);
    EXPECT_GE(s.duration, 120.0);
    EXPECT_LE(s.duration, 180.0);
  }
  EXPECT_FALSE(road("road").lidar.motion_compensated);
  EXPECT_TRUE(road("road-compensated").lidar.motion_compensated);
}

TEST(Road, StreetWorldIsFlatGroundWithBuildingsAndClearIntersections) {
  const Scenario s = road();
  const auto w = World::build(s.world, 1);
  EXPECT_LT(w->numShellTriangles(), w->mesh().triangles.size());
  for (int i = 0; i <= s.world.street.blocks_x; ++i) {
    for (int j = 0; j <= s.world.street.blocks_y; ++j) {
      const Eigen::Vector2d c = streetIntersection(s.world.street, i, j);
      EXPECT_NEAR(w->floorHeight(static_cast<float>(c.x()), static_cast<float>(c.y()), 0.5f), 0.0f, 1e-4f);
      EXPECT_TRUE(w->isNavigable(static_cast<float>(c.x()), static_cast<float>(c.y()), 6.0f)) << i << " " << j;
    }
  }
  // Looking across a block from a street: a facade within the block, above 6 m high.
  const Eigen::Vector2d c = streetIntersection(s.world.street, 1, 0) + Eigen::Vector2d(40.0, 0.0);
  int facades = 0;
  for (double x = -30.0; x <= 30.0; x += 2.0) {
    Ray r;
    r.origin_W = Eigen::Vector3f(static_cast<float>(c.x() + x), static_cast<float>(c.y()), 5.0f);
    r.dir_W = Eigen::Vector3f(0.0f, 1.0f, 0.0f);
    r.max_range = 60.0f;
    const RayHit h = w->castRay(r);
    facades += h.hit && h.range > 8.0f && h.range < 8.0f + 0.5f * static_cast<float>(s.world.street.block_width);
  }
  EXPECT_GT(facades, 15);
  // Up into the sky: nothing within any lidar's range.
  Ray up;
  up.origin_W = Eigen::Vector3f(static_cast<float>(c.x()), static_cast<float>(c.y()), 1.7f);
  up.dir_W = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
  up.max_range = 150.0f;
  EXPECT_FALSE(w->castRay(up).hit);
}

TEST(Road, CarDrivesTheStreetsAtTenToTwentyMetresPerSecond) {
  Scenario s = road();
  s.imu.noiseless = true;
  SimulatorOptions o;
  o.lidar = false;
  Simulator sim(s, o);
  const GroundTruthTrajectory& gt = sim.trajectory();
  std::vector<double> cruise, vib;
  double max_speed = 0.0, max_turn_speed = 0.0, max_yaw_rate = 0.0, max_lat = 0.0;
  // Turns: stretches with |yaw rate| > 0.05 rad/s (gaps under 1 s joined) and their net yaw.
  std::vector<double> turns;
  double turn_start_yaw = 0.0, last_turning = -1e9, yaw0 = 0.0, yaw_end = 0.0, last_yaw = 0.0;
  bool first = true;
  std::size_t n = 0, in_band = 0;
  for (double t = sim.startTime(); t <= sim.endTime(); t += 0.01) {
    Vec6 v, d1, d2;
    gt.spline.channels(t, v, d1, d2);
    const double speed = d1.head<2>().norm(), yaw_rate = d1[3];
    max_speed = std::max(max_speed, speed);
    max_yaw_rate = std::max(max_yaw_rate, std::abs(yaw_rate));
    max_lat = std::max(max_lat, std::abs(speed * yaw_rate));
    if (first) yaw0 = v[3], first = false;
    yaw_end = v[3];
    if (std::abs(yaw_rate) > 0.05) {
      if (t - last_turning > 1.0) {
        if (!turns.empty()) turns.back() = last_yaw - turn_start_yaw;
        turns.push_back(0.0);
        turn_start_yaw = v[3];
      }
      last_turning = t;
      last_yaw = v[3];
    }
    if (std::abs(yaw_rate) > 0.3) max_turn_speed = std::max(max_turn_speed, speed);
    if (speed > 1.0) {
      ++n;
      in_band += speed >= 10.0 && speed <= 20.0;
    }
    // Cruising on a straight leg: speed and heading steady over +-1 s.
    Vec6 va, da, dda, vb, db, ddb;
    gt.spline.channels(t - 1.0, va, da, dda);
    gt.spline.channels(t + 1.0, vb, db, ddb);
    const bool steady = std::abs(db.head<2>().norm() - da.head<2>().norm()) < 0.1 && std::abs(vb[3] - va[3]) < 0.01;
    if (steady && speed > 1.0) {
      cruise.push_back(speed);
      vib.push_back(idealImu(gt.spline, t, 9.81).acc_B.z());
    }
  }
  if (!turns.empty()) turns.back() = last_yaw - turn_start_yaw;
  std::vector<double> big_turns;
  for (double tr : turns)
    if (std::abs(tr) > 0.25 * kPi) big_turns.push_back(tr);
  ASSERT_GT(cruise.size(), 3000u);
  const auto [lo, hi] = std::minmax_element(cruise.begin(), cruise.end());
  double mean = 0.0, sq = 0.0;
  for (double a : vib) mean += a / vib.size();
  for (double a : vib) sq += (a - mean) * (a - mean) / vib.size();
  std::cout << "road: path " << gt.path_length << " m, cruise " << *lo << ".." << *hi << " m/s, max " << max_speed
            << " m/s, max speed in turns " << max_turn_speed << " m/s, max yaw rate " << max_yaw_rate
            << " rad/s, max lateral acc " << max_lat << " m/s^2, " << big_turns.size() << " turns, net yaw "
            << (yaw_end - yaw0) * 180.0 / kPi << " deg, "
            << static_cast<double>(in_band) / n * 100 << " % of the moving time in 10-20 m/s, vertical vibration "
            << std::sqrt(sq) << " m/s^2 std\n";
  EXPECT_GE(*lo, 10.0);
  EXPECT_LE(*hi, 20.0);
  EXPECT_LE(max_speed, 20.5);
  EXPECT_LT(max_turn_speed, 9.0) << "turns at intersections are taken slowly";
  EXPECT_GT(static_cast<double>(in_band) / n, 0.6);
  EXPECT_LE(max_yaw_rate, s.robot.max_yaw_rate + 0.01);
  EXPECT_LT(max_lat, 7.0);
  EXPECT_EQ(big_turns.size(), 6u);
  for (double tr : big_turns) EXPECT_NEAR(std::abs(tr), 0.5 * kPi, 10.0 * kPi / 180.0) << "a 90 deg turn at an intersection";
  EXPECT_NEAR(yaw_end - yaw0, 2.0 * kPi, 5.0 * kPi / 180.0);  // five left turns and one right turn
  EXPECT_GT(gt.path_length, 1500.0);
  EXPECT_LT(gt.path_length, 2500.0);
  EXPECT_GT(std::sqrt(sq), 0.01);
  EXPECT_LT(std::sqrt(sq), 1.0);  // a car body: far below the Husky's ~2 m/s^2 on rock
  // The car stays on the streets: no building, pole or parked car within 1.5 m.
  for (const Eigen::Vector2d& p : gt.path_xy_M) {
    EXPECT_TRUE(sim.world().isNavigable(static_cast<float>(p.x()), static_cast<float>(p.y()), 1.5f)) << p.transpose();
  }
}

TEST(Road, RunsWithoutWheelOdometry) {
  Scenario s = road();
  s.wheel.enabled = false;
  SimulatorOptions o;
  o.duration = 2.0;
  o.lidar = false;
  Simulator sim(s, o);
  std::size_t wheel = 0, imu = 0;
  sim.run({[&](const ImuSample&) { ++imu; }, [&](const WheelSample&) { ++wheel; }, nullptr, nullptr});
  EXPECT_EQ(wheel, 0u);
  EXPECT_EQ(imu, 401u);
  s.wheel.enabled = true;
  Simulator with(s, o);
  wheel = 0;
  with.run({nullptr, [&](const WheelSample&) { ++wheel; }, nullptr, nullptr});
  EXPECT_EQ(wheel, 101u);
}

/// Range residual of a return: a ray cast from `origin` towards the point, minus the
/// distance to the point [m]; NaN when the ray hits nothing.
double rangeResidual(const World& w, const Vec3& origin, const Vec3& p) {
  const Vec3 d = p - origin;
  Ray r;
  r.origin_W = origin.cast<float>();
  r.dir_W = d.normalized().cast<float>();
  r.max_range = static_cast<float>(d.norm() + 5.0);
  const RayHit h = w.castRay(r);
  return h.hit ? static_cast<double>(h.range) - d.norm() : std::nan("");
}

struct ResidualStats {
  double median_abs = 0.0, within = 0.0;  ///< median |residual| [m], fraction within 0.1 m
};
ResidualStats stats(const std::vector<double>& r) {
  std::vector<double> a;
  std::size_t ok = 0;
  for (double x : r) {
    a.push_back(std::isfinite(x) ? std::abs(x) : 1e9);
    ok += std::isfinite(x) && std::abs(x) < 0.1;
  }
  return {median(a), static_cast<double>(ok) / r.size()};
}

// The deskewed cloud, placed with the ground-truth pose at the stamp, lands on the world's
// surfaces (range residuals at the range noise); so does the raw cloud when each point is
// placed with the pose at its own time. Placed at the stamp, the raw cloud of a sweep in a
// turn (the car yaws about 4 deg during the sweep) misses the facades; on a straight leg the
// error runs along the street's ground and facades, which hides it from this oracle.
TEST(Road, MotionCompensatedCloudLiesOnTheWorldAtTheStampPose) {
  const Scenario s = road();
  std::shared_ptr<const World> world(World::build(s.world, 1));
  SimulatorOptions o;
  o.lidar = false;
  Simulator sim(s, world, o);
  const GroundTruthTrajectory& gt = sim.trajectory();
  double t_cruise = sim.startTime() + 20.0, t_turn = sim.startTime() + 20.0;
  while (t_cruise < sim.endTime() && gt.spline.evaluate(t_cruise).v_W.norm() < 12.0) t_cruise += 0.5;
  double w_turn = 0.0;
  for (double t = sim.startTime(); t < sim.endTime() - 1.0; t += 0.05) {
    const double w = std::abs(gt.spline.evaluate(t).omega_B.z());
    if (w > w_turn) w_turn = w, t_turn = t - 0.05;  // the sweep spans the fastest yaw
  }
  ASSERT_LT(t_cruise, sim.endTime() - 1.0);
  ASSERT_GT(w_turn, 0.5);
  const Pose T_B_L = s.T_B_L.toPose();
  for (const double t_scan : {t_cruise, t_turn}) {
    const bool turn = t_scan == t_turn;
    LidarModelConfig raw_cfg = s.lidar, comp_cfg = s.lidar;
    raw_cfg.motion_compensated = false;
    comp_cfg.motion_compensated = true;
    LidarModel raw_lidar(raw_cfg, T_B_L, 5, t_scan), comp_lidar(comp_cfg, T_B_L, 5, t_scan);
    const auto T_M_B = [&gt](double t) { return gt.T_M_B(t); };
    const LidarScan raw = raw_lidar.nextSweep(*world, T_M_B), comp = comp_lidar.nextSweep(*world, T_M_B);
    ASSERT_EQ(raw.stamp, comp.stamp);
    ASSERT_EQ(raw.points.size(), comp.points.size());
    ASSERT_GT(raw.points.size(), 20000u);
    EXPECT_EQ(raw.time_source, PointTimeSource::kMeasured);
    EXPECT_EQ(comp.time_source, PointTimeSource::kNone);
    const Pose T_M_L0 = gt.T_M_B(comp.stamp) * T_B_L;
    std::vector<double> r_comp, r_own, r_stamp;
    float max_dt = 0.0f;
    for (std::size_t i = 0; i < comp.points.size(); ++i) {
      ASSERT_EQ(comp.points[i].dt, 0.0f);
      ASSERT_EQ(comp.points[i].ring, raw.points[i].ring);
      max_dt = std::max(max_dt, raw.points[i].dt);
      // The same return, moved from its firing pose into L(stamp).
      const Pose T_M_Li = gt.T_M_B(raw.stamp + raw.points[i].dt) * T_B_L;
      const Vec3 p_raw_M = T_M_Li * raw.points[i].p_L.cast<double>();
      const Vec3 p_comp_M = T_M_L0 * comp.points[i].p_L.cast<double>();
      ASSERT_LT((p_raw_M - p_comp_M).norm(), 2e-3) << i;
      if (i % 13 != 0) continue;
      r_comp.push_back(rangeResidual(*world, T_M_L0.translation(), p_comp_M));
      r_own.push_back(rangeResidual(*world, T_M_Li.translation(), p_raw_M));
      r_stamp.push_back(rangeResidual(*world, T_M_L0.translation(), T_M_L0 * raw.points[i].p_L.cast<double>()));
    }
    EXPECT_GT(max_dt, 0.09f);
    const ResidualStats sc = stats(r_comp), so = stats(r_own), ss = stats(r_stamp);
    const TrajectoryState st = gt.spline.evaluate(raw.stamp);
    std::cout << "road sweep at " << st.v_W.norm() << " m/s, yaw rate " << st.omega_B.z()
              << " rad/s: median |range residual| compensated at the stamp " << sc.median_abs << " m (" << sc.within * 100
              << " % within 0.1 m), raw at each point's time " << so.median_abs << " m (" << so.within * 100
              << " %), raw at the stamp " << ss.median_abs << " m (" << ss.within * 100 << " %)\n";
    const double sigma = s.lidar.range_noise;
    EXPECT_LT(sc.median_abs, 1.2 * sigma);  // |N(0, sigma)| has median 0.67 sigma
    EXPECT_LT(so.median_abs, 1.2 * sigma);
    EXPECT_GT(sc.within, 0.9);
    EXPECT_GT(so.within, 0.9);
    if (turn) {
      EXPECT_GT(ss.median_abs, 2.0 * sc.median_abs) << "the raw cloud at the stamp pose should be distorted";
      EXPECT_LT(ss.within, sc.within - 0.2);
    }
  }
}

TEST(Road, CompensatedBagHasNoTimeField) {
  // The encoder: a scan without per-point times is written without the time field.
  LidarScan scan;
  scan.stamp = 5.0;
  scan.time_source = PointTimeSource::kNone;
  scan.points.resize(3);
  const RawPointCloud c = encodeVelodyne(scan);
  EXPECT_EQ(c.point_step, 18u);
  for (const CloudField& f : c.fields) EXPECT_NE(f.name, "time");
  scan.time_source = PointTimeSource::kMeasured;
  EXPECT_EQ(encodeVelodyne(scan).point_step, 22u);

  const fs::path dir = fs::path(LION_BINARY_DIR) / "test-sim-out" / "road-compensated";
  fs::remove_all(dir);
  Scenario s = road("road-compensated");
  SimulatorOptions o;
  o.duration = 1.5;
  Simulator sim(s, o);
  const SimOutputResult r = writeSimulation(sim, dir.string());
  const LionConfig cal = loadConfigFile(r.calibration_path);
  EXPECT_EQ(cal.lidar.time_field, LidarTimeField::kNone);
  EXPECT_FALSE(cal.lidar.derive_time_from_azimuth);
  BagReader reader(r.bag_path, bagReaderOptionsFromConfig(cal));
  SensorMessage m;
  std::size_t scans = 0, wheel = 0;
  while (reader.next(m)) {
    wheel += m.kind == SensorMessage::Kind::kWheel;
    if (m.kind != SensorMessage::Kind::kLidar) continue;
    ++scans;
    EXPECT_EQ(m.lidar.time_source, PointTimeSource::kNone);
    for (const auto& p : m.lidar.points) ASSERT_EQ(p.dt, 0.0f);
  }
  EXPECT_GE(scans, 13u);
  EXPECT_GT(wheel, 0u);
  ASSERT_NE(reader.lidarLayout(), nullptr);
  EXPECT_EQ(reader.lidarLayout()->time_field, "");
  // Read with the automatic field choice, the cloud still offers no time field.
  BagReader auto_reader(r.bag_path, BagReaderOptions{});
  while (auto_reader.next(m) && m.kind != SensorMessage::Kind::kLidar) {
  }
  ASSERT_NE(auto_reader.lidarLayout(), nullptr);
  EXPECT_EQ(auto_reader.lidarLayout()->time_field, "");
  EXPECT_NE(auto_reader.lidarLayout()->time_source, PointTimeSource::kMeasured);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lion::sim
