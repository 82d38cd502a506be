// The real Husky bag (bz2 chunks): BagReader counts and order, and summarizeBag counts,
// types and rates, against fixed numbers and against the stock `rosbag info --yaml --freq`.
#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.h"
#include "lion/io/bag_reader.h"
#include "common/shared_data.h"

namespace lion {
namespace {

const std::string kBag = std::string(LION_SHARED_DIR) + "/data/husky_imu_wheel_gps/test1.bag";
constexpr const char* kImu = "/imu/data";
constexpr const char* kOdom = "/husky_velocity_controller/odom";

TEST(HuskyBag, ReaderCountsAndStrictOrder) {
  LION_REQUIRE_SHARED_FILE(kBag);
  BagReaderOptions o;
  o.imu_topic = kImu;
  o.wheel_topic = kOdom;
  o.lidar_topic = "";
  o.require_all_topics = true;
  BagReader reader(kBag, o);
  SensorMessage m;
  std::size_t n_imu = 0, n_wheel = 0;
  double last = -1.0;
  bool ordered = true;
  while (reader.next(m)) {
    if (m.t < last) ordered = false;
    last = m.t;
    if (m.kind == SensorMessage::Kind::kImu) {
      ++n_imu;
      EXPECT_TRUE(m.imu.acc_B.allFinite());
      EXPECT_TRUE(m.imu.omega_B.allFinite());
    } else {
      ASSERT_EQ(m.kind, SensorMessage::Kind::kWheel);
      ++n_wheel;
      EXPECT_GT(m.wheel.var_v_forward, 0.0);
    }
  }
  EXPECT_TRUE(ordered);
  const BagReadStats& s = reader.stats();
  EXPECT_EQ(n_imu, 11865u);
  EXPECT_EQ(n_wheel, 3952u);
  EXPECT_EQ(s.dropped_duplicates, 0u);
  EXPECT_EQ(s.dropped_late, 0u);
  EXPECT_EQ(s.messages.at(kImu), 11865u);
  EXPECT_EQ(s.messages.at(kOdom), 3952u);

  const test::RosbagInfo info = test::rosbagInfo(kBag);
  ASSERT_TRUE(info.ok) << info.raw;
  EXPECT_EQ(n_imu, info.topics.at(kImu).count);
  EXPECT_EQ(n_wheel, info.topics.at(kOdom).count);
}

TEST(HuskyBag, SummaryMatchesStockRosbagInfo) {
  LION_REQUIRE_SHARED_FILE(kBag);
  const test::RosbagInfo info = test::rosbagInfo(kBag);
  ASSERT_TRUE(info.ok) << info.raw;
  const BagSummary s = summarizeBag(kBag);
  ASSERT_EQ(s.topics.size(), info.topics.size());
  std::size_t total = 0;
  for (const BagTopicSummary& t : s.topics) {
    SCOPED_TRACE(t.topic);
    ASSERT_TRUE(info.topics.count(t.topic));
    const test::RosbagTopicInfo& r = info.topics.at(t.topic);
    EXPECT_EQ(t.type, r.type);
    EXPECT_EQ(t.count, r.count);
    EXPECT_NEAR(t.rate_record, r.frequency, 0.6e-4);  // rosbag prints 4 decimals
    EXPECT_GT(t.rate_stamp, 0.0);
    EXPECT_FALSE(t.is_cloud);
    total += t.count;
  }
  EXPECT_EQ(s.messages, total);
  EXPECT_NEAR(s.duration, info.duration, 1e-6);
  // Fixed expectations, independent of rosbag.
  EXPECT_EQ(s.messages, 16806u);
  EXPECT_NEAR(s.duration, 395.307116, 1e-6);
}

}  // namespace
}  // namespace lion
