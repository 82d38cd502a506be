// lion_node's input between threads (apps/lion_node/live_input.h): ROS-free.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "live_input.h"

namespace lion::node {
namespace {

SensorMessage imu(double t) {
  SensorMessage m;
  m.kind = SensorMessage::Kind::kImu;
  m.t = m.imu.t = t;
  return m;
}

LiveInputOptions options(double window, double idle_flush) {
  LiveInputOptions o;
  o.reorder.window = window;
  o.idle_flush = idle_flush;
  o.poll_period = 0.005;
  return o;
}

TEST(ros_node, LiveInputDeliversAcrossThreadsInStampOrderUntilStopped) {
  LiveInput in(options(0.05, 10.0));
  std::vector<double> got;
  std::atomic<bool> done{false};
  std::thread consumer([&] {
    SensorMessage m;
    while (in.next(m)) got.push_back(m.t);
    done = true;
  });
  // Pushed slightly out of order; the window puts them back in order.
  for (int k = 0; k < 100; ++k) in.push(imu(1.0 + 0.01 * (k % 2 == 0 ? k + 1 : k - 1)));
  while (in.state().queued > 0 || in.state().stats.released < 90) std::this_thread::yield();
  EXPECT_FALSE(done);
  in.stop();
  consumer.join();
  EXPECT_TRUE(done);
  ASSERT_GE(got.size(), 90u);
  for (std::size_t i = 1; i < got.size(); ++i) EXPECT_LT(got[i - 1], got[i]) << i;
  EXPECT_EQ(in.state().stats.received[0], 100u);
}

TEST(ros_node, LiveInputReleasesHeldMessagesAfterIdleFlushAndPolls) {
  LiveInput in(options(10.0, 0.05));  // a window no stream fills: only the idle flush releases
  std::atomic<int> polls{0};
  in.on_poll = [&] { ++polls; };
  in.push(imu(1.0));
  in.push(imu(1.1));
  EXPECT_EQ(in.state().held, 2u);
  SensorMessage m;
  ASSERT_TRUE(in.next(m));  // blocks until 0.05 s without input have passed
  EXPECT_EQ(m.t, 1.0);
  ASSERT_TRUE(in.next(m));
  EXPECT_EQ(m.t, 1.1);
  EXPECT_GT(polls.load(), 1);
  EXPECT_EQ(in.state().held, 0u);
  EXPECT_TRUE(in.state().any_input);
  in.stop();
  EXPECT_FALSE(in.next(m));
}

}  // namespace
}  // namespace lion::node
