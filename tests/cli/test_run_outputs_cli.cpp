// `lion run`'s outputs survive: SIGINT / SIGTERM finish the run (every file whole and ending
// at the same data time, the summary, exit 130 / 143), SIGKILL leaves complete lines, the
// output directory is locked while a run writes it and an earlier run's files are refused
// (or removed with --force, and only they); a write error names the file; durations must
// be finite. Real processes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "child_process.h"
#include "lion_cli.h"

namespace {

namespace fs = std::filesystem;
using lion::test::ChildProcess;
using lion::test::waitFor;
using Result = lion::test::CommandResult;
using std::chrono::seconds;

using lion::test::cli::run;
using lion::test::cli::lion;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The first field (the stamp) of the file's last line; nan without a data line.
double lastStamp(const fs::path& p) {
  std::istringstream in(contents(p));
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && line[0] != 't') last = line;
  }
  return last.empty() ? std::nan("") : std::strtod(last.c_str(), nullptr);
}

const std::vector<std::string> kLionFiles = {"odometry.tum", "keyframes.tum", "observability.csv",
                                             "extrinsics.csv", "states.csv", "health.csv"};

/// Each test simulates into its own directory: ctest runs the cases as parallel processes.
class RunOutputsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LION_BINARY_DIR) /
           ("test-cli-outputs-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  /// A bag of `seconds` of arch-coal-mine: 60 s take LION about 5 s to run.
  void simulate(int seconds) {
    const Result r = run(lion() + " simulate --scenario arch-coal-mine --duration " + std::to_string(seconds) +
                         " --seed 3 --out " + (dir_ / "sim").string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  std::string runCommand(const std::string& out, const std::string& extra = "") const {
    return lion() + " run " + (dir_ / "sim/arch-coal-mine.bag").string() + " --config " +
           (dir_ / "sim/calibration.yaml").string() + " --out " + (dir_ / out).string() + extra;
  }
  /// Starts `lion run` into `out` and waits until it has written its first block of
  /// odometry (it is well inside the bag then).
  void startAndWait(ChildProcess& child, const std::string& out) {
    ASSERT_TRUE(child.started());
    const fs::path odo = dir_ / out / "odometry.tum";
    ASSERT_TRUE(waitFor([&] { return fs::exists(odo) && fs::file_size(odo) > 0; }, seconds(60)))
        << contents(dir_ / (out + ".log"));
    ASSERT_TRUE(child.running()) << "the run ended before the signal: " << contents(dir_ / (out + ".log"));
  }
  fs::path dir_;
};

TEST_F(RunOutputsCli, SigintAndSigtermFinishTheRunWithTheSummary) {
  simulate(60);
  for (const auto& [sig, name, code] : {std::tuple{SIGINT, "SIGINT", 130}, std::tuple{SIGTERM, "SIGTERM", 143}}) {
    SCOPED_TRACE(name);
    const std::string out = std::string("run-") + name;
    ChildProcess child(runCommand(out), (dir_ / (out + ".log")).string());
    startAndWait(child, out);
    child.signal(sig);
    const int status = child.wait();
    const std::string log = contents(dir_ / (out + ".log"));
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status) << "\n" << log;
    EXPECT_EQ(WEXITSTATUS(status), code) << log;
    EXPECT_NE(log.find(std::string("  interrupted by ") + name + " at data time "), std::string::npos) << log;
    EXPECT_NE(log.find("  keyframes: "), std::string::npos) << log;  // the summary
    EXPECT_NE(log.find("  verdict: "), std::string::npos) << log;
    for (const std::string& f : kLionFiles) {
      const std::string text = contents(dir_ / out / f);
      ASSERT_FALSE(text.empty()) << f;
      EXPECT_EQ(text.back(), '\n') << f << " ends mid-line";
    }
    // Every file ends at the same data time: the keyframe files at one keyframe, the
    // IMU-rate odometry within a scan period (0.1 s) after it.
    const double kf = lastStamp(dir_ / out / "keyframes.tum");
    for (const char* f : {"observability.csv", "extrinsics.csv", "states.csv"}) EXPECT_EQ(lastStamp(dir_ / out / f), kf) << f;
    const double odo = lastStamp(dir_ / out / "odometry.tum");
    EXPECT_LE(std::abs(odo - kf), 0.1) << "odometry ends at " << odo << ", keyframes at " << kf;
    EXPECT_LE(std::abs(lastStamp(dir_ / out / "health.csv") - kf), 0.1);
    // It stopped early: the bag holds 60 s.
    const double first = lastStamp(dir_ / "sim/groundtruth.tum") - 60.0;
    EXPECT_LT(odo - first, 55.0);
    const std::string manifest = contents(dir_ / out / "run.txt");
    EXPECT_NE(manifest.find(std::string("status: interrupted by ") + name), std::string::npos) << manifest;
  }
}

TEST_F(RunOutputsCli, SecondSignalWhileFinishingEndsTheProcessAtOnce) {
  simulate(60);
  ChildProcess child(runCommand("twice"), (dir_ / "twice.log").string());
  startAndWait(child, "twice");
  // Two different signals back to back (two of one kind would merge into one pending
  // signal): the first makes the run finish, the second arrives while it does.
  child.signal(SIGINT);
  child.signal(SIGTERM);
  const int status = child.wait();
  const std::string log = contents(dir_ / "twice.log");
  ASSERT_TRUE(WIFSIGNALED(status)) << "exited " << WEXITSTATUS(status) << " after finishing\n" << log;
  EXPECT_TRUE(WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM) << WTERMSIG(status);
  EXPECT_EQ(log.find("  verdict: "), std::string::npos) << log;  // it did not finish
  for (const std::string& f : kLionFiles) {
    const std::string text = contents(dir_ / "twice" / f);
    if (!text.empty()) {
      EXPECT_EQ(text.back(), '\n') << f << " ends mid-line";
    }
  }
}

TEST_F(RunOutputsCli, SigkillLeavesOnlyCompleteLines) {
  simulate(60);
  ChildProcess child(runCommand("killed"), (dir_ / "killed.log").string());
  startAndWait(child, "killed");
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // more blocks of every file
  child.signal(SIGKILL);
  const int status = child.wait();
  ASSERT_TRUE(WIFSIGNALED(status));
  std::size_t written = 0;
  for (const std::string& f : kLionFiles) {
    const std::string text = contents(dir_ / "killed" / f);
    written += text.size();
    if (!text.empty()) {
      EXPECT_EQ(text.back(), '\n') << f << " ends mid-line";
    }
  }
  EXPECT_GT(written, 64u * 1024u);
  EXPECT_NE(contents(dir_ / "killed/run.txt").find("status: running"), std::string::npos);
}

TEST_F(RunOutputsCli, SecondRunIntoTheSameDirectoryFailsAtOnceAndTheFirstCompletes) {
  simulate(60);
  ChildProcess first(runCommand("shared"), (dir_ / "shared.log").string());
  startAndWait(first, "shared");
  const Result second = run(runCommand("shared", " --method wio --force"));
  EXPECT_EQ(second.status, 1) << second.out;
  EXPECT_NE(second.out.find("output directory '" + (dir_ / "shared").string() +
                            "' is in use by another lion run (pid " + std::to_string(first.pid()) + ")"),
            std::string::npos)
      << second.out;
  const int status = first.wait();
  const std::string log = contents(dir_ / "shared.log");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << log;
  EXPECT_NE(contents(dir_ / "shared/run.txt").find("status: complete"), std::string::npos);
  EXPECT_NE(contents(dir_ / "shared/odometry.tum").find("IMU rate, propagated"), std::string::npos)
      << "the second run (wio) touched the first one's odometry.tum";
}

TEST_F(RunOutputsCli, EarlierRunIsRefusedAndForceRemovesOnlyItsFiles) {
  simulate(6);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(runCommand("out", " --map " + (out / "map.pcd").string())).status, 0);
  for (const std::string& f : kLionFiles) ASSERT_TRUE(fs::exists(out / f)) << f;
  const std::string manifest = contents(out / "run.txt");
  EXPECT_NE(manifest.find("method: lion"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("files: odometry.tum keyframes.tum observability.csv extrinsics.csv states.csv health.csv map.pcd"),
            std::string::npos)
      << manifest;
  EXPECT_NE(manifest.find("status: complete"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("command: " + lion() + " run "), std::string::npos) << manifest;
  std::ofstream(out / "notes.txt") << "the user's own file\n";

  const Result refused = run(runCommand("out", " --method wio"));
  EXPECT_EQ(refused.status, 1) << refused.out;
  EXPECT_NE(refused.out.find("output directory '" + out.string() + "' already holds the files of a lion run (odometry.tum, "
                             "keyframes.tum, observability.csv, extrinsics.csv, states.csv, health.csv, run.txt, map.pcd): "
                             "pass --force to replace them, or choose another --out"),
            std::string::npos)
      << refused.out;
  EXPECT_NE(contents(out / "odometry.tum").find("propagated"), std::string::npos) << "the refused run wrote";

  const Result forced = run(runCommand("out", " --method wio --force"));
  ASSERT_EQ(forced.status, 0) << forced.out;
  for (const char* gone : {"keyframes.tum", "observability.csv", "extrinsics.csv", "states.csv", "health.csv", "map.pcd"})
    EXPECT_FALSE(fs::exists(out / gone)) << gone << " of the earlier run is still there";
  EXPECT_EQ(contents(out / "notes.txt"), "the user's own file\n");
  EXPECT_NE(contents(out / "odometry.tum").find("(IMU body B in W, IMU rate)"), std::string::npos);
  EXPECT_NE(contents(out / "run.txt").find("method: wio"), std::string::npos);
  // A directory holding only other files is taken as it is.
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine/notes.txt") << "x\n";
  EXPECT_EQ(run(runCommand("mine", " --method wio --duration 2")).status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "mine/notes.txt"));
}

TEST_F(RunOutputsCli, WriteErrorNamesTheFileAndTheReason) {
  simulate(10);
  // A file size limit of 100 KB (ulimit -f, 512-byte blocks) with SIGXFSZ ignored: write(2)
  // fails with EFBIG once odometry.tum reaches it, as it would with ENOSPC on a full disk.
  const Result r = run("sh -c \"trap '' XFSZ; ulimit -f 200; exec " + runCommand("limited") + "\"");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write '" + (dir_ / "limited/odometry.tum").string() + "': File too large"), std::string::npos)
      << r.out;
  EXPECT_NE(contents(dir_ / "limited/run.txt").find("status: failed"), std::string::npos);
}

TEST_F(RunOutputsCli, SigintEndsASimulationWithAWholeBag) {
  // 600 s would take the simulator about 25 s: it is stopped after its first megabytes.
  ChildProcess child(lion() + " simulate --scenario arch-coal-mine --duration 600 --seed 3 --out " + (dir_ / "sim").string(),
                     (dir_ / "sim.log").string());
  ASSERT_TRUE(child.started());
  const fs::path bag = dir_ / "sim/arch-coal-mine.bag";
  ASSERT_TRUE(waitFor([&] { return !child.running() || (fs::exists(bag) && fs::file_size(bag) > 20u << 20); }, seconds(60)));
  ASSERT_TRUE(child.running()) << "it ended before the signal: " << contents(dir_ / "sim.log");
  child.signal(SIGINT);
  const int status = child.wait();
  const std::string log = contents(dir_ / "sim.log");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 130) << log;
  EXPECT_NE(log.find("interrupted by SIGINT after "), std::string::npos) << log;
  // The bag was closed with its index: lion info (rosbag) opens it and finds the topics.
  const Result info = run(lion() + " info " + bag.string());
  ASSERT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("/velodyne_points"), std::string::npos) << info.out;
  const std::string gt = contents(dir_ / "sim/groundtruth.tum");
  ASSERT_FALSE(gt.empty());
  EXPECT_EQ(gt.back(), '\n');
  EXPECT_LT(lastStamp(dir_ / "sim/groundtruth.tum"), 100.0 + 550.0);  // it stopped well before the end
}

