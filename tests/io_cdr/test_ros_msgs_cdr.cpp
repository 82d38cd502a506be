// ROS 2 message decoders and encoders: hand-assembled bytes, round trips, every truncation,
// absurd lengths, random corruption.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "cdr_test_util.h"
#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

using namespace cdr_test;

void expectHeaderEq(const RosHeader& a, const RosHeader& b) {
  EXPECT_EQ(a.sec, b.sec);
  EXPECT_EQ(a.nanosec, b.nanosec);
  EXPECT_EQ(a.frame_id, b.frame_id);
}

void expectQuatEq(const Quat& a, const Quat& b) { EXPECT_EQ(a.coeffs(), b.coeffs()); }

/// Imu with frame_id `frame`, every double set to its index (orientation 1..4, ...), LE.
Bytes handBuiltImu(const std::string& frame, std::size_t pad_before_orientation) {
  Bytes b = {0x00, 0x01, 0x00, 0x00};
  putU32(b, 1700000000);                                    // stamp.sec @0
  putU32(b, 250);                                           // stamp.nanosec @4
  putU32(b, static_cast<std::uint32_t>(frame.size() + 1));  // frame_id length @8
  putText(b, frame);                                        // @12
  b.push_back(0);
  putZeros(b, pad_before_orientation);  // to the next multiple of 8
  for (int i = 0; i < 4 + 9 + 3 + 9 + 3 + 9; ++i) putF64(b, i + 1.0);
  return b;
}

TEST(RosMsgsCdr, ImuFieldsAtTheirAlignedOffsets) {
  // "imu": 12 + 4 = 16, already 8-aligned; "lidar": 12 + 6 = 18 -> 6 bytes of padding to 24.
  for (const auto& [frame, pad] : {std::pair<std::string, std::size_t>{"imu", 0}, {"lidar", 6}, {"", 3}}) {
    SCOPED_TRACE(frame);
    const Bytes b = handBuiltImu(frame, pad);
    const ImuMsg m = decodeImuCdr(b);
    EXPECT_EQ(m.header.sec, 1700000000);
    EXPECT_EQ(m.header.nanosec, 250u);
    EXPECT_EQ(m.header.frame_id, frame);
    EXPECT_EQ(m.orientation.x(), 1.0);
    EXPECT_EQ(m.orientation.y(), 2.0);
    EXPECT_EQ(m.orientation.z(), 3.0);
    EXPECT_EQ(m.orientation.w(), 4.0);
    EXPECT_EQ(m.orientation_covariance[0], 5.0);
    EXPECT_EQ(m.orientation_covariance[8], 13.0);
    EXPECT_EQ(m.angular_velocity, Vec3(14, 15, 16));
    EXPECT_EQ(m.angular_velocity_covariance[8], 25.0);
    EXPECT_EQ(m.linear_acceleration, Vec3(26, 27, 28));
    EXPECT_EQ(m.linear_acceleration_covariance[0], 29.0);
    EXPECT_EQ(m.linear_acceleration_covariance[8], 37.0);
    EXPECT_EQ(encodeImuCdr(m), b);  // the writer puts the same padding at the same place
  }
}

TEST(RosMsgsCdr, BigEndianPoseStampedDecodes) {
  Bytes b = {0x00, 0x00, 0x00, 0x00};
  putInt(b, static_cast<std::uint32_t>(-5), 4, true);  // sec -5 @0
  putInt(b, 999999999, 4, true);                      // nanosec @4
  putInt(b, 6, 4, true);                              // "world\0" @8
  putText(b, "world");
  b.push_back(0);  // ends @18
  putZeros(b, 6);  // position @24
  for (double v : {1.5, -2.5, 3.25, 0.0, 0.0, 0.6, 0.8}) putF64(b, v, true);
  const PoseStampedMsg m = decodePoseStampedCdr(b);
  EXPECT_EQ(m.header.sec, -5);
  EXPECT_EQ(m.header.nanosec, 999999999u);
  EXPECT_EQ(m.header.frame_id, "world");
  EXPECT_EQ(m.position, Vec3(1.5, -2.5, 3.25));
  EXPECT_EQ(m.orientation.z(), 0.6);
  EXPECT_EQ(m.orientation.w(), 0.8);
  const RosHeader h = decodeHeaderCdr(b);
  EXPECT_EQ(h.frame_id, "world");
  EXPECT_DOUBLE_EQ(h.stamp(), -5.0 + 0.999999999);
}

