// BagWriter: every message kind written, read back with rosbag's own View (exact values),
// and the file accepted by the stock `rosbag info`.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "io_test_util.h"
#include "lion/io/bag_reader.h"
#include "lion/io/bag_writer.h"

namespace lion {
namespace {

TEST(BagWriter, WritesEveryKindWithExactValues) {
  const std::string path = test::tempPath("writer_kinds.bag");
  const Pose T_W_B = makePose(expSO3(Vec3(0.1, -0.2, 0.3)), Vec3(1.5, -2.25, 0.125));
  const Pose T_B_L = makePose(expSO3(Vec3(0.0, 0.0, 1.0)), Vec3(0.2, 0.0, 0.4));
  LidarScan scan = test::makeScan(10.05, 7);
  {
    BagWriter w(path);
    w.writeStaticTransform(10.0, T_B_L, "base_link", "velodyne");
    w.writeImu("/imu", ImuSample{10.0, Vec3(0.1, 0.2, 9.8), Vec3(-0.01, 0.02, 0.03)}, "imu_link");
    w.writeVelodyneCloud("/points", scan, "velodyne");
    w.writeWheelOdometry("/wheel", WheelSample{10.1, 1.25, -0.5, 0.0004, 0.0009}, "odom", "base_link");
    OdometryOutput odom;
    odom.t = 10.2;
    odom.T_W_B = T_W_B;
    odom.v_W = Vec3(1.0, 2.0, 3.0);
    odom.omega_B = Vec3(0.1, 0.2, 0.3);
    for (int i = 0; i < 6; ++i) odom.covariance(i, i) = i + 1.0;  // phi: 1 2 3, rho: 4 5 6
    w.writeOdometry("/odom", odom, "world", "imu_link");
    w.writePose("/pose", 10.3, T_W_B, "world");
    w.close();
  }
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  int seen = 0;
  for (const rosbag::MessageInstance& m : view) {
    ++seen;
    if (m.getTopic() == "/imu") {
      auto msg = m.instantiate<sensor_msgs::Imu>();
      ASSERT_TRUE(msg);
      EXPECT_EQ(msg->header.stamp, ros::Time(10.0));
      EXPECT_EQ(msg->header.frame_id, "imu_link");
      EXPECT_EQ(msg->linear_acceleration.z, 9.8);
      EXPECT_EQ(msg->angular_velocity.y, 0.02);
      EXPECT_EQ(msg->orientation_covariance[0], -1.0);
    } else if (m.getTopic() == "/points") {
      auto msg = m.instantiate<sensor_msgs::PointCloud2>();
      ASSERT_TRUE(msg);
      EXPECT_EQ(msg->header.stamp, ros::Time(10.05));
      EXPECT_EQ(msg->width, 7u);
      EXPECT_EQ(msg->point_step, 22u);
      ASSERT_EQ(msg->fields.size(), 6u);
      EXPECT_EQ(msg->fields[4].name, "ring");
      EXPECT_EQ(msg->fields[4].datatype, sensor_msgs::PointField::UINT16);
      EXPECT_EQ(msg->fields[5].name, "time");
      EXPECT_EQ(msg->fields[5].offset, 18u);
      float x3 = 0.0f, t3 = 0.0f;
      std::uint16_t ring3 = 0;
      std::memcpy(&x3, &msg->data[3 * 22 + 0], 4);
      std::memcpy(&ring3, &msg->data[3 * 22 + 16], 2);
      std::memcpy(&t3, &msg->data[3 * 22 + 18], 4);
      EXPECT_EQ(x3, scan.points[3].p_L.x());
      EXPECT_EQ(ring3, scan.points[3].ring);
      EXPECT_EQ(t3, scan.points[3].dt);
    } else if (m.getTopic() == "/wheel") {
      auto msg = m.instantiate<nav_msgs::Odometry>();
      ASSERT_TRUE(msg);
      EXPECT_EQ(msg->twist.twist.linear.x, 1.25);
      EXPECT_EQ(msg->twist.twist.angular.z, -0.5);
      EXPECT_EQ(msg->twist.covariance[0], 0.0004);
      EXPECT_EQ(msg->twist.covariance[35], 0.0009);
      EXPECT_EQ(msg->child_frame_id, "base_link");
    } else if (m.getTopic() == "/odom") {
      auto msg = m.instantiate<nav_msgs::Odometry>();
      ASSERT_TRUE(msg);
      EXPECT_EQ(msg->pose.pose.position.x, 1.5);
      EXPECT_EQ(msg->pose.pose.position.y, -2.25);
      const Quat q(T_W_B.linear());
      EXPECT_NEAR(msg->pose.pose.orientation.z, q.z(), 1e-15);
      EXPECT_EQ(msg->pose.covariance[0], 4.0);   // x variance (rho_x)
      EXPECT_EQ(msg->pose.covariance[35], 3.0);  // yaw variance (phi_z)
      const Vec3 v_B = T_W_B.linear().transpose() * Vec3(1.0, 2.0, 3.0);
      EXPECT_NEAR(msg->twist.twist.linear.x, v_B.x(), 1e-15);
      EXPECT_EQ(msg->twist.twist.angular.z, 0.3);
    } else if (m.getTopic() == "/pose") {
      auto msg = m.instantiate<geometry_msgs::PoseStamped>();
      ASSERT_TRUE(msg);
      EXPECT_EQ(msg->header.frame_id, "world");
      EXPECT_EQ(msg->pose.position.z, 0.125);
    } else if (m.getTopic() == "/tf_static") {
      auto msg = m.instantiate<tf2_msgs::TFMessage>();
      ASSERT_TRUE(msg);
      ASSERT_EQ(msg->transforms.size(), 1u);
      EXPECT_EQ(msg->transforms[0].header.frame_id, "base_link");
      EXPECT_EQ(msg->transforms[0].child_frame_id, "velodyne");
      EXPECT_EQ(msg->transforms[0].transform.translation.z, 0.4);
      EXPECT_NEAR(msg->transforms[0].transform.rotation.z, std::sin(0.5), 1e-15);
      EXPECT_EQ(m.getConnectionHeader()->at("latching"), "1");
    } else {
      ADD_FAILURE() << "unexpected topic " << m.getTopic();
    }
  }
  EXPECT_EQ(seen, 6);
}

TEST(BagWriter, StockRosbagInfoReadsIt) {
  const std::string path = test::tempPath("writer_info.bag");
  {
    BagWriter w(path);
    for (int i = 0; i < 50; ++i) w.writeImu("/imu/data", ImuSample{1.0 + 0.005 * i, Vec3::Zero(), Vec3::Zero()}, "imu");
    for (int i = 0; i < 5; ++i) w.writeVelodyneCloud("/velodyne_points", test::makeScan(1.0 + 0.1 * i, 3), "velodyne");
    w.writeStaticTransform(1.0, Pose::Identity(), "base_link", "velodyne");
  }
  const test::RosbagInfo info = test::rosbagInfo(path);
  ASSERT_TRUE(info.ok) << info.raw;
  EXPECT_EQ(info.topics.at("/imu/data").count, 50u);
  EXPECT_EQ(info.topics.at("/imu/data").type, "sensor_msgs/Imu");
  EXPECT_NEAR(info.topics.at("/imu/data").frequency, 200.0, 0.01);
  EXPECT_EQ(info.topics.at("/velodyne_points").count, 5u);
  EXPECT_EQ(info.topics.at("/velodyne_points").type, "sensor_msgs/PointCloud2");
  EXPECT_EQ(info.topics.at("/tf_static").type, "tf2_msgs/TFMessage");
}

TEST(BagWriter, RejectsBadPathAndNegativeTime) {
  EXPECT_THROW(BagWriter("/nonexistent-dir/x.bag"), BagError);
  BagWriter w(test::tempPath("writer_negative.bag"));
  EXPECT_THROW(w.writeImu("/imu", ImuSample{-1.0, Vec3::Zero(), Vec3::Zero()}, "imu"), BagError);
  w.writeImu("/imu", ImuSample{0.0, Vec3::Zero(), Vec3::Zero()}, "imu");  // stamp 0 is fine
  w.close();
  EXPECT_THROW(w.writeImu("/imu", ImuSample{1.0, Vec3::Zero(), Vec3::Zero()}, "imu"), BagError);
}

}  // namespace
}  // namespace lion
