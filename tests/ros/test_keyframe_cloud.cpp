// lion_node's ~cloud (apps/lion_node/keyframe_cloud.h): ROS-free.
#include <gtest/gtest.h>

#include <algorithm>

#include "keyframe_cloud.h"
#include "lion/lidar/deskew.h"

namespace lion::node {
namespace {

LidarScan wallScan(double stamp) {
  // Points on the plane x = 5 (lidar frame), spread over a 0.1 s sweep.
  LidarScan s;
  s.stamp = stamp;
  for (int i = 0; i < 200; ++i) {
    LidarPoint p;
    p.p_L = Eigen::Vector3f(5.0f, -2.0f + 0.02f * static_cast<float>(i), 0.0f);
    p.dt = 0.1f * static_cast<float>(i) / 199.0f;
    s.points.push_back(p);
  }
  return s;
}

KeyframeOutput keyframe(double t, const Vec3& p) {
  KeyframeOutput k;
  k.t = t;
  k.T_W_B = Pose::Identity();
  k.T_W_B.translation() = p;
  return k;
}

TEST(ros_node, KeyframeCloudIsTheScanOfThatKeyframeInW) {
  KeyframeCloudOptions o;
  o.voxel_size = 0.1;
  KeyframeCloud c(o);
  const LidarScan s0 = wallScan(0.0), s1 = wallScan(0.1);
  c.addScan(s0);
  c.addScan(s1);
  const auto first = c.onKeyframe(keyframe(scanEndTime(s0), Vec3::Zero()));
  ASSERT_TRUE(first.has_value());
  EXPECT_FALSE(first->empty());
  for (const auto& p : *first) EXPECT_NEAR(p.x(), 5.0, 1e-4);  // no motion: as measured
  // Over the second sweep the lidar moves 1 m along +x (keyframes at x = 0, then 1) and
  // keeps measuring x = 5 in its own frame: point i, measured at fraction a_i of the
  // sweep, is at x = 5 + a_i in W. Without deskew all would land at 6 (the end pose).
  const auto second = c.onKeyframe(keyframe(scanEndTime(s1), Vec3(1.0, 0.0, 0.0)));
  ASSERT_TRUE(second.has_value());
  double min_x = 1e9, max_x = -1e9;
  for (const auto& p : *second) {
    min_x = std::min(min_x, static_cast<double>(p.x()));
    max_x = std::max(max_x, static_cast<double>(p.x()));
  }
  EXPECT_NEAR(max_x, 6.0, 0.06);
  EXPECT_NEAR(min_x, 5.0, 0.06);
}

TEST(ros_node, KeyframeCloudWithoutItsScanIsEmpty) {
  KeyframeCloud c{KeyframeCloudOptions{}};
  EXPECT_FALSE(c.onKeyframe(keyframe(1.0, Vec3::Zero())).has_value());
  c.addScan(wallScan(2.0));
  EXPECT_FALSE(c.onKeyframe(keyframe(1.5, Vec3::Zero())).has_value());  // older keyframe: scan kept
  EXPECT_TRUE(c.onKeyframe(keyframe(scanEndTime(wallScan(2.0)), Vec3::Zero())).has_value());
}

}  // namespace
}  // namespace lion::node