TEST(RosMsgsCdr, PointCloud2HandBuiltWithOneField) {
  Bytes b = {0x00, 0x01, 0x00, 0x00};
  putU32(b, 10);  // sec @0
  putU32(b, 5);   // nanosec @4
  putU32(b, 2);   // "L\0" @8
  putText(b, "L");
  b.push_back(0);       // ends @14
  putZeros(b, 2);       // height @16
  putU32(b, 1);         // height
  putU32(b, 2);         // width @20
  putU32(b, 1);         // fields: 1 @24
  putU32(b, 2);         // name "x\0" @28
  putText(b, "x");
  b.push_back(0);       // ends @34
  putZeros(b, 2);       // offset @36
  putU32(b, 0);         // offset
  b.push_back(7);       // datatype float32 @40
  putZeros(b, 3);       // count @44
  putU32(b, 1);
  b.push_back(1);       // is_bigendian @48
  putZeros(b, 3);       // point_step @52
  putU32(b, 4);
  putU32(b, 8);         // row_step @56
  putU32(b, 8);         // data length @60
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(i));
  b.push_back(0);       // is_dense @72
  RosHeader h;
  const RawPointCloud c = decodePointCloud2Cdr(b, &h);
  EXPECT_EQ(h.frame_id, "L");
  EXPECT_DOUBLE_EQ(c.stamp, 10.000000005);
  EXPECT_EQ(c.height, 1u);
  EXPECT_EQ(c.width, 2u);
  ASSERT_EQ(c.fields.size(), 1u);
  EXPECT_EQ(c.fields[0].name, "x");
  EXPECT_EQ(c.fields[0].datatype, 7);
  EXPECT_EQ(c.fields[0].count, 1u);
  EXPECT_TRUE(c.is_bigendian);
  EXPECT_EQ(c.point_step, 4u);
  EXPECT_EQ(c.row_step, 8u);
  EXPECT_EQ(c.data, (Bytes{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_FALSE(c.is_dense);
  EXPECT_EQ(encodePointCloud2Cdr(c, h), b);
}

TEST(RosMsgsCdr, EveryTypeRoundTrips) {
  {
    const ImuMsg a = sampleImu();
    const ImuMsg b = decodeImuCdr(encodeImuCdr(a));
    expectHeaderEq(a.header, b.header);
    expectQuatEq(a.orientation, b.orientation);
    EXPECT_EQ(a.orientation_covariance, b.orientation_covariance);
    EXPECT_EQ(a.angular_velocity, b.angular_velocity);
    EXPECT_EQ(a.angular_velocity_covariance, b.angular_velocity_covariance);
    EXPECT_EQ(a.linear_acceleration, b.linear_acceleration);
    EXPECT_EQ(a.linear_acceleration_covariance, b.linear_acceleration_covariance);
  }
  {
    const OdometryMsg a = sampleOdometry();
    const OdometryMsg b = decodeOdometryCdr(encodeOdometryCdr(a));
    expectHeaderEq(a.header, b.header);
    EXPECT_EQ(a.child_frame_id, b.child_frame_id);
    EXPECT_EQ(a.position, b.position);
    expectQuatEq(a.orientation, b.orientation);
    EXPECT_EQ(a.pose_covariance, b.pose_covariance);
    EXPECT_EQ(a.twist.linear, b.twist.linear);
    EXPECT_EQ(a.twist.angular, b.twist.angular);
    EXPECT_EQ(a.twist_covariance, b.twist_covariance);
  }
  {
    const PoseStampedMsg a = samplePoseStamped();
    const PoseStampedMsg b = decodePoseStampedCdr(encodePoseStampedCdr(a));
    expectHeaderEq(a.header, b.header);
    EXPECT_EQ(a.position, b.position);
    expectQuatEq(a.orientation, b.orientation);
  }
  {
    const TwistStampedMsg a = sampleTwistStamped();
    const TwistStampedMsg b = decodeTwistStampedCdr(encodeTwistStampedCdr(a));
    expectHeaderEq(a.header, b.header);
    EXPECT_EQ(a.twist.linear, b.twist.linear);
    EXPECT_EQ(a.twist.angular, b.twist.angular);
  }
  {
    const TwistWithCovarianceStampedMsg a = sampleTwistWithCovarianceStamped();
    const TwistWithCovarianceStampedMsg b = decodeTwistWithCovarianceStampedCdr(encodeTwistWithCovarianceStampedCdr(a));
    expectHeaderEq(a.header, b.header);
    EXPECT_EQ(a.twist.linear, b.twist.linear);
    EXPECT_EQ(a.twist.angular, b.twist.angular);
    EXPECT_EQ(a.covariance, b.covariance);
  }
  {
    const TfMessageMsg a = sampleTfMessage();
    const TfMessageMsg b = decodeTfMessageCdr(encodeTfMessageCdr(a));
    ASSERT_EQ(a.transforms.size(), b.transforms.size());
    for (std::size_t i = 0; i < a.transforms.size(); ++i) {
      expectHeaderEq(a.transforms[i].header, b.transforms[i].header);
      EXPECT_EQ(a.transforms[i].child_frame_id, b.transforms[i].child_frame_id);
      EXPECT_EQ(a.transforms[i].translation, b.transforms[i].translation);
      expectQuatEq(a.transforms[i].rotation, b.transforms[i].rotation);
    }
    EXPECT_TRUE(decodeTfMessageCdr(encodeTfMessageCdr(TfMessageMsg{})).transforms.empty());
  }
  {
    const LivoxCustomMsg a = sampleLivox();
    const LivoxCustomMsg b = decodeLivoxCustomMsgCdr(encodeLivoxCustomMsgCdr(a));
    expectHeaderEq(a.header, b.header);
    EXPECT_EQ(a.timebase, b.timebase);
    EXPECT_EQ(a.point_num, b.point_num);
    EXPECT_EQ(a.lidar_id, b.lidar_id);
    EXPECT_EQ(a.rsvd, b.rsvd);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      EXPECT_EQ(a.points[i].offset_time, b.points[i].offset_time);
      EXPECT_EQ(a.points[i].x, b.points[i].x);
      EXPECT_EQ(a.points[i].y, b.points[i].y);
      EXPECT_EQ(a.points[i].z, b.points[i].z);
      EXPECT_EQ(a.points[i].reflectivity, b.points[i].reflectivity);
      EXPECT_EQ(a.points[i].tag, b.points[i].tag);
      EXPECT_EQ(a.points[i].line, b.points[i].line);
    }
  }
  {
    const RawPointCloud a = sampleCloud();
    const RosHeader h = sampleHeader("velo");
    RosHeader hb;
    const RawPointCloud b = decodePointCloud2Cdr(encodePointCloud2Cdr(a, h), &hb);
    expectHeaderEq(h, hb);
    EXPECT_DOUBLE_EQ(b.stamp, h.stamp());
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.width, b.width);
    ASSERT_EQ(a.fields.size(), b.fields.size());
    for (std::size_t i = 0; i < a.fields.size(); ++i) {
      EXPECT_EQ(a.fields[i].name, b.fields[i].name);
      EXPECT_EQ(a.fields[i].offset, b.fields[i].offset);
      EXPECT_EQ(a.fields[i].datatype, b.fields[i].datatype);
      EXPECT_EQ(a.fields[i].count, b.fields[i].count);
    }
    EXPECT_EQ(a.is_bigendian, b.is_bigendian);
    EXPECT_EQ(a.point_step, b.point_step);
    EXPECT_EQ(a.row_step, b.row_step);
    EXPECT_EQ(a.data, b.data);
    EXPECT_EQ(a.is_dense, b.is_dense);
  }
}

