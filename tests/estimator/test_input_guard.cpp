// Input guard and IMU buffer: closed-form checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lion/estimator/imu_buffer.h"
#include "lion/estimator/input_guard.h"

namespace lion {
namespace {

TEST(StreamGuard, OrderDuplicatesInvalidAndGaps) {
  StreamGuard g("IMU", 0.05);
  EXPECT_EQ(g.check(0.000, true), InputVerdict::kAccept);
  EXPECT_EQ(g.check(0.005, true), InputVerdict::kAccept);
  EXPECT_EQ(g.check(0.005, true), InputVerdict::kDuplicate);
  EXPECT_EQ(g.check(0.003, true), InputVerdict::kOutOfOrder);
  EXPECT_EQ(g.check(0.010, false), InputVerdict::kInvalid);
  EXPECT_EQ(g.check(std::numeric_limits<double>::quiet_NaN(), true), InputVerdict::kInvalid);
  EXPECT_EQ(g.check(0.010, true), InputVerdict::kAccept);
  EXPECT_FALSE(g.stats().in_gap);
  EXPECT_EQ(g.check(0.510, true), InputVerdict::kAccept);  // a 0.5 s gap
  EXPECT_TRUE(g.stats().in_gap);
  EXPECT_EQ(g.check(0.515, true), InputVerdict::kAccept);
  EXPECT_FALSE(g.stats().in_gap);
  const StreamStats& s = g.stats();
  EXPECT_EQ(s.accepted, 5u);
  EXPECT_EQ(s.duplicates, 1u);
  EXPECT_EQ(s.out_of_order, 1u);
  EXPECT_EQ(s.invalid, 2u);
  EXPECT_EQ(s.gaps, 1u);
  EXPECT_NEAR(s.max_gap, 0.5, 1e-12);
  EXPECT_NEAR(s.rate(), 4.0 / 0.515, 1e-9);
}

TEST(StreamGuard, FiniteChecks) {
  ImuSample s;
  EXPECT_TRUE(isFinite(s));
  s.acc_B.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(isFinite(s));
  WheelSample w;
  EXPECT_TRUE(isFinite(w));
  w.yaw_rate = std::nan("");
  EXPECT_FALSE(isFinite(w));
}

ImuSample sample(double t, double ax) {
  ImuSample s;
  s.t = t;
  s.acc_B = Vec3(ax, 0, 0);
  return s;
}

TEST(ImuBuffer, DropBeforeKeepsTheBoundingSample) {
  ImuBuffer b;
  for (int i = 0; i < 10; ++i) b.push(sample(0.1 * i, static_cast<double>(i)));
  b.dropBefore(0.45);
  EXPECT_NEAR(b.front().t, 0.4, 1e-12);
  EXPECT_EQ(b.size(), 6u);
  b.dropBefore(100.0);
  EXPECT_EQ(b.size(), 1u);  // the newest sample always stays
  EXPECT_NEAR(b.latestTime(), 0.9, 1e-12);
}

}  // namespace
}  // namespace lion
