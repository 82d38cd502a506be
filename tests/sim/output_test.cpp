// Simulation output: bag readable by stock rosbag, calibration.yaml loadable by lion,
// byte-identical files for the same seed, and the `lion simulate` command.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lion/config/lion_config.h"
#include "lion/io/bag_reader.h"
#include "lion/io/tum.h"
#include "lion/sim/sim_output.h"
#include "test_meshes.h"

namespace lion::sim {
namespace {
namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string run(const std::string& cmd, int* status = nullptr) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof(buf), p)) out.append(buf, n);
  const int st = pclose(p);
  if (status) *status = st;
  return out;
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::path(LION_BINARY_DIR) / "test-sim-out" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

SimOutputResult simulateRoom(const fs::path& dir, std::uint64_t seed) {
  Scenario s = test::roomScenario(4.0);
  SimulatorOptions o;
  o.seed = seed;
  Simulator sim(s, std::shared_ptr<const World>(World::fromMesh(test::boxRoom())), o);
  return writeSimulation(sim, dir.string());
}

TEST(SimOutput, WritesABagThatRosbagInfoReads) {
  const fs::path dir = tempDir("rosbag-info");
  const SimOutputResult r = simulateRoom(dir, 1);
  ASSERT_TRUE(fs::exists(r.bag_path));
  EXPECT_EQ(r.stats.imu, 801u);  // 4 s at 200 Hz, both ends included
  EXPECT_EQ(r.stats.wheel, 201u);
  EXPECT_EQ(r.stats.ground_truth, 401u);
  EXPECT_GE(r.stats.scans, 38u);
  int status = -1;
  const std::string info = run("/usr/bin/rosbag info " + r.bag_path, &status);
  ASSERT_EQ(status, 0) << info;
  for (const char* topic : {"/velodyne_points", "/imu/data", "/wheel/odom", "/ground_truth", "/tf_static"}) {
    EXPECT_NE(info.find(topic), std::string::npos) << topic << " missing in:\n" << info;
  }
  EXPECT_NE(info.find("801 msgs"), std::string::npos) << info;
  EXPECT_NE(info.find("sensor_msgs/PointCloud2"), std::string::npos);
  // Ground truth file: starts at the identity, one line per ground-truth sample.
  const Trajectory tum = readTum(r.tum_path);
  ASSERT_EQ(tum.size(), 401u);
  EXPECT_LT(tum.front().T.translation().norm(), 1e-9);
  // calibration.yaml is a lion config with the true extrinsic.
  const LionConfig cal = loadConfigFile(r.calibration_path);
  const Pose T_B_L = cal.extrinsics.T_B_L.toPose();
  EXPECT_LT((T_B_L.translation() - test::roomScenario().T_B_L.toPose().translation()).norm(), 1e-9);
  EXPECT_NEAR(cal.imu.accel_noise_density, ImuModelConfig{}.accel_noise_density, 1e-12);
  EXPECT_NE(readAll(r.svg_path).find("<svg"), std::string::npos);
}

