// Livox CustomMsg: ROS 1 serialization (hand-assembled bytes, truncations) and the cloud
// it becomes for the PointCloud2 decoder.
#include <gtest/gtest.h>

#include <cmath>

#include "cdr_test_util.h"
#include "lion/io/pointcloud2.h"
#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

using namespace cdr_test;

/// One-point CustomMsg in ROS 1 form: no alignment, strings without NUL.
Bytes handBuiltRos1() {
  Bytes b;
  putU32(b, 42);          // header.seq
  putU32(b, 1600000000);  // header.stamp.sec
  putU32(b, 500);         // header.stamp.nsec
  putU32(b, 5);           // frame_id length, no NUL
  putText(b, "livox");
  putInt(b, 1600000000000000500ull, 8);  // timebase, unaligned at 21
  putU32(b, 1);                          // point_num
  b.push_back(2);                        // lidar_id
  b.insert(b.end(), {0xa, 0xb, 0xc});    // rsvd[3], no count
  putU32(b, 1);                          // points count
  putU32(b, 123456);                     // offset_time
  putF32(b, 1.0f);
  putF32(b, -2.0f);
  putF32(b, 0.5f);
  b.insert(b.end(), {200, 1, 3});  // reflectivity tag line
  return b;
}

TEST(LivoxRos1, HandBuiltMessageDecodesAndEncodesToTheSameBytes) {
  const Bytes b = handBuiltRos1();
  ASSERT_EQ(b.size(), 4u * 4 + 5 + 8 + 4 + 1 + 3 + 4 + 19);
  const LivoxCustomMsg m = decodeLivoxCustomMsgRos1(b);
  EXPECT_EQ(m.header.sec, 1600000000);
  EXPECT_EQ(m.header.nanosec, 500u);
  EXPECT_EQ(m.header.frame_id, "livox");
  EXPECT_EQ(m.timebase, 1600000000000000500ull);
  EXPECT_EQ(m.point_num, 1u);
  EXPECT_EQ(m.lidar_id, 2);
  EXPECT_EQ(m.rsvd, (std::array<std::uint8_t, 3>{0xa, 0xb, 0xc}));
  ASSERT_EQ(m.points.size(), 1u);
  EXPECT_EQ(m.points[0].offset_time, 123456u);
  EXPECT_EQ(m.points[0].x, 1.0f);
  EXPECT_EQ(m.points[0].y, -2.0f);
  EXPECT_EQ(m.points[0].z, 0.5f);
  EXPECT_EQ(m.points[0].reflectivity, 200);
  EXPECT_EQ(m.points[0].tag, 1);
  EXPECT_EQ(m.points[0].line, 3);
  EXPECT_EQ(encodeLivoxCustomMsgRos1(m, 42), b);
}

TEST(LivoxRos1, EveryTruncationTrailingBytesAndAbsurdCountsThrow) {
  const Bytes b = encodeLivoxCustomMsgRos1(sampleLivox(7), 3);
  EXPECT_EQ(decodeLivoxCustomMsgRos1(b).points.size(), 7u);
  for (std::size_t len = 0; len < b.size(); ++len) {
    const Bytes prefix(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(len));
    EXPECT_THROW(decodeLivoxCustomMsgRos1(prefix), CdrError) << len;
  }
  Bytes longer = b;
  longer.push_back(0);
  EXPECT_THROW(decodeLivoxCustomMsgRos1(longer), CdrError);
  Bytes absurd = handBuiltRos1();
  const std::size_t count_at = 4 * 4 + 5 + 8 + 4 + 1 + 3;
  for (int i = 0; i < 4; ++i) absurd[count_at + i] = 0xff;
  try {
    decodeLivoxCustomMsgRos1(absurd);
    ADD_FAILURE();
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("4294967295"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("malformed livox_ros_driver/CustomMsg", 0), 0u) << e.what();
  }
}

TEST(LivoxCloud, DetectLayoutPicksOffsetTimeAsNanosecondsAndDecodesThePoints) {
  const LivoxCustomMsg m = sampleLivox(40);
  const RawPointCloud c = rawCloudFromLivox(m);
  EXPECT_DOUBLE_EQ(c.stamp, 1e-9 * static_cast<double>(m.timebase));
  EXPECT_NO_THROW(checkCloudConsistency(c));
  const PointCloudDecodeOptions options;
  const PointCloudLayout layout = detectLayout(c, options);
  EXPECT_EQ(layout.vendor, "livox");
  EXPECT_EQ(layout.time_field, "offset_time");
  EXPECT_EQ(layout.time_unit, PointTimeUnit::kNanosecondsRelative);
  EXPECT_EQ(layout.intensity_field, "intensity");
  EXPECT_EQ(layout.ring_field, "line");
  const LidarScan scan = decodePointCloud(c, layout, options);
  EXPECT_DOUBLE_EQ(scan.stamp, c.stamp);
  ASSERT_EQ(scan.points.size(), m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const LivoxPoint& p = m.points[i];
    EXPECT_EQ(scan.points[i].p_L, Eigen::Vector3f(p.x, p.y, p.z)) << i;
    EXPECT_FLOAT_EQ(scan.points[i].dt, static_cast<float>(p.offset_time * 1e-9)) << i;
    EXPECT_EQ(scan.points[i].intensity, static_cast<float>(p.reflectivity)) << i;
    EXPECT_EQ(scan.points[i].ring, p.line) << i;
  }
  EXPECT_NEAR(scan.points.back().dt, 39 * 20e-6, 1e-9);
}

TEST(LivoxCloud, WithoutTimebaseTheHeaderStampIsTheReference) {
  LivoxCustomMsg m = sampleLivox(3);
  m.timebase = 0;
  const RawPointCloud c = rawCloudFromLivox(decodeLivoxCustomMsgCdr(encodeLivoxCustomMsgCdr(m)));
  EXPECT_DOUBLE_EQ(c.stamp, m.header.stamp());
  const LidarScan scan = decodePointCloud(c, detectLayout(c, {}), {});
  ASSERT_EQ(scan.points.size(), 3u);
  EXPECT_FLOAT_EQ(scan.points[2].dt, 40e-6f);
}

TEST(LivoxCloud, EmptyMessageIsAnEmptyConsistentCloud) {
  const RawPointCloud c = rawCloudFromLivox(sampleLivox(0));
  EXPECT_EQ(c.width, 0u);
  EXPECT_TRUE(c.data.empty());
  EXPECT_TRUE(decodePointCloud(c, detectLayout(c, {}), {}).points.empty());
}

}  // namespace
}  // namespace lion
