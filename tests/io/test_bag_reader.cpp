// BagReader: write/read round trip with exact values, time ordering (reorder buffer,
// duplicates, late messages), wheel covariance fallback, and undecodable clouds.
#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>

#include "io_test_util.h"
#include "lion/config/lion_config.h"
#include "lion/io/bag_reader.h"
#include "lion/io/bag_writer.h"

namespace lion {
namespace {

BagReaderOptions topics(const std::string& imu, const std::string& lidar, const std::string& wheel) {
  BagReaderOptions o;
  o.imu_topic = imu;
  o.lidar_topic = lidar;
  o.wheel_topic = wheel;
  return o;
}

std::vector<SensorMessage> readAll(const std::string& path, const BagReaderOptions& o, BagReadStats* stats = nullptr) {
  BagReader reader(path, o);
  std::vector<SensorMessage> out;
  SensorMessage m;
  while (reader.next(m)) out.push_back(m);
  if (stats) *stats = reader.stats();
  return out;
}

TEST(BagReader, RoundTripAllKindsExactValues) {
  const std::string path = test::tempPath("reader_roundtrip.bag");
  std::vector<ImuSample> imus;
  std::vector<LidarScan> scans;
  std::vector<WheelSample> wheels;
  {
    BagWriter w(path);
    for (int i = 0; i < 40; ++i) {
      ImuSample s{100.0 + 0.005 * i, Vec3(0.1 * i, -0.2, 9.81 + 1e-3 * i), Vec3(0.01, 0.02 * i, -0.03)};
      imus.push_back(s);
      w.writeImu("/imu/data", s, "imu");
    }
    for (int i = 0; i < 2; ++i) {
      scans.push_back(test::makeScan(100.0 + 0.1 * i, 50 + i));
      w.writeVelodyneCloud("/velodyne_points", scans.back(), "velodyne");
    }
    for (int i = 0; i < 4; ++i) {
      WheelSample s{100.0 + 0.05 * i + 0.0025, 0.5 * i, -0.1 * i, i == 0 ? 0.0 : 1e-4 * i, i == 0 ? 0.0 : 2e-4 * i};
      wheels.push_back(s);
      w.writeWheelOdometry("/wheel/odom", s, "odom", "base_link");
    }
  }
  BagReaderOptions o;
  o.cloud.min_range = 0.0;
  o.wheel_speed_noise = 0.3;
  o.wheel_yaw_rate_noise = 0.2;
  BagReader reader(path, o);
  std::size_t n_imu = 0, n_lidar = 0, n_wheel = 0;
  double last_t = -1.0;
  SensorMessage m;
  while (reader.next(m)) {
    EXPECT_GE(m.t, last_t);
    last_t = m.t;
    switch (m.kind) {
      case SensorMessage::Kind::kImu: {
        const ImuSample& e = imus.at(n_imu++);
        EXPECT_NEAR(m.imu.t, e.t, 1e-9);  // ROS time: integer nanoseconds
        EXPECT_EQ(m.imu.acc_B, e.acc_B);
        EXPECT_EQ(m.imu.omega_B, e.omega_B);
        break;
      }
      case SensorMessage::Kind::kLidar: {
        const LidarScan& e = scans.at(n_lidar++);
        EXPECT_NEAR(m.lidar.stamp, e.stamp, 1e-9);
        EXPECT_EQ(m.lidar.time_source, PointTimeSource::kMeasured);
        ASSERT_EQ(m.lidar.points.size(), e.points.size());
        for (std::size_t i = 0; i < e.points.size(); ++i) {
          EXPECT_EQ(m.lidar.points[i].p_L, e.points[i].p_L);
          EXPECT_EQ(m.lidar.points[i].dt, e.points[i].dt);
          EXPECT_EQ(m.lidar.points[i].intensity, e.points[i].intensity);
          EXPECT_EQ(m.lidar.points[i].ring, e.points[i].ring);
        }
        break;
      }
      case SensorMessage::Kind::kWheel: {
        const WheelSample& e = wheels.at(n_wheel);
        EXPECT_NEAR(m.wheel.t, e.t, 1e-9);
        EXPECT_EQ(m.wheel.v_forward, e.v_forward);
        EXPECT_EQ(m.wheel.yaw_rate, e.yaw_rate);
        // Zero covariance in the message: the configured noise is used.
        EXPECT_DOUBLE_EQ(m.wheel.var_v_forward, n_wheel == 0 ? 0.09 : e.var_v_forward);
        EXPECT_DOUBLE_EQ(m.wheel.var_yaw_rate, n_wheel == 0 ? 0.04 : e.var_yaw_rate);
        ++n_wheel;
        break;
      }
    }
  }
  EXPECT_EQ(n_imu, 40u);
  EXPECT_EQ(n_lidar, 2u);
  EXPECT_EQ(n_wheel, 4u);
  EXPECT_EQ(reader.stats().messages.at("/imu/data"), 40u);
  EXPECT_EQ(reader.stats().messages.at("/velodyne_points"), 2u);
  EXPECT_EQ(reader.stats().reordered, 0u);
  ASSERT_NE(reader.lidarLayout(), nullptr);
  EXPECT_EQ(reader.lidarLayout()->vendor, "velodyne");
}

/// Writes IMU messages with the given header stamps, recorded in the given order at
/// increasing record times (as a recorder receiving them late would).
void writeImuStamps(const std::string& path, const std::vector<double>& stamps) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    sensor_msgs::Imu msg;
    msg.header.stamp = ros::Time(stamps[i]);
    msg.angular_velocity.x = static_cast<double>(i);  // read order, to check which copy survives
    bag.write("/imu/data", ros::Time(50.0 + 0.01 * static_cast<double>(i)), msg);
  }
  bag.close();
}

