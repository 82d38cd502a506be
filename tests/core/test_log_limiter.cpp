// LogLimiter: the burst is logged, then one per interval of data time, each logged one
// after a suppression says how many were suppressed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lion/core/log_limiter.h"

namespace lion {
namespace {

TEST(LogLimiter, BurstThenOnePerInterval) {
  LogLimiter lim(3, 10.0);
  int logged = 0;
  // 200 occurrences, one every 0.5 s of data time (a 2 Hz lidar's gap on every scan).
  for (int i = 0; i < 200; ++i) {
    if (lim.allow(100.0 + 0.5 * i)) ++logged;
  }
  // Burst of 3 (t = 100, 100.5, 101), then t = 111, 121, ..., 191 (9 more).
  EXPECT_EQ(logged, 3 + 9);
  EXPECT_EQ(lim.occurrences(), 200u);
  EXPECT_EQ(lim.suppressed(), 200u - 12u);
}

TEST(LogLimiter, NoteCountsTheSuppressedOnes) {
  LogLimiter lim(1, 10.0);
  ASSERT_TRUE(lim.allow(0.0));
  EXPECT_EQ(lim.suppressedNote(), "");
  for (int i = 1; i <= 19; ++i) EXPECT_FALSE(lim.allow(0.5 * i));  // t = 0.5 .. 9.5
  ASSERT_TRUE(lim.allow(10.0));
  EXPECT_EQ(lim.suppressedNote(), " (19 similar messages suppressed)");
  EXPECT_FALSE(lim.allow(10.5));
  ASSERT_TRUE(lim.allow(20.5));
  EXPECT_EQ(lim.suppressedNote(), " (1 similar message suppressed)");
}

TEST(LogLimiter, NonFiniteTimeOnlyInTheBurst) {
  LogLimiter lim(2, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(lim.allow(nan));
  EXPECT_TRUE(lim.allow(nan));
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(lim.allow(nan));
  EXPECT_EQ(lim.suppressed(), 100u);
}

TEST(LogLimiter, TimeGoingBackStillOpensAnInterval) {
  // A new bag in the same process (or a clock reset) must not silence the message forever.
  LogLimiter lim(1, 10.0);
  ASSERT_TRUE(lim.allow(1000.0));
  EXPECT_FALSE(lim.allow(1001.0));
  EXPECT_TRUE(lim.allow(5.0));
}

}  // namespace
}  // namespace lion

namespace lion {
namespace {

TEST(LogLimiter, CountedWithoutDataTime) {
  LogLimiter lim(2, 100.0);  // the burst, then every 100th occurrence
  int logged = 0;
  for (int i = 0; i < 1000; ++i) logged += lim.allowCounted() ? 1 : 0;
  EXPECT_EQ(logged, 2 + 9);  // occurrences 1, 2, then 102, 202, ..., 902
}

}  // namespace
}  // namespace lion
