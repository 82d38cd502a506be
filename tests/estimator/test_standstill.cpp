// Standstill detection on hand-made IMU and wheel sequences with known answers.
#include <gtest/gtest.h>

#include "lion/estimator/standstill.h"

namespace lion {
namespace {

ImuBuffer restingImu(double t0, double t1) {
  ImuBuffer imu;
  for (int i = 0; t0 + 0.01 * i <= t1 + 1e-9; ++i) {
    ImuSample s;
    s.t = t0 + 0.01 * i;
    s.acc_B = Vec3(0.0, 0.0, 9.81) + 0.01 * Vec3((i % 3) - 1.0, 0.0, 0.0);  // small noise
    s.omega_B = Vec3(0.001, 0.0, 0.0);
    imu.push(s);
  }
  return imu;
}

TEST(StandstillDetector, RestingImuAndWheelsAreStandstill) {
  const StandstillDetector d(ZeroVelocityConfig{}, 100.0);
  const ImuBuffer imu = restingImu(0.0, 0.2);
  std::deque<WheelSample> wheel = {{0.05, 0.0, 0.0, 0.01, 0.01}, {0.15, 0.005, 0.0, 0.01, 0.01}};
  EXPECT_TRUE(d.standstill(0.0, 0.1, Vec3::Zero(), imu, wheel));
  EXPECT_TRUE(d.standstill(0.0, 0.1, Vec3::Zero(), imu, {}));  // no wheels: the IMU decides
}

TEST(StandstillDetector, EachConditionCanRefuse) {
  ZeroVelocityConfig o;
  const StandstillDetector d(o, 100.0);
  const ImuBuffer imu = restingImu(0.0, 0.2);
  // The previous keyframe moving.
  EXPECT_FALSE(d.standstill(0.0, 0.1, Vec3(0.2, 0.0, 0.0), imu, {}));
  // Fewer than 3 IMU samples in the interval.
  EXPECT_FALSE(d.standstill(0.0, 0.015, Vec3::Zero(), imu, {}));
  // A gyro spike (0.05 rad/s from the mean: above zero_velocity.max_gyro_deviation 0.03).
  ImuBuffer turning = restingImu(0.0, 0.04);
  ImuSample spike = turning.back();
  spike.t = 0.05;
  spike.omega_B = Vec3(0.0, 0.0, 0.06);
  turning.push(spike);
  EXPECT_FALSE(d.standstill(0.0, 0.1, Vec3::Zero(), turning, {}));
  // ... an acceleration jolt (0.5 m/s^2).
  ImuBuffer jolted = restingImu(0.0, 0.04);
  ImuSample jolt = jolted.back();
  jolt.t = 0.05;
  jolt.acc_B += Vec3(0.6, 0.0, 0.0);
  jolted.push(jolt);
  EXPECT_FALSE(d.standstill(0.0, 0.1, Vec3::Zero(), jolted, {}));
  // A wheel rolling or turning within 0.05 s of the interval; one further away is ignored.
  EXPECT_FALSE(d.standstill(0.0, 0.1, Vec3::Zero(), imu, {{0.14, 0.02, 0.0, 0.01, 0.01}}));
  EXPECT_FALSE(d.standstill(0.0, 0.1, Vec3::Zero(), imu, {{0.05, 0.0, 0.02, 0.01, 0.01}}));
  EXPECT_TRUE(d.standstill(0.0, 0.1, Vec3::Zero(), imu, {{0.16, 0.5, 0.0, 0.01, 0.01}}));
}

TEST(StandstillDetector, RequiredWheelsAndDisabled) {
  ZeroVelocityConfig o;
  o.require_wheels = true;
  const ImuBuffer imu = restingImu(0.0, 0.2);
  const StandstillDetector need_wheels(o, 100.0);
  EXPECT_FALSE(need_wheels.standstill(0.0, 0.1, Vec3::Zero(), imu, {}));
  EXPECT_TRUE(need_wheels.standstill(0.0, 0.1, Vec3::Zero(), imu, {{0.05, 0.0, 0.0, 0.01, 0.01}}));
  o.enabled = false;
  EXPECT_FALSE(StandstillDetector(o, 100.0).standstill(0.0, 0.1, Vec3::Zero(), imu, {{0.05, 0.0, 0.0, 0.01, 0.01}}));
}

TEST(StandstillDetector, ZeroMotionMeasurement) {
  ZeroVelocityConfig o;
  o.sigma_rotation = 2e-4;
  o.sigma_translation = 0.002;
  const LidarMeasurement m = StandstillDetector(o, 100.0).zeroMotion();
  EXPECT_TRUE(m.T_Lprev_Lcurr.isApprox(Pose::Identity(), 0.0));
  Mat6 expected = Mat6::Zero();
  expected.diagonal() << Vec3::Constant(100.0 / (2e-4 * 2e-4)), Vec3::Constant(100.0 / (0.002 * 0.002));
  EXPECT_TRUE(m.information.isApprox(expected, 1e-15));
}

}  // namespace
}  // namespace lion
