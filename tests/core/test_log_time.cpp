// The log lines' time base: seconds since the recording's first message, the stamp beside it.
#include <gtest/gtest.h>

#include <limits>

#include "lion/core/log_time.h"

namespace lion {
namespace {

TEST(LogTime, WithoutAnOriginTheStampIsShown) {
  clearLogTimeOrigin();
  EXPECT_FALSE(logTimeOrigin().has_value());
  EXPECT_EQ(sinceStart(112.3814), "t=112.381");
  EXPECT_EQ(sinceStartAndStamp(112.3814), "t=112.381");
  EXPECT_EQ(sinceStartAndStamp(112.3814, 6), "t=112.381400");
}

TEST(LogTime, SinceTheOriginWithTheStamp) {
  setLogTimeOrigin(100.0);
  ASSERT_TRUE(logTimeOrigin().has_value());
  EXPECT_DOUBLE_EQ(*logTimeOrigin(), 100.0);
  EXPECT_EQ(sinceStart(112.3814), "12.38 s");
  EXPECT_EQ(sinceStartAndStamp(112.3814), "12.38 s (bag 112.381)");
  EXPECT_EQ(sinceStartAndStamp(1700000045.6, 6), "1699999945.60 s (bag 1700000045.600000)");
  EXPECT_EQ(sinceStart(99.5), "-0.50 s");  // a message older than the first one
  setLogTimeOrigin(std::numeric_limits<double>::quiet_NaN());  // ignored
  EXPECT_DOUBLE_EQ(*logTimeOrigin(), 100.0);
  clearLogTimeOrigin();
  EXPECT_FALSE(logTimeOrigin().has_value());
}

}  // namespace
}  // namespace lion