TEST(SimOutput, BagRoundTripsThroughTheBagReader) {
  const fs::path dir = tempDir("round-trip");
  const SimOutputResult r = simulateRoom(dir, 2);
  // The same run, streamed in-process.
  Scenario s = test::roomScenario(4.0);
  SimulatorOptions o;
  o.seed = 2;
  o.ground_truth = false;
  Simulator sim(s, std::shared_ptr<const World>(World::fromMesh(test::boxRoom())), o);
  std::vector<ImuSample> imu;
  std::vector<WheelSample> wheel;
  std::vector<LidarScan> scans;
  sim.run({[&](const ImuSample& m) { imu.push_back(m); }, [&](const WheelSample& m) { wheel.push_back(m); }, nullptr,
           [&](const LidarScan& m) { scans.push_back(m); }});
  BagReader reader(r.bag_path, BagReaderOptions{});
  SensorMessage got;
  std::size_t ni = 0, nw = 0, nl = 0;
  double t_prev = -1.0;
  while (reader.next(got)) {
    EXPECT_GE(got.t, t_prev);  // time-ordered
    t_prev = got.t;
    if (got.kind == SensorMessage::Kind::kImu) {
      ASSERT_LT(ni, imu.size());
      const ImuSample& w = imu[ni++];
      EXPECT_NEAR(got.t, w.t, 1e-8);
      EXPECT_LT((got.imu.acc_B - w.acc_B).norm(), 1e-9);
      EXPECT_LT((got.imu.omega_B - w.omega_B).norm(), 1e-9);
    } else if (got.kind == SensorMessage::Kind::kWheel) {
      ASSERT_LT(nw, wheel.size());
      const WheelSample& w = wheel[nw++];
      EXPECT_NEAR(got.t, w.t, 1e-8);
      EXPECT_NEAR(got.wheel.v_forward, w.v_forward, 1e-9);
      EXPECT_NEAR(got.wheel.yaw_rate, w.yaw_rate, 1e-9);
    } else {
      ASSERT_LT(nl, scans.size());
      const LidarScan& w = scans[nl++];
      EXPECT_NEAR(got.t, w.stamp, 1e-8);
      ASSERT_EQ(got.lidar.points.size(), w.points.size());
      for (std::size_t i = 0; i < w.points.size(); i += 101) {
        EXPECT_LT((got.lidar.points[i].p_L - w.points[i].p_L).norm(), 1e-6f);
        EXPECT_NEAR(got.lidar.points[i].dt, w.points[i].dt, 1e-7f);
        EXPECT_EQ(got.lidar.points[i].ring, w.points[i].ring);
      }
    }
  }
  EXPECT_EQ(ni, imu.size());
  EXPECT_EQ(nw, wheel.size());
  EXPECT_EQ(nl, scans.size());
  EXPECT_EQ(nl, r.stats.scans);
}

TEST(SimOutput, SameSeedGivesByteIdenticalFiles) {
  const fs::path a = tempDir("seed-a"), b = tempDir("seed-b"), c = tempDir("seed-c");
  const SimOutputResult ra = simulateRoom(a, 5), rb = simulateRoom(b, 5), rc = simulateRoom(c, 6);
  for (const char* f : {"room-test.bag", "groundtruth.tum", "calibration.yaml", "world.svg"}) {
    const std::string fa = readAll((a / f).string()), fb = readAll((b / f).string());
    EXPECT_FALSE(fa.empty()) << f;
    EXPECT_TRUE(fa == fb) << f << " differs between two runs with the same seed";
  }
  EXPECT_FALSE(readAll(ra.bag_path) == readAll(rc.bag_path)) << "a different seed gives the same bag";
}

TEST(SimOutput, LionSimulateCommand) {
  const fs::path dir = tempDir("cli");
  // A small tiles world of the world engineer's spec, written as a scenario file.
  const fs::path yaml = dir / "tiny.yaml";
  std::ofstream(yaml) << "name: tiny\nduration: 3\nworld:\n  kind: tiles\n  tiles:\n    rows: [\"D0 S0 D2\"]\n"
                         "route:\n  waypoints: [5, 0, 35, 0]\n";
  int status = -1;
  const std::string out = run(std::string(LION_CLI) + " simulate --scenario " + yaml.string() + " --out " +
                                  (dir / "out").string() + " --duration 2 --seed 3",
                              &status);
  ASSERT_EQ(status, 0) << out;
  for (const char* f : {"tiny.bag", "groundtruth.tum", "calibration.yaml", "world.svg"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f << "\n" << out;
  }
  EXPECT_EQ(readTum((dir / "out" / "groundtruth.tum").string()).size(), 201u);
  // A bad scenario name is a clear error, not a crash.
  const std::string bad = run(std::string(LION_CLI) + " simulate --scenario no-such-scenario --out " + (dir / "x").string(), &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(bad.find("no-such-scenario"), std::string::npos) << bad;
}

}  // namespace
}  // namespace lion::sim