TEST(DurationCli, NegativeNanAndInfiniteDurationsAreRefused) {
  const fs::path out = fs::path(LION_BINARY_DIR) / "test-cli-durations";
  fs::remove_all(out);
  const std::string bag = (out / "fake.bag").string();
  fs::create_directories(out);
  std::ofstream(bag) << "not read: the option is checked first\n";
  for (const char* v : {"-5", "nan", "inf", "-inf", "1e999", "x"}) {
    SCOPED_TRACE(v);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {lion() + " simulate --scenario arch-coal-mine --out " + (out / "s").string() + " --duration " + v, "--duration"},
        {lion() + " run " + bag + " --out " + (out / "r").string() + " --duration " + v, "--duration"},
        {lion() + " bench pipeline --out " + (out / "b").string() + " --duration " + v, "--duration"},
        {lion() + " bench table1 --quick --out " + (out / "t").string() + " --quick-duration " + v, "--quick-duration"},
        {lion() + " eval --gt " + bag + " --est " + bag + " --max-dt " + v, "--max-dt"},
        {lion() + " run " + bag + " --out " + (out / "r").string() + " --map-voxel " + v, "--map-voxel"},
    };
    for (const auto& [cmd, option] : cases) {
      const Result r = run(cmd);
      EXPECT_NE(r.status, 0) << cmd << "\n" << r.out;
      EXPECT_NE(r.out.find(option + ": " + v + " is not a finite number"), std::string::npos) << cmd << "\n" << r.out;
      EXPECT_LT(r.out.size(), 400u) << "a short message, no 309-digit bound: " << r.out;
    }
  }
  EXPECT_FALSE(fs::exists(out / "s")) << "nothing was simulated";
  EXPECT_FALSE(fs::exists(out / "r"));
}

}  // namespace
