// `lion simulate --format` and `lion run` / `lion info` on every format: one simulation as a
// ROS 1 bag, an MCAP and a sqlite3 rosbag2 directory gives byte-identical odometry; damaged
// ROS 2 recordings fail with an error naming the file, never a crash. Real processes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lion_cli.h"

namespace {

namespace fs = std::filesystem;
using Result = lion::test::CommandResult;

using lion::test::cli::run;
using lion::test::cli::lion;

std::string contents(const fs::path& p) { return lion::test::fileContents(p.string()); }

class FormatsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LION_BINARY_DIR) /
           ("test-cli-formats-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  /// 12 s of arch-coal-mine in `format` into dir_/<format>.
  void simulate(const std::string& format) {
    const Result r = run(lion() + " simulate --scenario arch-coal-mine --duration 12 --seed 2 --format " + format +
                         " --out " + (dir_ / format).string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  std::string recording(const std::string& format) const {
    return (dir_ / format / (format == "ros1" ? "arch-coal-mine.bag" : "arch-coal-mine")).string();
  }
  fs::path dir_;
};

TEST_F(FormatsCli, RunOnRos1McapAndSqlite3GivesByteIdenticalOdometry) {
  for (const char* f : {"ros1", "mcap", "sqlite3"}) simulate(f);
  ASSERT_TRUE(fs::exists(dir_ / "mcap/arch-coal-mine/metadata.yaml"));
  ASSERT_TRUE(fs::exists(dir_ / "mcap/arch-coal-mine/arch-coal-mine_0.mcap"));
  ASSERT_TRUE(fs::exists(dir_ / "sqlite3/arch-coal-mine/arch-coal-mine_0.db3"));
  std::string reference;
  for (const char* f : {"ros1", "mcap", "sqlite3"}) {
    const fs::path out = dir_ / (std::string("run-") + f);
    const Result r = run(lion() + " run " + recording(f) + " --config " + (dir_ / f / "calibration.yaml").string() +
                         " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    const std::string odo = contents(out / "odometry.tum");
    ASSERT_GT(odo.size(), 1000u) << f;
    if (reference.empty()) {
      reference = odo;
    } else {
      EXPECT_TRUE(odo == reference) << f << ": odometry.tum differs from the ROS 1 run";
    }
  }
  // The bare storage files read as well, and `lion info` names the format.
  const Result info = run(lion() + " info " + (dir_ / "mcap/arch-coal-mine/arch-coal-mine_0.mcap").string());
  ASSERT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("format:     MCAP"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("sensor_msgs/msg/PointCloud2"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("velodyne layout"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("from /tf_static, imu_link -> velodyne"), std::string::npos) << info.out;
}

TEST_F(FormatsCli, ATruncatedMcapRunsToTheCutThenFailsNamingIt) {
  simulate("mcap");
  const fs::path file = dir_ / "mcap/arch-coal-mine/arch-coal-mine_0.mcap";
  const fs::path cut = dir_ / "cut.mcap";
  fs::copy_file(file, cut);
  fs::resize_file(cut, fs::file_size(file) * 2 / 3);
  const Result info = run(lion() + " info " + cut.string());
  EXPECT_NE(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("cut.mcap"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("truncated"), std::string::npos) << info.out;
  const Result r = run(lion() + " run " + cut.string() + " --config " + (dir_ / "mcap/calibration.yaml").string() +
                       " --out " + (dir_ / "run-cut").string());
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_GT(r.status, 0) << "crashed: " << r.out;
  EXPECT_NE(r.out.find("cut.mcap"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the outputs cover the messages before the damage"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(dir_ / "run-cut/odometry.tum"), 1000u);
}

TEST_F(FormatsCli, DamagedRos2RecordingsAreClearErrors) {
  simulate("sqlite3");
  const fs::path bag = dir_ / "sqlite3/arch-coal-mine";
  // A .db3 cut in half: SQLite finds the damage.
  const fs::path cut = dir_ / "cut.db3";
  fs::copy_file(bag / "arch-coal-mine_0.db3", cut);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  // metadata.yaml naming a file that is not there.
  const fs::path gone = dir_ / "gone";
  fs::create_directories(gone);
  fs::copy_file(bag / "metadata.yaml", gone / "metadata.yaml");
  // An MCAP with one byte of a chunk flipped: its CRC (or the decompression) fails.
  simulate("mcap");
  const fs::path flipped = dir_ / "flipped.mcap";
  fs::copy_file(dir_ / "mcap/arch-coal-mine/arch-coal-mine_0.mcap", flipped);
  {
    std::fstream f(flipped, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(fs::file_size(flipped) / 3));
    char c = 0;
    f.read(&c, 1);
    f.seekp(static_cast<std::streamoff>(fs::file_size(flipped) / 3));
    c = static_cast<char>(c ^ 0x5a);
    f.write(&c, 1);
  }
  for (const fs::path& p : {cut, gone, flipped}) {
    SCOPED_TRACE(p.string());
    const Result info = run(lion() + " info " + p.string());
    EXPECT_NE(info.status, 0) << info.out;
    EXPECT_GT(info.status, 0) << "crashed: " << info.out;
    EXPECT_NE(info.out.find(p.filename().string()), std::string::npos) << info.out;
    const Result r = run(lion() + " run " + p.string() + " --out " + (dir_ / ("run-" + p.filename().string())).string());
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_GT(r.status, 0) << "crashed: " << r.out;
  }
}

}  // namespace
