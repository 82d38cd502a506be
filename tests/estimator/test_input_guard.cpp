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
  s.omega_B = Vec3(0, 0, ax);
  return s;
}

// Zero-order hold: the integral of a piecewise-constant signal over any interval.
TEST(ImuBuffer, IntegratesPiecewiseConstant) {
  ImuBuffer b;
  for (int i = 0; i < 10; ++i) b.push(sample(0.1 * i, static_cast<double>(i)));  // value i on [0.1 i, 0.1 (i+1))
  auto integral = [&](double a, double c) {
    double sum = 0.0, len = 0.0;
    b.integrate(a, c, [&](const Vec3& acc, const Vec3&, double, double dt) {
      sum += acc.x() * dt;
      len += dt;
    });
    EXPECT_NEAR(len, c - a, 1e-12);
    return sum;
  };
  EXPECT_NEAR(integral(0.0, 0.1), 0.0, 1e-12);
  EXPECT_NEAR(integral(0.15, 0.35), 0.05 * 1 + 0.1 * 2 + 0.05 * 3, 1e-12);
  EXPECT_NEAR(integral(0.85, 1.2), 0.05 * 8 + 0.3 * 9, 1e-12);  // the last reading holds past the end
  EXPECT_NEAR(integral(-0.1, 0.05), 0.0, 1e-12);                 // the first reading covers the time before
  EXPECT_EQ(b.integrate(0.5, 0.5, [](const Vec3&, const Vec3&, double, double) {}), 0u);
}

TEST(ImuBuffer, DropBeforeKeepsTheHoldingSample) {
  ImuBuffer b;
  for (int i = 0; i < 10; ++i) b.push(sample(0.1 * i, static_cast<double>(i)));
  b.dropBefore(0.45);
  EXPECT_NEAR(b.front().t, 0.4, 1e-12);
  double sum = 0.0;
  b.integrate(0.45, 0.55, [&](const Vec3& acc, const Vec3&, double, double dt) { sum += acc.x() * dt; });
  EXPECT_NEAR(sum, 0.05 * 4 + 0.05 * 5, 1e-12);
}

}  // namespace
}  // namespace lion
