// The first hour on a user's robot: `lion config --from-bag` writes a config from what a
// recording holds (the simulated bag's /tf_static gives back the true T_B_L; several IMU
// topics are listed), the progress line of the long commands appears only on a terminal
// (run under a pseudo-terminal with util-linux `script`), `--quiet` removes it, bare `lion`
// exits 2 and `lion simulate --help` names the scenarios. Real processes.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "lion_cli.h"
#include "lion/io/bag_writer.h"

namespace {

namespace fs = std::filesystem;
using Result = lion::test::CommandResult;

using lion::test::cli::run;
using lion::test::cli::lion;

std::string contents(const fs::path& p) { return lion::test::fileContents(p.string()); }

std::vector<double> list(const YAML::Node& n) { return n.as<std::vector<double>>(); }

/// Whether util-linux `script` can give a command a pseudo-terminal here.
bool haveScript() { return std::system("script -qec true /dev/null > /dev/null 2>&1") == 0; }

/// `cmd` with stdin, stdout and stderr on a pseudo-terminal; the terminal's output.
Result onTerminal(const std::string& cmd) {
  return lion::test::runCommand("script -qec \"" + cmd + "\" /dev/null < /dev/null");
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

class FirstHourCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LION_BINARY_DIR) /
           ("test-cli-firsthour-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void simulate(const std::string& scenario, int seconds, const std::string& format = "ros1") {
    const Result r = run(lion() + " simulate --scenario " + scenario + " --duration " + std::to_string(seconds) +
                         " --seed 4 --format " + format + " --out " + (dir_ / "sim").string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  /// `lion config --from-bag` into robot.yaml; its stderr into from-bag.log.
  void fromBag(const fs::path& bag) {
    const int status = std::system((lion() + " config --from-bag " + bag.string() + " > " + (dir_ / "robot.yaml").string() +
                                    " 2> " + (dir_ / "from-bag.log").string())
                                       .c_str());
    ASSERT_EQ(status, 0) << contents(dir_ / "from-bag.log");
  }
  /// The written config reproduces the simulation's truth (calibration.yaml): topics, T_B_L.
  void expectTruth() {
    const YAML::Node got = YAML::LoadFile((dir_ / "robot.yaml").string());
    const YAML::Node truth = YAML::LoadFile((dir_ / "sim/calibration.yaml").string());
    for (const char* s : {"imu", "lidar", "wheel"}) {
      EXPECT_EQ(got[s]["topic"].as<std::string>(), truth[s]["topic"].as<std::string>()) << s;
    }
    const auto t = list(got["extrinsics"]["T_B_L"]["translation"]), t0 = list(truth["extrinsics"]["T_B_L"]["translation"]);
    const auto q = list(got["extrinsics"]["T_B_L"]["rotation_xyzw"]);
    const auto q0 = list(truth["extrinsics"]["T_B_L"]["rotation_xyzw"]);
    ASSERT_EQ(t.size(), 3u);
    ASSERT_EQ(q.size(), 4u);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(t[i], t0[i], 1e-6) << "translation " << i;
    const double sign = q[0] * q0[0] + q[1] * q0[1] + q[2] * q0[2] + q[3] * q0[3] < 0 ? -1.0 : 1.0;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(sign * q[i], q0[i], 1e-6) << "rotation " << i;
    const double rate = got["imu"]["rate"].as<double>(), rate0 = truth["imu"]["rate"].as<double>();
    EXPECT_NEAR(rate, rate0, 0.01 * rate0);
    EXPECT_NEAR(got["lidar"]["rate"].as<double>(), truth["lidar"]["rate"].as<double>(), 0.2);
  }
  fs::path dir_;
};

TEST_F(FirstHourCli, ConfigFromSimulatedBagReproducesTheTruthAndRuns) {
  simulate("arch-coal-mine", 8);
  fromBag(dir_ / "sim/arch-coal-mine.bag");
  expectTruth();
  const std::string yaml = contents(dir_ / "robot.yaml");
  EXPECT_TRUE(has(yaml, "from /tf_static: IMU frame 'imu_link', lidar frame 'velodyne'")) << yaml;
  EXPECT_TRUE(has(yaml, "time_field: time  #")) << yaml;
  EXPECT_TRUE(has(yaml, "time field 'time', unit: seconds relative to stamp")) << yaml;
  // Every key line carries a comment (its description and unit).
  std::istringstream lines(yaml);
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#') continue;
    EXPECT_TRUE(has(line, "  # ")) << "a key without a comment: " << line;
  }
  EXPECT_TRUE(has(yaml, "accel_noise_density: 0.002  # accelerometer white noise [m/s^2/sqrt(Hz)]")) << yaml;
  const Result checked = run(lion() + " config --config " + (dir_ / "robot.yaml").string());
  EXPECT_EQ(checked.status, 0) << checked.out;
  const Result r = run(lion() + " run " + (dir_ / "sim/arch-coal-mine.bag").string() + " --config " +
                       (dir_ / "robot.yaml").string() + " --duration 5 --out " + (dir_ / "run").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r.out, "extrinsic T_B_L from config file")) << r.out;
  EXPECT_FALSE(has(r.out, "differ")) << r.out;
  EXPECT_GT(fs::file_size(dir_ / "run/odometry.tum"), 0u);
}

