// The CLI end to end: `lion run --method wio|hero` on a simulated bag, `lion bench
// pipeline` and `lion bench table1 --quick` (real processes, real files).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lion_cli.h"
#include "lion/eval/evaluate.h"
#include "lion/io/point_cloud_file.h"
#include "lion/io/tum.h"

namespace {

namespace fs = std::filesystem;

using Result = lion::test::CommandResult;

using lion::test::cli::lion;
using lion::test::cli::run;

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  std::string l;
  while (std::getline(in, l)) v.push_back(l);
  return v;
}

/// Each test simulates into its own directory: ctest runs the cases as parallel processes.
class RunMethodsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LION_BINARY_DIR) /
           ("test-cli-run-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    const Result r = run(lion() + " simulate --scenario arch-coal-mine --duration 14 --seed 3 --out " +
                         (dir_ / "sim").string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  fs::path bag() const { return dir_ / "sim" / "arch-coal-mine.bag"; }
  fs::path dir_;
};

TEST_F(RunMethodsCli, WioWritesItsOdometry) {
  const Result r = run(lion() + " run " + bag().string() + " --config " + (dir_ / "sim/calibration.yaml").string() +
                       " --method wio --out " + (dir_ / "wio").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("lion run (wio)"), std::string::npos) << r.out;
  const lion::Trajectory est = lion::readTum((dir_ / "wio/odometry.tum").string());
  const lion::Trajectory gt = lion::readTum((dir_ / "sim/groundtruth.tum").string());
  EXPECT_GT(est.size(), 2000u);  // IMU rate
  EXPECT_FALSE(fs::exists(dir_ / "wio/keyframes.tum")) << "WIO has no keyframes";
  const lion::EvalResult e = lion::evaluate(gt, est, lion::EvalConfig{});
  EXPECT_LT(e.paper.final_position_error, 1.0);
}