struct Case {
  std::string type;
  Bytes bytes;
  std::function<void(const Bytes&)> decode;
};

std::vector<Case> allCases() {
  return {
      {"sensor_msgs/msg/Imu", encodeImuCdr(sampleImu()), [](const Bytes& b) { decodeImuCdr(b); }},
      {"nav_msgs/msg/Odometry", encodeOdometryCdr(sampleOdometry()), [](const Bytes& b) { decodeOdometryCdr(b); }},
      {"geometry_msgs/msg/PoseStamped", encodePoseStampedCdr(samplePoseStamped()),
       [](const Bytes& b) { decodePoseStampedCdr(b); }},
      {"geometry_msgs/msg/TwistStamped", encodeTwistStampedCdr(sampleTwistStamped()),
       [](const Bytes& b) { decodeTwistStampedCdr(b); }},
      {"geometry_msgs/msg/TwistWithCovarianceStamped",
       encodeTwistWithCovarianceStampedCdr(sampleTwistWithCovarianceStamped()),
       [](const Bytes& b) { decodeTwistWithCovarianceStampedCdr(b); }},
      {"tf2_msgs/msg/TFMessage", encodeTfMessageCdr(sampleTfMessage()), [](const Bytes& b) { decodeTfMessageCdr(b); }},
      {"livox_ros_driver2/msg/CustomMsg", encodeLivoxCustomMsgCdr(sampleLivox()),
       [](const Bytes& b) { decodeLivoxCustomMsgCdr(b); }},
      {"sensor_msgs/msg/PointCloud2", encodePointCloud2Cdr(sampleCloud(), sampleHeader()),
       [](const Bytes& b) { decodePointCloud2Cdr(b); }},
      {"std_msgs/msg/Header", encodeImuCdr(sampleImu()), [](const Bytes& b) { decodeHeaderCdr(b); }},
  };
}

