// The IMU gap and saturation rules: thresholds from the imu config section, the boundary
// (exactly at the threshold), NaN and infinity.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lion/imu/imu_limits.h"

namespace lion {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ImuGapRule, ThresholdFromTheImuRate) {
  ImuConfig imu;
  imu.rate = 200.0;  // ten periods = 50 ms, the floor
  EXPECT_DOUBLE_EQ(ImuGapRule::fromConfig(imu).max_interval, 0.05);
  imu.rate = 30.0;   // ten periods
  EXPECT_DOUBLE_EQ(ImuGapRule::fromConfig(imu).max_interval, 10.0 / 30.0);
  imu.rate = 1000.0;  // ten periods = 10 ms: the 50 ms floor holds
  EXPECT_DOUBLE_EQ(ImuGapRule::fromConfig(imu).max_interval, 0.05);
}

TEST(ImuGapRule, BoundaryAndNaN) {
  const ImuGapRule rule{0.05};
  EXPECT_FALSE(rule.isGap(0.005));
  EXPECT_FALSE(rule.isGap(0.05));  // exactly at the threshold: no gap
  EXPECT_TRUE(rule.isGap(std::nextafter(0.05, 1.0)));
  EXPECT_TRUE(rule.isGap(0.5));
  EXPECT_TRUE(rule.isGap(kInf));
  EXPECT_FALSE(rule.isGap(kNaN));
  EXPECT_FALSE(rule.isGap(-0.5));  // out of order is not a gap
}

TEST(ImuSaturationRule, ThresholdsFromConfig) {
  ImuConfig imu;
  imu.accel_saturation = 80.0;
  imu.gyro_saturation = 10.0;
  const ImuSaturationRule rule = ImuSaturationRule::fromConfig(imu);
  EXPECT_DOUBLE_EQ(rule.accel, 80.0);
  EXPECT_DOUBLE_EQ(rule.gyro, 10.0);
}

TEST(ImuSaturationRule, PerAxisAtTheThresholdAndNaN) {
  const ImuSaturationRule rule{160.0, 34.9};
  const Vec3 rest(0.0, 0.0, 9.81);
  EXPECT_FALSE(rule.accelSaturated(rest));
  EXPECT_TRUE(rule.accelSaturated(Vec3(0.0, 160.0, 9.81)));   // exactly at the limit: saturated
  EXPECT_TRUE(rule.accelSaturated(Vec3(-160.0, 0.0, 9.81)));  // either sign
  EXPECT_FALSE(rule.accelSaturated(Vec3(0.0, std::nextafter(160.0, 0.0), 9.81)));
  // Per axis, not the norm: every axis below the limit, the norm above it.
  EXPECT_FALSE(rule.accelSaturated(Vec3(150.0, 150.0, 150.0)));
  EXPECT_TRUE(rule.gyroSaturated(Vec3(0.0, 0.0, 34.9)));
  EXPECT_FALSE(rule.gyroSaturated(Vec3(34.8, -34.8, 34.8)));
  EXPECT_TRUE(rule.gyroSaturated(Vec3(kInf, 0.0, 0.0)));
  // NaN is no saturation (non-finite samples are rejected by the finite test), also next to
  // a finite axis below the limit; a NaN axis does not hide a saturated one.
  EXPECT_FALSE(rule.accelSaturated(Vec3(kNaN, 0.0, 9.81)));
  EXPECT_FALSE(rule.gyroSaturated(Vec3(kNaN, kNaN, kNaN)));
  EXPECT_TRUE(rule.accelSaturated(Vec3(kNaN, 200.0, 9.81)));
  EXPECT_TRUE(rule.saturated(ImuSample{0.0, rest, Vec3(0.0, 40.0, 0.0)}));
  EXPECT_TRUE(rule.saturated(ImuSample{0.0, Vec3(0.0, 0.0, 170.0), Vec3::Zero()}));
  EXPECT_FALSE(rule.saturated(ImuSample{0.0, rest, Vec3::Zero()}));
}

}  // namespace
}  // namespace lion
