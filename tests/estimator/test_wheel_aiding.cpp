// Wheel aiding: the window average against brute force, the slip gate on hand-made
// speed sequences with known accept / reject, the forward speed through T_B_wheel.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lion/estimator/wheel_aiding.h"

namespace lion {
namespace {

WheelFactorConfig gateConfig() {
  WheelFactorConfig o;
  o.enabled = true;
  o.window = 0.05;
  o.gate_speed = 0.2;
  o.gate_max_duration = 10.0;
  return o;
}

NavState movingForward(double t, double v) {
  NavState x;
  x.t = t;
  x.v_W = Vec3(v, 0.0, 0.0);
  return x;
}

std::deque<WheelSample> constantWheels(double t0, double t1, double v) {
  std::deque<WheelSample> w;
  for (double t = t0; t <= t1 + 1e-9; t += 0.01) w.push_back({t, v, 0.0, 0.01, 0.01});
  return w;
}

TEST(WheelAiding, SpeedOverMatchesBruteForceMean) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::deque<WheelSample> wheel;
  double t = 0.0;
  for (int i = 0; i < 200; ++i) {
    t += 0.005 + 0.02 * u(rng);
    wheel.push_back({t, 2.0 * u(rng) - 0.5, 0.0, 0.01, 0.01});
  }
  const double scale = 1.07;
  const WheelAiding aid(gateConfig(), Pose::Identity(), scale);
  for (int trial = 0; trial < 100; ++trial) {
    const double a = t * u(rng), b = a + 0.2 * u(rng);
    double sum = 0.0;
    int n = 0;
    for (const WheelSample& w : wheel) {
      if (w.t >= a && w.t <= b) {
        sum += w.v_forward;
        ++n;
      }
    }
    const std::optional<double> v = aid.speedOver(wheel, a, b);
    if (n == 0) {
      EXPECT_FALSE(v) << "[" << a << ", " << b << "]";
    } else {
      ASSERT_TRUE(v);
      EXPECT_NEAR(*v, scale * sum / n, 1e-12);
    }
  }
  WheelFactorConfig off = gateConfig();
  off.enabled = false;
  EXPECT_FALSE(WheelAiding(off, Pose::Identity(), 1.0).speedOver(wheel, 0.0, t));
}

TEST(WheelAiding, ForwardSpeedAlongTheWheelFrame) {
  const WheelAiding straight(gateConfig(), Pose::Identity(), 1.0);
  NavState x = movingForward(0.0, 1.5);
  EXPECT_DOUBLE_EQ(straight.forwardSpeed(x), 1.5);
  // Body yawed 90 deg in W, moving along W's y: forward in B.
  x.T_W_B = makePose(expSO3(Vec3(0.0, 0.0, M_PI / 2)), Vec3::Zero());
  x.v_W = Vec3(0.0, 2.0, 0.0);
  EXPECT_NEAR(straight.forwardSpeed(x), 2.0, 1e-12);
  // Wheel frame yawed 90 deg in B: its forward axis is B's y, which sees W's -x here.
  const WheelAiding sideways(gateConfig(), makePose(expSO3(Vec3(0.0, 0.0, M_PI / 2)), Vec3::Zero()), 1.0);
  x.v_W = Vec3(-0.7, 0.0, 0.0);
  EXPECT_NEAR(sideways.forwardSpeed(x), 0.7, 1e-12);
}

TEST(WheelAiding, SlipGateOnAHandMadeSequence) {
  WheelAiding aid(gateConfig(), Pose::Identity(), 1.0);
  // No reference yet: accepted.
  EXPECT_TRUE(aid.gateAccepts(0.0, 5.0, false));
  aid.accepted(0.0, 1.0);
  // The IMU integrated no change: the wheels may change by the gate (0.2 m/s), not more.
  EXPECT_TRUE(aid.gateAccepts(0.1, 1.15, false));
  EXPECT_TRUE(aid.gateAccepts(0.1, 0.85, false));
  EXPECT_FALSE(aid.gateAccepts(0.1, 1.3, false));
  EXPECT_FALSE(aid.gateAccepts(0.1, 0.7, false));
  // Not across an IMU gap, nor with a reference older than wheel_factor.gate_max_duration.
  EXPECT_TRUE(aid.gateAccepts(0.1, 1.3, true));
  EXPECT_TRUE(aid.gateAccepts(10.5, 1.3, false));
  // After a reset there is no reference.
  aid.reset();
  EXPECT_FALSE(aid.reference());
  EXPECT_TRUE(aid.gateAccepts(0.1, 1.3, false));
  // Gate 0: never.
  WheelFactorConfig off = gateConfig();
  off.gate_speed = 0.0;
  WheelAiding never(off, Pose::Identity(), 1.0);
  never.accepted(0.0, 1.0);
  EXPECT_TRUE(never.gateAccepts(0.1, 9.0, false));
}

TEST(WheelAiding, KeyframesAccumulateTheImuChangeSinceTheReference) {
  WheelAiding aid(gateConfig(), Pose::Identity(), 1.0);
  // Keyframe 1: wheels 1.0, no reference: a wheel factor of 1.0 m/s forward.
  WheelAid k1 = aid.keyframe(0.1, constantWheels(0.0, 0.2, 1.0), movingForward(0.0, 1.0), movingForward(0.1, 1.0),
                             false, false);
  ASSERT_TRUE(k1.velocity);
  EXPECT_FALSE(k1.slip);
  EXPECT_NEAR(k1.velocity->v_B.x(), 1.0, 1e-12);
  aid.accepted(0.1, *k1.speed);
  // Keyframe 2: the IMU accelerates 1.0 -> 1.3, the wheels 1.0 -> 1.4: innovation 0.1, accepted.
  WheelAid k2 = aid.keyframe(0.2, constantWheels(0.1, 0.3, 1.4), movingForward(0.1, 1.0), movingForward(0.2, 1.3),
                             false, false);
  ASSERT_TRUE(k2.velocity);
  aid.accepted(0.2, *k2.speed);
  ASSERT_TRUE(aid.reference());
  EXPECT_DOUBLE_EQ(aid.reference()->imu_dv, 0.0);
  // Keyframe 3: the IMU holds 1.3, the wheels spin up to 1.8: innovation 0.4, slip.
  WheelAid k3 = aid.keyframe(0.3, constantWheels(0.2, 0.4, 1.8), movingForward(0.2, 1.3), movingForward(0.3, 1.3),
                             false, false);
  EXPECT_FALSE(k3.velocity);
  EXPECT_TRUE(k3.slip);
  // Keyframe 4 (not accepted after k3): the IMU has gained 0.35 since k2, the wheels
  // 0.4: innovation 0.05, accepted against the k2 reference.
  WheelAid k4 = aid.keyframe(0.4, constantWheels(0.3, 0.5, 1.8), movingForward(0.3, 1.3), movingForward(0.4, 1.65),
                             false, false);
  EXPECT_TRUE(k4.velocity);
  EXPECT_NEAR(aid.reference()->imu_dv, 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(aid.reference()->t, 0.2);
  // No wheel data around the keyframe: nothing.
  WheelAid none = aid.keyframe(2.0, constantWheels(0.3, 0.5, 1.8), movingForward(0.4, 1.65), movingForward(2.0, 1.65),
                               false, false);
  EXPECT_FALSE(none.speed);
  EXPECT_FALSE(none.velocity);
  EXPECT_FALSE(none.slip);
}

TEST(WheelAiding, OnlyDegenerateKeyframesWhenConfigured) {
  WheelFactorConfig o = gateConfig();
  o.only_degenerate = true;
  WheelAiding aid(o, Pose::Identity(), 1.0);
  const auto wheels = constantWheels(0.0, 0.2, 1.0);
  const WheelAid plain = aid.keyframe(0.1, wheels, movingForward(0.0, 1.0), movingForward(0.1, 1.0), false, false);
  EXPECT_TRUE(plain.speed);
  EXPECT_FALSE(plain.velocity);
  EXPECT_FALSE(plain.slip);
  const WheelAid degenerate = aid.keyframe(0.1, wheels, movingForward(0.0, 1.0), movingForward(0.1, 1.0), true, false);
  EXPECT_TRUE(degenerate.velocity);
}

}  // namespace
}  // namespace lion