TEST(RosMsgsCdr, EveryTruncationOfEveryTypeThrowsNamingTheType) {
  for (const Case& c : allCases()) {
    SCOPED_TRACE(c.type);
    c.decode(c.bytes);  // the whole message decodes
    // The header decoder reads only the header (4 + 20 bytes for "imu_link"): prefixes of it.
    const std::size_t n = c.type == "std_msgs/msg/Header" ? 4 + 4 + 4 + 4 + 9 : c.bytes.size();
    c.decode(Bytes(c.bytes.begin(), c.bytes.begin() + static_cast<std::ptrdiff_t>(n)));
    for (std::size_t len = 0; len < n; ++len) {
      const Bytes prefix(c.bytes.begin(), c.bytes.begin() + static_cast<std::ptrdiff_t>(len));
      try {
        c.decode(prefix);
        ADD_FAILURE() << "prefix of " << len << " of " << n << " bytes decoded";
      } catch (const CdrError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("malformed " + c.type + ": ", 0), 0u) << e.what();
      }
    }
  }
}

TEST(RosMsgsCdr, RandomCorruptionThrowsCdrErrorOrDecodesNeverCrashes) {
  std::mt19937 rng(19);
  for (const Case& c : allCases()) {
    SCOPED_TRACE(c.type);
    std::size_t thrown = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      Bytes b = c.bytes;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<std::uint8_t>(rng());
      try {
        c.decode(b);
      } catch (const CdrError&) {
        ++thrown;
      }
    }
    EXPECT_GT(thrown, 0u);  // some corruptions hit lengths, NULs, bools or the encapsulation
  }
}

TEST(RosMsgsCdr, AbsurdSequenceLengthsAreRejectedBeforeAllocating) {
  // Length fields set to 0xffffffff / 0x7fffffff in otherwise valid messages.
  const auto patchU32 = [](Bytes b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
    return b;
  };
  const Bytes tf = encodeTfMessageCdr(sampleTfMessage());
  EXPECT_THROW(decodeTfMessageCdr(patchU32(tf, 4, 0xffffffffu)), CdrError);
  const Bytes livox = encodeLivoxCustomMsgCdr(sampleLivox());
  // "livox_frame\0": header ends at 12 + 12 = 24 -> timebase @24, point_num @32, lidar_id and
  // rsvd @36..39, points length @40.
  EXPECT_EQ(decodeLivoxCustomMsgCdr(patchU32(livox, 4 + 40, 5)).points.size(), 5u);
  EXPECT_THROW(decodeLivoxCustomMsgCdr(patchU32(livox, 4 + 40, 0x7fffffffu)), CdrError);
  Bytes cloud = encodePointCloud2Cdr(sampleCloud(), sampleHeader("L"));
  // "L": header ends at 14 -> height @16, width @20, fields length @24.
  EXPECT_THROW(decodePointCloud2Cdr(patchU32(cloud, 4 + 24, 0xffffffffu)), CdrError);
  // data length: 4 bytes before the data (96 bytes) and is_dense (1 byte) at the end.
  const std::size_t data_len_at = cloud.size() - 1 - 96 - 4;
  EXPECT_EQ(decodePointCloud2Cdr(patchU32(cloud, data_len_at, 96)).data.size(), 96u);
  try {
    decodePointCloud2Cdr(patchU32(cloud, data_len_at, 0x7fffffffu));
    ADD_FAILURE() << "a data length of 2 GB decoded";
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("2147483647"), std::string::npos) << e.what();
  }
}

TEST(RosMsgsCdr, NonCdrEncapsulationIsNamedInTheError) {
  Bytes b = encodeImuCdr(sampleImu());
  b[1] = 0x07;
  try {
    decodeImuCdr(b);
    ADD_FAILURE();
  } catch (const CdrError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("malformed sensor_msgs/msg/Imu: encapsulation 0x0007", 0), 0u) << what;
  }
}

}  // namespace
}  // namespace lion
