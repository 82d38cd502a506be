// lion_node's reordering buffer (apps/lion_node/reorder_buffer.h): ROS-free.
#include <gtest/gtest.h>

#include <vector>

#include "reorder_buffer.h"

namespace lion::node {
namespace {

using Kind = SensorMessage::Kind;

SensorMessage msg(Kind k, double t) {
  SensorMessage m;
  m.kind = k;
  m.t = t;
  return m;
}

std::vector<std::pair<Kind, double>> drain(ReorderBuffer& b) {
  std::vector<std::pair<Kind, double>> out;
  SensorMessage m;
  while (b.pop(m)) out.emplace_back(m.kind, m.t);
  return out;
}

TEST(ros_node, ReorderHoldsForTheWindowThenReleasesInStampOrder) {
  ReorderBuffer b({0.1, 1000, 5});
  b.push(msg(Kind::kImu, 1.00));
  b.push(msg(Kind::kImu, 1.05));
  b.push(msg(Kind::kLidar, 1.02));  // arrives after a later IMU sample
  EXPECT_TRUE(drain(b).empty());    // nothing is 0.1 s older than the newest yet
  b.push(msg(Kind::kImu, 1.13));
  const auto out = drain(b);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], std::make_pair(Kind::kImu, 1.00));
  EXPECT_EQ(out[1], std::make_pair(Kind::kLidar, 1.02));
  EXPECT_EQ(b.held(), 2u);
  b.flush();
  const auto rest = drain(b);
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_DOUBLE_EQ(rest[0].second, 1.05);
  EXPECT_DOUBLE_EQ(rest[1].second, 1.13);
  EXPECT_EQ(b.stats().late, 0u);
  EXPECT_EQ(b.stats().released, 4u);
}

TEST(ros_node, ReorderEqualStampsKeepArrivalOrder) {
  ReorderBuffer b({0.0, 1000, 5});
  b.push(msg(Kind::kLidar, 2.0));
  b.push(msg(Kind::kImu, 2.0));
  b.flush();
  const auto out = drain(b);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].first, Kind::kLidar);
  EXPECT_EQ(out[1].first, Kind::kImu);
}

TEST(ros_node, ReorderLateMessageOfAnotherStreamIsStillDelivered) {
  ReorderBuffer b({0.1, 1000, 5});
  for (int i = 0; i <= 40; ++i) b.push(msg(Kind::kImu, 1.0 + 0.005 * i));  // up to 1.2
  const auto first = drain(b);
  ASSERT_FALSE(first.empty());
  EXPECT_NEAR(first.back().second, 1.1, 1e-9);
  // A scan stamped at its sweep start, published 0.15 s later: missed the window.
  EXPECT_TRUE(b.push(msg(Kind::kLidar, 1.05)));
  const auto late = drain(b);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].first, Kind::kLidar);
  EXPECT_EQ(b.stats().late, 1u);
}

TEST(ros_node, ReorderDropsDuplicatesAndBackwardsStampsOfAStream) {
  ReorderBuffer b({0.0, 1000, 5});
  EXPECT_TRUE(b.push(msg(Kind::kImu, 1.0)));
  EXPECT_FALSE(b.push(msg(Kind::kImu, 1.0)));   // duplicate of a released one
  EXPECT_FALSE(b.push(msg(Kind::kImu, 0.9)));   // back in time
  EXPECT_TRUE(b.push(msg(Kind::kWheel, 1.0)));  // another stream may share the stamp
  b.flush();
  EXPECT_EQ(drain(b).size(), 2u);
  EXPECT_EQ(b.stats().dropped_out_of_order, 2u);

  ReorderBuffer held({1.0, 1000, 5});  // both copies inside the window
  held.push(msg(Kind::kLidar, 3.0));
  held.push(msg(Kind::kLidar, 3.0));
  held.flush();
  EXPECT_EQ(drain(held).size(), 1u);
  EXPECT_EQ(held.stats().dropped_out_of_order, 1u);
}

TEST(ros_node, ReorderOverloadDropsOldestScansNeverImu) {
  ReorderBuffer b({0.0, 1000, 2});
  // The estimator pops nothing: 10 scans and 200 IMU samples pile up.
  for (int i = 0; i < 200; ++i) {
    b.push(msg(Kind::kImu, 0.005 * i));
    if (i % 20 == 0) b.push(msg(Kind::kLidar, 0.005 * i + 1e-4));
  }
  b.flush();
  EXPECT_EQ(b.queuedScans(), 2u);
  EXPECT_EQ(b.stats().dropped_overload, 8u);
  const auto out = drain(b);
  std::size_t imu = 0;
  std::vector<double> scans;
  for (const auto& [k, t] : out) {
    if (k == Kind::kImu) ++imu;
    if (k == Kind::kLidar) scans.push_back(t);
  }
  EXPECT_EQ(imu, 200u);
  ASSERT_EQ(scans.size(), 2u);  // the newest two survive
  EXPECT_NEAR(scans[0], 0.8001, 1e-9);
  EXPECT_NEAR(scans[1], 0.9001, 1e-9);
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_LE(out[i - 1].second, out[i].second);
}

TEST(ros_node, ReorderHeldMessagesAreBounded) {
  ReorderBuffer b({1e6, 50, 5});  // a window nothing ever leaves by time
  for (int i = 0; i < 120; ++i) b.push(msg(Kind::kImu, 0.01 * i));
  EXPECT_EQ(b.held(), 50u);
  EXPECT_EQ(b.stats().forced_releases, 70u);
  EXPECT_EQ(b.queued(), 70u);
}

}  // namespace
}  // namespace lion::node