TEST(BagReader, SortsOutOfOrderStampsAndDropsDuplicates) {
  const std::string path = test::tempPath("reader_order.bag");
  writeImuStamps(path, {1.00, 1.02, 1.01, 1.03, 1.03, 1.05, 1.04, 1.06, 1.02, 2.0});
  BagReadStats stats;
  const auto msgs = readAll(path, topics("/imu/data", "", ""), &stats);
  std::vector<double> t;
  for (const auto& m : msgs) t.push_back(m.t);
  // 1.02 (read 9th) is a duplicate of an emitted stamp; the second 1.03 a duplicate too.
  const std::vector<double> expected = {1.00, 1.01, 1.02, 1.03, 1.04, 1.05, 1.06, 2.0};
  ASSERT_EQ(t.size(), expected.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], expected[i], 1e-9);
  EXPECT_EQ(stats.reordered, 3u);  // 1.01, 1.04, 1.02 went back in time
  EXPECT_EQ(stats.dropped_duplicates, 2u);
  EXPECT_EQ(stats.dropped_late, 0u);
  EXPECT_EQ(msgs[3].imu.omega_B.x(), 3.0);  // the first 1.03 read is kept
  EXPECT_EQ(stats.messages.at("/imu/data"), 8u);
}

TEST(BagReader, MessageOlderThanTheWindowIsDroppedAsLate) {
  const std::string path = test::tempPath("reader_late.bag");
  writeImuStamps(path, {1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.15, 1.8});
  BagReaderOptions o = topics("/imu/data", "", "");
  o.reorder_window = 0.25;
  BagReadStats stats;
  const auto msgs = readAll(path, o, &stats);
  EXPECT_EQ(msgs.size(), 9u);
  EXPECT_EQ(stats.dropped_late, 1u);
  for (std::size_t i = 1; i < msgs.size(); ++i) EXPECT_GT(msgs[i].t, msgs[i - 1].t);
  o.reorder_window = 1.0;  // a wider window sorts it in
  const auto sorted = readAll(path, o, &stats);
  EXPECT_EQ(sorted.size(), 10u);
  EXPECT_EQ(stats.dropped_late, 0u);
  EXPECT_EQ(stats.reordered, 1u);
  EXPECT_NEAR(sorted[2].t, 1.15, 1e-9);
}

TEST(BagReader, ZeroStampFallsBackToRecordTime) {
  const std::string path = test::tempPath("reader_zero_stamp.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    sensor_msgs::Imu msg;  // stamp 0
    bag.write("/imu/data", ros::Time(42.5), msg);
  }
  const auto msgs = readAll(path, topics("/imu/data", "", ""));
  ASSERT_EQ(msgs.size(), 1u);
  EXPECT_DOUBLE_EQ(msgs[0].t, 42.5);
}

TEST(BagReader, OptionsFromConfig) {
  const LionConfig c = loadConfigString("lidar: {topic: /os/points, time_field: t, rate: 20.0, min_range: 1.0}\n"
                                        "wheel: {topic: /odom, speed_noise: 0.1}\n");
  const BagReaderOptions o = bagReaderOptionsFromConfig(c);
  EXPECT_EQ(o.lidar_topic, "/os/points");
  EXPECT_EQ(o.wheel_topic, "/odom");
  EXPECT_EQ(o.imu_topic, "/imu/data");
  EXPECT_EQ(o.cloud.time_field, "t");
  EXPECT_DOUBLE_EQ(o.cloud.sweep_period, 0.05);
  EXPECT_DOUBLE_EQ(o.cloud.min_range, 1.0);
  EXPECT_DOUBLE_EQ(o.wheel_speed_noise, 0.1);
}

}  // namespace
}  // namespace lion
