// One simulation written as a ROS 1 bag, an MCAP and a sqlite3 rosbag2 directory: the
// three recordings hand LION the same messages, field for field and in the same order.
#include <gtest/gtest.h>

#include <filesystem>

#include "lion/io/bag_reader.h"
#include "lion/io/recording.h"
#include "lion/io/static_tf.h"
#include "lion/sim/sim_output.h"
#include "test_meshes.h"

namespace lion::sim {
namespace {
namespace fs = std::filesystem;

SimOutputResult simulateRoom(const fs::path& dir, SimBagFormat format) {
  fs::remove_all(dir);
  Scenario s = test::roomScenario(3.0);
  SimulatorOptions o;
  o.seed = 5;
  Simulator sim(s, std::shared_ptr<const World>(World::fromMesh(test::boxRoom())), o);
  SimOutputNames names;
  names.format = format;
  return writeSimulation(sim, dir.string(), names);
}

std::vector<SensorMessage> readAll(const std::string& path) {
  BagReaderOptions o;  // the simulator's topics are the defaults
  BagReader r(path, o);
  std::vector<SensorMessage> out;
  SensorMessage m;
  while (r.next(m)) out.push_back(m);
  return out;
}

void expectSame(const SensorMessage& a, const SensorMessage& b, std::size_t i) {
  ASSERT_EQ(a.kind, b.kind) << "message " << i;
  ASSERT_EQ(a.t, b.t) << "message " << i;
  switch (a.kind) {
    case SensorMessage::Kind::kImu:
      ASSERT_EQ(a.imu.acc_B, b.imu.acc_B) << i;
      ASSERT_EQ(a.imu.omega_B, b.imu.omega_B) << i;
      break;
    case SensorMessage::Kind::kWheel:
      ASSERT_EQ(a.wheel.v_forward, b.wheel.v_forward) << i;
      ASSERT_EQ(a.wheel.yaw_rate, b.wheel.yaw_rate) << i;
      ASSERT_EQ(a.wheel.var_v_forward, b.wheel.var_v_forward) << i;
      ASSERT_EQ(a.wheel.var_yaw_rate, b.wheel.var_yaw_rate) << i;
      break;
    case SensorMessage::Kind::kLidar:
      ASSERT_EQ(a.lidar.stamp, b.lidar.stamp) << i;
      ASSERT_EQ(a.lidar.points.size(), b.lidar.points.size()) << i;
      for (std::size_t k = 0; k < a.lidar.points.size(); ++k) {
        ASSERT_EQ(a.lidar.points[k].p_L, b.lidar.points[k].p_L) << i << "/" << k;
        ASSERT_EQ(a.lidar.points[k].dt, b.lidar.points[k].dt) << i << "/" << k;
        ASSERT_EQ(a.lidar.points[k].intensity, b.lidar.points[k].intensity) << i << "/" << k;
        ASSERT_EQ(a.lidar.points[k].ring, b.lidar.points[k].ring) << i << "/" << k;
      }
      break;
  }
}

TEST(SimOutputFormats, Ros1McapAndSqlite3HoldTheSameMessages) {
  const fs::path root = fs::path(LION_BINARY_DIR) / "test-sim-out" / "formats";
  const SimOutputResult ros1 = simulateRoom(root / "ros1", SimBagFormat::kRos1);
  const SimOutputResult mcap = simulateRoom(root / "mcap", SimBagFormat::kMcap);
  const SimOutputResult sqlite = simulateRoom(root / "sqlite3", SimBagFormat::kSqlite3);
  EXPECT_EQ(detectRecordingFormat(ros1.bag_path), RecordingFormat::kRos1Bag);
  EXPECT_EQ(detectRecordingFormat(mcap.bag_path), RecordingFormat::kRosbag2Directory);
  EXPECT_EQ(detectRecordingFormat(sqlite.bag_path), RecordingFormat::kRosbag2Directory);
  const auto a = readAll(ros1.bag_path), b = readAll(mcap.bag_path), c = readAll(sqlite.bag_path);
  ASSERT_GT(a.size(), 500u);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    expectSame(a[i], b[i], i);
    expectSame(a[i], c[i], i);
  }
  // Every topic, ground truth and /tf_static included, is in each recording with the same count.
  const BagSummary sa = summarizeBag(ros1.bag_path), sb = summarizeBag(mcap.bag_path), sc = summarizeBag(sqlite.bag_path);
  ASSERT_EQ(sa.topics.size(), sb.topics.size());
  ASSERT_EQ(sa.topics.size(), sc.topics.size());
  for (std::size_t i = 0; i < sa.topics.size(); ++i) {
    EXPECT_EQ(sa.topics[i].topic, sb.topics[i].topic);
    EXPECT_EQ(sa.topics[i].count, sb.topics[i].count) << sa.topics[i].topic;
    EXPECT_EQ(sa.topics[i].count, sc.topics[i].count) << sa.topics[i].topic;
    EXPECT_EQ(canonicalTypeName(sb.topics[i].type), sa.topics[i].type);
    EXPECT_EQ(sb.topics[i].encoding, "cdr");
    EXPECT_EQ(sb.topics[i].count, sb.topics[i].indexed_count);  // metadata.yaml agrees
    EXPECT_EQ(sc.topics[i].count, sc.topics[i].indexed_count);
  }
}

/// A Mid-360 in the room, its IMU in g, recorded as Livox CustomMsg on /livox/lidar.
TEST(SimOutputFormats, LivoxCustomMsgReadsTheSameInRos1AndMcap) {
  const fs::path root = fs::path(LION_BINARY_DIR) / "test-sim-out" / "formats-livox";
  std::vector<std::vector<SensorMessage>> streams;
  for (SimBagFormat f : {SimBagFormat::kRos1, SimBagFormat::kMcap}) {
    Scenario s = test::roomScenario(1.5);
    s.lidar.model = "livox-mid360";
    s.lidar.rate_error_sigma = 0.0;
    s.lidar.min_range = 0.1;
    s.imu.output_unit = "g";
    SimulatorOptions o;
    o.seed = 3;
    Simulator sim(s, std::shared_ptr<const World>(World::fromMesh(test::boxRoom())), o);
    fs::remove_all(root / toString(f));
    const SimOutputNames names = defaultOutputNames(s, f);
    ASSERT_TRUE(names.livox_custom_msg);
    const SimOutputResult r = writeSimulation(sim, (root / toString(f)).string(), names);
    const BagSummary summary = summarizeBag(r.bag_path);
    bool found = false;
    for (const BagTopicSummary& t : summary.topics) {
      if (t.topic != "/livox/lidar") continue;
      found = true;
      EXPECT_EQ(canonicalTypeName(t.type), f == SimBagFormat::kRos1 ? "livox_ros_driver/CustomMsg"
                                                                    : "livox_ros_driver2/CustomMsg");
      EXPECT_EQ(t.layout.vendor, "livox");
      EXPECT_EQ(t.layout.time_field, "offset_time");
      EXPECT_GT(t.first_cloud_points, 15000u);
    }
    EXPECT_TRUE(found);
    BagReaderOptions opt;
    opt.imu_topic = "/livox/imu";
    opt.lidar_topic = "/livox/lidar";
    BagReader reader(r.bag_path, opt);
    std::vector<SensorMessage> msgs;
    SensorMessage m;
    while (reader.next(m)) msgs.push_back(m);
    ASSERT_GT(msgs.size(), 200u);
    std::size_t scans = 0;
    for (const SensorMessage& x : msgs) {
      if (x.kind == SensorMessage::Kind::kImu) {
        EXPECT_NEAR(x.imu.acc_B.norm(), 1.0, 0.3);  // in g
      }
      if (x.kind == SensorMessage::Kind::kLidar) {
        ++scans;
        EXPECT_EQ(x.lidar.time_source, PointTimeSource::kMeasured);
      }
    }
    EXPECT_GE(scans, 10u);
    streams.push_back(std::move(msgs));
  }
  ASSERT_EQ(streams[0].size(), streams[1].size());
  for (std::size_t i = 0; i < streams[0].size(); ++i) expectSame(streams[0][i], streams[1][i], i);
}

TEST(SimOutputFormats, TheExtrinsicComesFromTfStaticInEveryFormat) {
  const fs::path root = fs::path(LION_BINARY_DIR) / "test-sim-out" / "formats-tf";
  for (SimBagFormat f : {SimBagFormat::kRos1, SimBagFormat::kMcap, SimBagFormat::kSqlite3}) {
    SCOPED_TRACE(toString(f));
    Scenario s = test::roomScenario(1.0);
    SimulatorOptions o;
    o.seed = 2;
    Simulator sim(s, std::shared_ptr<const World>(World::fromMesh(test::boxRoom())), o);
    const Pose truth = sim.T_B_L();
    ASSERT_GT(truth.translation().norm(), 0.01);  // not the identity: the test tells them apart
    fs::remove_all(root / toString(f));
    SimOutputNames names;
    names.format = f;
    const SimOutputResult r = writeSimulation(sim, (root / toString(f)).string(), names);
    const StaticExtrinsic tf = readStaticExtrinsic(r.bag_path, "/imu/data", "/velodyne_points");
    ASSERT_TRUE(tf.found) << tf.why_not;
    EXPECT_EQ(tf.imu_frame, "imu_link");
    EXPECT_EQ(tf.lidar_frame, "velodyne");
    EXPECT_EQ(tf.chain, "imu_link -> velodyne");
    EXPECT_LT((tf.T_B_L.translation() - truth.translation()).norm(), 1e-9);
    EXPECT_LT((tf.T_B_L.linear() - truth.linear()).norm(), 1e-9);

    LionConfig config;  // T_B_L identity, from_tf on
    ExtrinsicChoice c = chooseExtrinsic(config, /*config_sets_T_B_L=*/false, tf);
    EXPECT_EQ(c.source, "/tf_static (imu_link -> velodyne)");
    EXPECT_LT((c.T_B_L.translation() - truth.translation()).norm(), 1e-9);
    EXPECT_TRUE(c.warning.empty());
    c = chooseExtrinsic(config, /*config_sets_T_B_L=*/true, tf);  // the config's identity wins, with a warning
    EXPECT_EQ(c.source, "config file");
    EXPECT_LT(c.T_B_L.translation().norm(), 1e-12);
    EXPECT_NE(c.warning.find("differs from the recording's /tf_static"), std::string::npos) << c.warning;
    config.extrinsics.from_tf = false;
    c = chooseExtrinsic(config, false, tf);
    EXPECT_EQ(c.source, "default (identity)");
    EXPECT_NE(c.warning.find("extrinsics.from_tf is off"), std::string::npos) << c.warning;
    config.extrinsics.T_B_L = PoseConfig::fromPose(truth);  // agreeing: no warning
    EXPECT_TRUE(chooseExtrinsic(config, true, tf).warning.empty());
  }
  const StaticExtrinsic none = readStaticExtrinsic((root / "ros1" / "room-test.bag").string(), "/nope", "/velodyne_points");
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.why_not.find("no IMU topic /nope"), std::string::npos) << none.why_not;
}

}  // namespace
}  // namespace lion::sim