TEST_F(FirstHourCli, ConfigFromLivoxRosbag2Directory) {
  simulate("handheld-mid360", 4, "sqlite3");
  fromBag(dir_ / "sim/handheld-mid360");
  expectTruth();
  const std::string yaml = contents(dir_ / "robot.yaml");
  EXPECT_TRUE(has(yaml, "topic: /livox/lidar")) << yaml;
  EXPECT_TRUE(has(yaml, "time_field: offset_time")) << yaml;
  EXPECT_TRUE(has(yaml, "livox layout")) << yaml;
}

TEST_F(FirstHourCli, SeveralImuTopicsAreListedAndMissingOnesSaid) {
  const fs::path bag = dir_ / "two-imus.bag";
  {
    lion::BagWriter w(bag.string());
    for (int i = 0; i < 200; ++i) {
      lion::ImuSample s;
      s.t = 100.0 + 0.005 * i;
      s.acc_B = lion::Vec3(0, 0, 9.81);
      w.writeImu("/imu/main", s, "imu_link");
      if (i % 2 == 0) w.writeImu("/imu/aux", s, "aux_link");
      if (i % 20 == 0) {
        lion::LidarScan scan;
        scan.stamp = s.t;
        for (int k = 0; k < 100; ++k) {
          lion::LidarPoint p;
          p.p_L = Eigen::Vector3f(5.0f, 0.1f * static_cast<float>(k), 1.0f);
          p.dt = 0.001f * static_cast<float>(k);
          scan.points.push_back(p);
        }
        w.writeVelodyneCloud("/points", scan, "lidar");
      }
    }
    w.close();
  }
  fromBag(bag);
  const std::string yaml = contents(dir_ / "robot.yaml"), log = contents(dir_ / "from-bag.log");
  EXPECT_TRUE(has(yaml, "topic: /imu/main  #")) << yaml;  // the one with the most messages
  EXPECT_TRUE(has(yaml, "2 IMU topics")) << yaml;
  EXPECT_TRUE(has(yaml, "/imu/aux (sensor_msgs/Imu, 100 messages)")) << yaml;
  EXPECT_TRUE(has(log, "/imu/aux")) << log;
  EXPECT_TRUE(has(yaml, "topic: /points  #")) << yaml;
  EXPECT_TRUE(has(yaml, "no wheel odometry topic")) << yaml;
  EXPECT_TRUE(has(yaml, "T_B_L MUST be set")) << yaml;
  EXPECT_TRUE(has(yaml, "# T_B_L:")) << yaml;
  EXPECT_TRUE(has(log, "extrinsics.T_B_L must be set")) << log;
  EXPECT_NEAR(YAML::LoadFile((dir_ / "robot.yaml").string())["imu"]["rate"].as<double>(), 200.0, 1e-6);
  const Result checked = run(lion() + " config --config " + (dir_ / "robot.yaml").string());
  EXPECT_EQ(checked.status, 0) << checked.out;
}

