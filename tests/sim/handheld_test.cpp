// The handheld scenarios: a walking person's 6-DoF motion (fast yaw, pitch swings, step
// bob), the IMU as the exact derivative of that motion, no wheel stream, the OS0 lidar.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <vector>

#include "lion/core/so3.h"
#include "lion/io/bag_reader.h"
#include "lion/sim/imu_model.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"

namespace lion::sim {
namespace {
namespace fs = std::filesystem;
const std::string kDir = std::string(LION_SOURCE_DIR) + "/config/scenarios";
constexpr double kDeg = 3.14159265358979323846 / 180.0;

Scenario handheld(const std::string& name = "handheld") { return loadScenarioFile(findScenario(name, {kDir})); }

std::unique_ptr<Simulator> motionOnly(const Scenario& s, bool noiseless_imu = false) {
  Scenario sc = s;
  sc.imu.noiseless = noiseless_imu;
  SimulatorOptions o;
  o.seed = 1;
  o.lidar = false;
  return std::make_unique<Simulator>(sc, o);
}

TEST(Handheld, ScenariosLoadWithoutWheelsAndWithTheOs0) {
  for (const char* n : {"handheld", "handheld-2hz"}) {
    const Scenario s = handheld(n);
    EXPECT_EQ(s.platform, "handheld") << n;
    EXPECT_FALSE(s.wheel.enabled) << n;
    EXPECT_FALSE(s.lidar.mask_body) << n;
    EXPECT_EQ(s.lidar.model, "os0-64") << n;
    EXPECT_EQ(s.world.kind, "office-tunnel") << n;
    EXPECT_GE(s.duration, 120.0);
    EXPECT_LE(s.duration, 180.0);
  }
  EXPECT_DOUBLE_EQ(handheld("handheld").lidar.rate, 10.0);
  EXPECT_DOUBLE_EQ(handheld("handheld-2hz").lidar.rate, 2.0);
  // A handheld rig with wheel odometry is a configuration error.
  EXPECT_THROW(loadScenarioString("name: x\nplatform: handheld\nroute:\n  waypoints: [0, 0, 1, 1]\n"), ConfigError);
  EXPECT_NO_THROW(loadScenarioString("name: x\nplatform: handheld\nwheel:\n  enabled: false\nroute:\n  waypoints: [0, 0, 1, 1]\n"));
  EXPECT_THROW(loadScenarioString("name: x\nplatform: skateboard\n"), ConfigError);
}

TEST(Handheld, MotionIsASixDofWalkWithFastTurnsAndPitchSwings) {
  auto sim = motionOnly(handheld());
  const GroundTruthTrajectory& gt = sim->trajectory();
  const double t0 = sim->startTime(), t1 = sim->endTime();
  // Standing still for the first 2 s (the estimator's static initialization).
  for (double t = t0; t < t0 + 2.0; t += 0.01) {
    const TrajectoryState s = gt.spline.evaluate(t);
    ASSERT_LT(s.v_W.norm() + s.omega_B.norm(), 1e-12) << "moving at t = " << t - t0;
  }
  double max_yaw_rate = 0.0, max_pitch = 0.0, max_roll = 0.0, max_speed = 0.0;
  std::vector<double> walking_speeds;
  for (double t = t0; t <= t1; t += 0.01) {
    Vec6 v, d1, d2;
    gt.spline.channels(t, v, d1, d2);
    max_yaw_rate = std::max(max_yaw_rate, std::abs(d1[3]));
    max_pitch = std::max(max_pitch, std::abs(v[4]));
    max_roll = std::max(max_roll, std::abs(v[5]));
    const double speed = d1.head<2>().norm();
    max_speed = std::max(max_speed, speed);
    if (speed > 0.5) walking_speeds.push_back(speed);
  }
  std::cout << "handheld: max yaw rate " << max_yaw_rate / kDeg << " deg/s, max |pitch| " << max_pitch / kDeg
            << " deg, max |roll| " << max_roll / kDeg << " deg, max speed " << max_speed << " m/s, path " << gt.path_length
            << " m\n";
  EXPECT_GE(max_yaw_rate, 90.0 * kDeg);
  EXPECT_LE(max_yaw_rate, 110.0 * kDeg);
  EXPECT_GE(max_pitch, 15.0 * kDeg) << "no pitch swing";
  EXPECT_LE(max_pitch, 32.0 * kDeg);
  EXPECT_GE(max_roll, 1.0 * kDeg) << "no roll sway";
  EXPECT_LE(max_roll, 6.0 * kDeg);
  ASSERT_GT(walking_speeds.size(), 1000u);
  std::nth_element(walking_speeds.begin(), walking_speeds.begin() + walking_speeds.size() / 2, walking_speeds.end());
  const double median = walking_speeds[walking_speeds.size() / 2];
  EXPECT_GT(median, 1.0);
  EXPECT_LT(median, 1.5);
  EXPECT_LT(max_speed, 1.8);
  EXPECT_GT(gt.path_length, 150.0);
  EXPECT_LT(gt.path_length, 180.0);
  // The walk stays in free space (office corridors and the tunnel).
  for (const Eigen::Vector2d& p : gt.path_xy_M) {
    EXPECT_TRUE(sim->world().isNavigable(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.3f)) << p.transpose();
  }
}

// handheld-calibration: the rig swung on purpose, roll and pitch up to about 30 deg, yaw
// sweeps on top of the walk, 30 cm of height change; still for the static initialization.
TEST(Handheld, CalibrationWaveExcitesEveryAxis) {
  const Scenario sc = handheld("handheld-calibration");
  EXPECT_EQ(sc.platform, "handheld");
  EXPECT_FALSE(sc.wheel.enabled);
  auto sim = motionOnly(sc);
  const GroundTruthTrajectory& gt = sim->trajectory();
  const double t0 = sim->startTime();
  for (double t = t0; t < t0 + 2.0; t += 0.01) ASSERT_LT(gt.spline.evaluate(t).omega_B.norm(), 1e-12) << t - t0;
  double max_roll = 0.0, max_pitch = 0.0, max_rate_x = 0.0, max_rate_y = 0.0, max_rate_z = 0.0;
  double z_min = 1e9, z_max = -1e9;
  for (double t = t0 + 3.0; t <= t0 + 25.0; t += 0.01) {
    Vec6 v, d1, d2;
    gt.spline.channels(t, v, d1, d2);
    max_pitch = std::max(max_pitch, std::abs(v[4]));
    max_roll = std::max(max_roll, std::abs(v[5]));
    z_min = std::min(z_min, v[2]);
    z_max = std::max(z_max, v[2]);
    const Vec3 w = gt.spline.evaluate(t).omega_B;
    max_rate_x = std::max(max_rate_x, std::abs(w.x()));
    max_rate_y = std::max(max_rate_y, std::abs(w.y()));
    max_rate_z = std::max(max_rate_z, std::abs(w.z()));
  }
  std::cout << "handheld-calibration, first 25 s: max |roll| " << max_roll / kDeg << " deg, max |pitch| "
            << max_pitch / kDeg << " deg, body rates (" << max_rate_x / kDeg << ", " << max_rate_y / kDeg << ", "
            << max_rate_z / kDeg << ") deg/s, height range " << z_max - z_min << " m\n";
  EXPECT_GT(max_roll, 25.0 * kDeg);
  EXPECT_LT(max_roll, 33.0 * kDeg);
  EXPECT_GT(max_pitch, 25.0 * kDeg);
  EXPECT_LT(max_pitch, 33.0 * kDeg);
  for (double r : {max_rate_x, max_rate_y, max_rate_z}) EXPECT_GT(r, 25.0 * kDeg);
  EXPECT_GT(z_max - z_min, 0.2);
}

// The step bob: in the office (flat floor) the height oscillates by 2-4 cm peak to peak at
// about the 2 Hz step frequency while walking.
TEST(Handheld, StepBobIsAFewCentimetresAtTheStepFrequency) {
  auto sim = motionOnly(handheld());
  const GroundTruthTrajectory& gt = sim->trajectory();
  // A window of steady walking in the first corridor (x from 10 to 22 m in the mesh frame).
  double ta = -1.0, tb = -1.0;
  for (double t = sim->startTime(); t < sim->endTime(); t += 0.01) {
    const Vec3 p_M = gt.T_M_B(t).translation();
    if (ta < 0.0 && p_M.x() > 10.0) ta = t;
    if (ta > 0.0 && p_M.x() > 22.0) {
      tb = t;
      break;
    }
  }
  ASSERT_GT(tb, ta + 5.0);
  double zmin = 1e9, zmax = -1e9;
  int crossings = 0;
  double prev_vz = 0.0;
  for (double t = ta; t < tb; t += 0.005) {
    const TrajectoryState s = gt.spline.evaluate(t);
    zmin = std::min(zmin, s.T_W_B.translation().z());
    zmax = std::max(zmax, s.T_W_B.translation().z());
    if (t > ta && (s.v_W.z() > 0.0) != (prev_vz > 0.0)) ++crossings;
    prev_vz = s.v_W.z();
  }
  const double f = 0.5 * crossings / (tb - ta);
  std::cout << "handheld bob: " << (zmax - zmin) * 100 << " cm peak to peak, " << f << " Hz\n";
  EXPECT_GT(zmax - zmin, 0.02);
  EXPECT_LT(zmax - zmin, 0.045);
  EXPECT_GT(f, 1.6);
  EXPECT_LT(f, 2.4);
}

// The IMU is the derivative of the same trajectory: the noiseless gyro integrated over a
// 10 s window around the fastest turn reproduces the ground-truth rotation, the noiseless
// accelerometer the position; with the default noise the gyro error is what its bias and
// white noise allow.
TEST(Handheld, IntegratedImuMatchesGroundTruthAroundTheFastestTurn) {
  auto sim = motionOnly(handheld(), true);
  const SplineTrajectory& traj = sim->trajectory().spline;
  double t_fast = sim->startTime(), w_fast = 0.0;
  for (double t = sim->startTime(); t < sim->endTime() - 6.0; t += 0.01) {
    const double w = traj.evaluate(t).omega_B.norm();
    if (w > w_fast) w_fast = w, t_fast = t;
  }
  ASSERT_GT(w_fast, 1.4);
  const double ta = std::max(sim->startTime(), t_fast - 5.0), tb = ta + 10.0;
  const Vec3 g(0.0, 0.0, -9.81);
  ImuModelConfig noisy_cfg;  // the scenario's (default) IMU noise
  ImuModel noisy(noisy_cfg, 3);
  const TrajectoryState s0 = traj.evaluate(ta);
  Mat3 R = s0.T_W_B.linear(), Rn = R;
  Vec3 v = s0.v_W, p = s0.T_W_B.translation();
  const double dt = 1.0 / 200.0;
  ImuSample m0 = idealImu(traj, ta, 9.81), n0 = noisy.measure(traj, ta);
  double max_r = 0.0, max_p = 0.0;
  for (double t = ta; t < tb - 0.5 * dt; t += dt) {
    const ImuSample m1 = idealImu(traj, t + dt, 9.81), n1 = noisy.measure(traj, t + dt);
    const Vec3 a0 = R * m0.acc_B + g;
    const Vec3 dphi = 0.5 * (m0.omega_B + m1.omega_B) * dt + (dt * dt / 12.0) * m0.omega_B.cross(m1.omega_B);
    const Mat3 R1 = R * expSO3(dphi);
    const Vec3 a1 = R1 * m1.acc_B + g;
    p += v * dt + (2.0 * a0 + a1) * dt * dt / 6.0;
    v += 0.5 * (a0 + a1) * dt;
    R = R1;
    Rn = Rn * expSO3(0.5 * (n0.omega_B + n1.omega_B) * dt);
    m0 = m1;
    n0 = n1;
    const Pose T = traj.pose(t + dt);
    max_r = std::max(max_r, rotationAngleBetween(R, T.linear()));
    max_p = std::max(max_p, (p - T.translation()).norm());
  }
  const double noisy_err = rotationAngleBetween(Rn, traj.pose(tb).linear());
  std::cout << "handheld IMU over 10 s around " << w_fast / kDeg << " deg/s: noiseless rotation " << max_r
            << " rad, position " << max_p << " m; noisy gyro " << noisy_err << " rad (bias " << noisy.gyroBias().norm()
            << " rad/s)\n";
  EXPECT_LT(max_r, 1e-3);
  EXPECT_LT(max_p, 0.05);
  const double allowed = 10.0 * (noisy.gyroBias().norm() + 1e-4) + 4.0 * noisy_cfg.gyro_noise_density * std::sqrt(10.0);
  EXPECT_LT(noisy_err, allowed);
}

TEST(Handheld, TwoHertzVariantHasTheSameTrajectoryAndHalfSecondSweeps) {
  auto a = motionOnly(handheld("handheld"));
  auto b = motionOnly(handheld("handheld-2hz"));
  for (double t = a->startTime(); t < a->endTime(); t += 3.7) {
    EXPECT_LT((a->trajectory().spline.pose(t).matrix() - b->trajectory().spline.pose(t).matrix()).norm(), 1e-12);
  }
  Scenario s = handheld("handheld-2hz");
  SimulatorOptions o;
  o.duration = 3.0;
  o.imu = o.wheel = o.ground_truth = false;
  Simulator sim(s, o);
  std::vector<LidarScan> scans;
  sim.run({nullptr, nullptr, nullptr, [&](const LidarScan& l) { scans.push_back(l); }});
  ASSERT_GE(scans.size(), 4u);
  for (std::size_t i = 1; i < scans.size(); ++i) EXPECT_NEAR(scans[i].stamp - scans[i - 1].stamp, 0.5, 0.005);
  float max_dt = 0.0f;
  for (const auto& p : scans[1].points) max_dt = std::max(max_dt, p.dt);
  EXPECT_GT(max_dt, 0.49f);
  EXPECT_LT(max_dt, 0.505f);  // the motor runs at 2 Hz * (1 + e), e ~ 0.2 %
  EXPECT_GT(scans[1].points.size(), 55000u);  // 64 x 1024 rays indoors
}

TEST(Handheld, BagHasNoWheelTopic) {
  const fs::path dir = fs::path(LION_BINARY_DIR) / "test-sim-out" / "handheld-bag";
  fs::remove_all(dir);
  Scenario s = handheld();
  SimulatorOptions o;
  o.duration = 2.0;
  Simulator sim(s, o);
  const SimOutputResult r = writeSimulation(sim, dir.string());
  EXPECT_EQ(r.stats.wheel, 0u);
  EXPECT_EQ(r.stats.imu, 401u);
  BagReader reader(r.bag_path, BagReaderOptions{});
  SensorMessage m;
  std::size_t wheel = 0, imu = 0, lidar = 0;
  std::set<std::uint16_t> rings;
  while (reader.next(m)) {
    wheel += m.kind == SensorMessage::Kind::kWheel;
    imu += m.kind == SensorMessage::Kind::kImu;
    if (m.kind == SensorMessage::Kind::kLidar) {
      ++lidar;
      for (const auto& p : m.lidar.points) rings.insert(p.ring);
    }
  }
  EXPECT_EQ(wheel, 0u);
  EXPECT_EQ(imu, 401u);
  EXPECT_GE(lidar, 18u);
  EXPECT_EQ(rings.size(), 64u);
  EXPECT_EQ(reader.stats().messages.count("/wheel/odom") ? reader.stats().messages.at("/wheel/odom") : 0u, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lion::sim