TEST_F(RunMethodsCli, HeroWritesSupervisedOdometryAndSwitches) {
  const Result r = run(lion() + " run " + bag().string() + " --config " + (dir_ / "sim/calibration.yaml").string() +
                       " --method hero --out " + (dir_ / "hero").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto sw = lines(dir_ / "hero/switches.csv");
  ASSERT_GE(sw.size(), 2u);
  EXPECT_EQ(sw[0], "t,from,to,reason,t_since_start");
  EXPECT_NE(sw[1].find(",none,lion,start,"), std::string::npos) << sw[1];
  // t_since_start is the bag stamp less the recording's first stamp (the bag starts at 100 s).
  const double t = std::strtod(sw[1].c_str(), nullptr);
  const double since = std::strtod(sw[1].substr(sw[1].rfind(',') + 1).c_str(), nullptr);
  EXPECT_GE(since, 0.0) << sw[1];
  EXPECT_NEAR(t - since, 100.0, 0.01) << sw[1];
  for (const char* f : {"odometry.tum", "keyframes.tum", "observability.csv", "extrinsics.csv", "health.csv"})
    EXPECT_TRUE(fs::exists(dir_ / "hero" / f)) << f;
  const lion::Trajectory est = lion::readTum((dir_ / "hero/odometry.tum").string());
  const lion::Trajectory gt = lion::readTum((dir_ / "sim/groundtruth.tum").string());
  const lion::EvalResult e = lion::evaluate(gt, est, lion::EvalConfig{});
  EXPECT_LT(e.paper.final_position_error, 1.0);
}

TEST_F(RunMethodsCli, MissingImuTopicStopsAtOnceNamingIt) {
  // A config whose IMU topic is not in the bag: LION cannot run, and says why before
  // reading anything (no stream of "IMU latest t=-1e300" lines).
  const fs::path cfg = dir_ / "no_imu.yaml";
  std::ofstream(cfg) << "imu:\n  topic: /imu/missing\n";
  const Result r = run(lion() + " run " + bag().string() + " --config " + cfg.string() + " --out " +
                       (dir_ / "lion").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no IMU topic '/imu/missing' (imu.topic)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("e+"), std::string::npos) << "no sentinel value: " << r.out;
  // Scan-to-scan runs without one, and its summary ends with the verdict.
  const Result s = run(lion() + " run " + bag().string() + " --config " + cfg.string() +
                       " --method scan-to-scan --out " + (dir_ / "s2s").string());
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_NE(s.out.find("verdict: OK"), std::string::npos) << s.out;
}

TEST_F(RunMethodsCli, LidarLostIsAnErrorVerdict) {
  // The bag's lidar topic exists, but the scans are cropped away (max_range below every
  // return): IMU dead reckoning the whole run, which the verdict must call an ERROR.
  const fs::path cfg = dir_ / "blind.yaml";
  std::ofstream(cfg) << "lidar:\n  min_range: 0.01\n  max_range: 0.02\n";
  const Result r = run(lion() + " run " + bag().string() + " --config " + cfg.string() + " --out " +
                       (dir_ / "blind").string());
  EXPECT_NE(r.out.find("verdict: ERROR"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("without a lidar factor"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("final health: ERROR"), std::string::npos) << r.out;
}

TEST_F(RunMethodsCli, UnknownMethodIsAnError) {
  const Result r = run(lion() + " run " + bag().string() + " --method gps --out " + (dir_ / "x").string());
  EXPECT_NE(r.status, 0);
}

TEST(BenchCli, PipelineReportsPerScanCost) {
  const fs::path out = fs::path(LION_BINARY_DIR) / "test-cli-bench-pipeline";
  fs::remove_all(out);
  const Result r = run(lion() + " bench pipeline --scenario arch-coal-mine --duration 8 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("per scan, whole pipeline"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("per IMU-rate output: median"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "stats.yaml"));
}

TEST(BenchCli, Table1QuickRunsEveryMethodOnEveryRun) {
  const fs::path out = fs::path(LION_BINARY_DIR) / "test-cli-bench-table1";
  fs::remove_all(out);
  const Result r = run(lion() + " bench table1 --quick --quick-duration 20 --jobs 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto csv = lines(out / "table1.csv");
  ASSERT_EQ(csv.size(), 1u + 4u * 3u) << r.out;  // header + 4 runs x 3 methods
  for (const char* run_name : {"tunnel-a1", "tunnel-a2", "tunnel-b1", "tunnel-b2"}) {
    EXPECT_TRUE(fs::exists(out / run_name / "groundtruth.tum")) << run_name;
    for (const char* m : {"wio", "scan-to-scan", "lion"})
      EXPECT_TRUE(fs::exists(out / run_name / m / "odometry.tum")) << run_name << " " << m;
  }
  EXPECT_TRUE(fs::exists(out / "table1.md"));
  EXPECT_NE(r.out.find("Scan-To-Scan"), std::string::npos);
  EXPECT_NE(r.out.find("ordering"), std::string::npos);
  // Every cell was evaluated (no "failed").
  EXPECT_EQ(r.out.find("FAILED"), std::string::npos) << r.out;
}

TEST(BenchCli, AblationRunsIdealEachSourceAndField) {
  const fs::path out = fs::path(LION_BINARY_DIR) / "test-cli-bench-ablation";
  fs::remove_all(out);
  const Result r = run(lion() + " bench ablation --duration 8 --jobs 2 --methods wio --sources imu-clock wheel-stuck --out " +
                       out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto csv = lines(out / "ablation.csv");
  ASSERT_EQ(csv.size(), 1u + 4u) << r.out;  // header + ideal, two sources, field
  for (const char* row : {"ideal", "imu-clock", "wheel-stuck", "field"}) {
    EXPECT_TRUE(fs::exists(out / row / "groundtruth.tum")) << row;
    EXPECT_TRUE(fs::exists(out / row / "wio" / "odometry.tum")) << row;
  }
  EXPECT_NE(r.out.find("| imu-clock | `imu.clock_offset"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("FAILED"), std::string::npos) << r.out;
  // An unknown source is a clear error.
  const Result bad = run(lion() + " bench ablation --duration 2 --sources no-such-source --out " + (out / "bad").string());
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("no field error source named 'no-such-source'"), std::string::npos) << bad.out;
}

}  // namespace

namespace {

TEST_F(RunMethodsCli, ScanToMapWritesItsMapAndBothKappas) {
  const fs::path cfg = dir_ / "sim/calibration.yaml";  // frontend.registration: scan-to-map, the default
  const fs::path map = dir_ / "map.pcd";
  const Result r = run(lion() + " run " + bag().string() + " --config " + cfg.string() + " --out " +
                       (dir_ / "s2m").string() + " --map " + map.string() + " --map-voxel 0.5");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("local map:"), std::string::npos) << r.out;
  const lion::LidarScan cloud = lion::readPointCloudFile(map.string());
  EXPECT_GT(cloud.points.size(), 1000u);
  // The shaft runs along x from the start: every map point lies within its 5.5 m x 2.6 m
  // section (the robot's frame starts about 0.5 m above the floor), with a margin.
  for (const lion::LidarPoint& p : cloud.points) {
    ASSERT_LT(std::abs(p.p_L.y()), 3.5);
    ASSERT_GT(p.p_L.z(), -1.5);
    ASSERT_LT(p.p_L.z(), 3.0);
  }
  const auto obs = lines(dir_ / "s2m/observability.csv");
  ASSERT_GT(obs.size(), 50u);
  EXPECT_NE(obs[0].find(",kappa_scan,kappa_map"), std::string::npos) << obs[0];
  EXPECT_EQ(obs[obs.size() / 2].find("nan"), std::string::npos) << obs[obs.size() / 2];  // both kappas filled
}

TEST_F(RunMethodsCli, MapNeedsAMethodWithKeyframes) {
  const Result r = run(lion() + " run " + bag().string() + " --method wio --out " + (dir_ / "w").string() + " --map " +
                       (dir_ / "m.pcd").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--map needs"), std::string::npos) << r.out;
}

}  // namespace

namespace {

/// The end of lion eval's "final position error" line [m] (NaN when absent).
double finalError(const std::string& eval_out) {
  const auto p = eval_out.find("final position error");
  if (p == std::string::npos) return std::nan("");
  std::istringstream in(eval_out.substr(p + std::string("final position error").size()));
  double v = std::nan("");
  in >> v;
  return v;
}

TEST(CompensatedCloudsCli, UsedAsTheyAreByDefault) {
  // Clouds that the recording already motion-compensated (KITTI-style: no time field):
  // `lion info` says they are used as they are and names the key; the default run beats
  // one that derives times from the azimuth and deskews them a second time.
  const fs::path dir = fs::path(LION_BINARY_DIR) / "test-cli-compensated";
  fs::remove_all(dir);
  const Result sim = run(lion() + " simulate --scenario road-compensated --duration 50 --out " + (dir / "sim").string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  const std::string bag = (dir / "sim/road-compensated.bag").string();
  const Result info = run(lion() + " info " + bag);
  ASSERT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("no per-point time: the cloud is used as it is"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("lidar.derive_time_from_azimuth: true"), std::string::npos) << info.out;
  // Only the extrinsic set, as a user would (the simulator's calibration.yaml names it).
  const auto cal = lines(dir / "sim/calibration.yaml");
  std::string tbl;
  for (std::size_t i = 0; i + 2 < cal.size(); ++i) {
    if (cal[i].find("T_B_L:") != std::string::npos && cal[i].find("  T_B_L") == 0) {
      tbl = "extrinsics:\n" + cal[i].substr(0, cal[i].find('#')) + "\n" + cal[i + 1].substr(0, cal[i + 1].find('#')) +
            "\n" + cal[i + 2].substr(0, cal[i + 2].find('#')) + "\n";
      break;
    }
  }
  ASSERT_FALSE(tbl.empty());
  std::ofstream(dir / "default.yaml") << tbl;
  std::ofstream(dir / "derive.yaml") << tbl << "lidar:\n  derive_time_from_azimuth: true\n";
  double err[2];
  int k = 0;
  for (const char* c : {"default", "derive"}) {
    const Result r = run(lion() + " run " + bag + " --config " + (dir / (std::string(c) + ".yaml")).string() +
                         " --out " + (dir / c).string());
    ASSERT_EQ(r.status, 0) << r.out;
    const Result e = run(lion() + " eval --gt " + (dir / "sim/groundtruth.tum").string() + " --est " +
                         (dir / c / "odometry.tum").string());
    err[k++] = finalError(e.out);
  }
  std::printf("50 s of compensated road clouds (0.7 km), LION: final error %.3f m as they are, %.3f m deskewed again\n",
              err[0], err[1]);
  EXPECT_LT(err[0], 1.0);
  EXPECT_LT(err[0], 0.5 * err[1]);
}

}  // namespace