TEST_F(FirstHourCli, ProgressLineOnlyOnATerminal) {
  if (!haveScript()) GTEST_SKIP() << "util-linux `script` is not installed: no pseudo-terminal to run under";
  simulate("arch-coal-mine", 30);
  const std::string bag = (dir_ / "sim/arch-coal-mine.bag").string();
  const std::string cmd = lion() + " run " + bag + " --config " + (dir_ / "sim/calibration.yaml").string() + " --out ";
  const Result tty = onTerminal(cmd + (dir_ / "tty").string());
  EXPECT_EQ(tty.status, 0) << tty.out;
  EXPECT_TRUE(has(tty.out, "\rrun: ")) << tty.out;
  EXPECT_TRUE(has(tty.out, " s of data (")) << tty.out;
  EXPECT_TRUE(has(tty.out, "x real time, ETA ")) << tty.out;
  EXPECT_TRUE(has(tty.out, "extrinsic T_B_L from config file")) << tty.out;  // an info log

  const Result quiet = onTerminal(cmd + (dir_ / "quiet").string() + " --quiet");
  EXPECT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_FALSE(has(quiet.out, "s of data (")) << quiet.out;
  EXPECT_FALSE(has(quiet.out, "extrinsic T_B_L from config file")) << quiet.out;
  EXPECT_TRUE(has(quiet.out, "final health")) << quiet.out;  // the summary stays

  const Result pipe = run(cmd + (dir_ / "pipe").string());
  EXPECT_EQ(pipe.status, 0) << pipe.out;
  EXPECT_FALSE(has(pipe.out, "s of data (")) << pipe.out;
  EXPECT_FALSE(has(pipe.out, "\r")) << pipe.out;

  const std::string sim = lion() + " simulate --scenario arch-coal-mine --duration 20 --out ";
  const Result sim_tty = onTerminal(sim + (dir_ / "sim-tty").string());
  EXPECT_EQ(sim_tty.status, 0) << sim_tty.out;
  EXPECT_TRUE(has(sim_tty.out, "\rsimulate: ")) << sim_tty.out;
  EXPECT_TRUE(has(sim_tty.out, " / 20.0 s of data (")) << sim_tty.out;
  const Result sim_pipe = run(sim + (dir_ / "sim-pipe").string());
  EXPECT_EQ(sim_pipe.status, 0) << sim_pipe.out;
  EXPECT_FALSE(has(sim_pipe.out, "s of data")) << sim_pipe.out;

  // lion calibrate draws the same line (whatever its verdict on this straight shaft).
  const std::string cal = lion() + " calibrate " + bag + " --config " + (dir_ / "sim/calibration.yaml").string() +
                          " --duration 8 --out ";
  const Result cal_tty = onTerminal(cal + (dir_ / "calib-tty.yaml").string());
  EXPECT_TRUE(has(cal_tty.out, "\rcalibrate: ")) << cal_tty.out;
  EXPECT_TRUE(has(cal_tty.out, " / 8.0 s of data (")) << cal_tty.out;
  const Result cal_pipe = run(cal + (dir_ / "calib-pipe.yaml").string());
  EXPECT_FALSE(has(cal_pipe.out, "s of data (")) << cal_pipe.out;
}

TEST_F(FirstHourCli, BareLionExits2AndHelpShowsDefaultsAndScenarios) {
  const Result bare = run(lion());
  EXPECT_EQ(bare.status, 2) << bare.out;
  EXPECT_TRUE(has(bare.out, "Subcommands:")) << bare.out;
  const Result sim = run(lion() + " simulate --help");
  EXPECT_EQ(sim.status, 0) << sim.out;
  for (const char* name : {"arch-coal-mine", "tunnel-a1", "handheld-mid360", "jpl-corridor"}) {
    EXPECT_TRUE(has(sim.out, name)) << name << "\n" << sim.out;
  }
  const Result help = run(lion() + " run --help");
  EXPECT_EQ(help.status, 0) << help.out;
  EXPECT_TRUE(has(help.out, "=lion")) << help.out;   // --method's default
  EXPECT_TRUE(has(help.out, "=0.2")) << help.out;    // --map-voxel's default
  EXPECT_TRUE(has(help.out, "--quiet")) << help.out;
}

}  // namespace
