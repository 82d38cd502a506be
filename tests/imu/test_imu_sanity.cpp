// IMU sanity checks: each issue on a hand-made stream, and the monitor's counting/recovery.
#include <gtest/gtest.h>

#include "lion/imu/imu_sanity.h"

namespace lion {
namespace {

ImuSample at(double t, double ax = 0.0, double wz = 0.0) { return ImuSample{t, Vec3(ax, 0.0, 9.81), Vec3(0, 0, wz)}; }

TEST(ImuSanity, ClassifiesEachIssue) {
  const ImuCheckLimits lim;  // gap above 50 ms
  const ImuSample prev = at(1.0);
  EXPECT_EQ(checkImuSample(at(1.005), &prev, lim).issues, 0u);
  EXPECT_NEAR(checkImuSample(at(1.005), &prev, lim).dt, 0.005, 1e-12);
  EXPECT_EQ(checkImuSample(at(1.0), &prev, lim).issues, static_cast<std::uint32_t>(kImuDuplicate));
  EXPECT_EQ(checkImuSample(at(1.0 + 5e-10), &prev, lim).issues, static_cast<std::uint32_t>(kImuDuplicate));
  EXPECT_EQ(checkImuSample(at(0.99), &prev, lim).issues, static_cast<std::uint32_t>(kImuOutOfOrder));
  EXPECT_EQ(checkImuSample(at(1.049), &prev, lim).issues, 0u);
  EXPECT_EQ(checkImuSample(at(1.051), &prev, lim).issues, static_cast<std::uint32_t>(kImuGap));
  EXPECT_EQ(checkImuSample(at(1.5), &prev, lim).issues, static_cast<std::uint32_t>(kImuGap));
  EXPECT_EQ(checkImuSample(at(1.005, -160.0), &prev, lim).issues, static_cast<std::uint32_t>(kImuAccelSaturated));
  EXPECT_EQ(checkImuSample(at(1.005, 159.9), &prev, lim).issues, 0u);
  EXPECT_EQ(checkImuSample(at(1.005, 0.0, 35.0), &prev, lim).issues, static_cast<std::uint32_t>(kImuGyroSaturated));
  ImuSample nan = at(1.005);
  nan.omega_B.x() = NAN;
  EXPECT_EQ(checkImuSample(nan, &prev, lim).issues, static_cast<std::uint32_t>(kImuNonFinite));
  EXPECT_EQ(checkImuSample(at(NAN), &prev, lim).issues, static_cast<std::uint32_t>(kImuNonFinite));
  EXPECT_EQ(checkImuSample(at(0.0), nullptr, lim).issues, 0u);  // first sample
  // Usable: gaps and saturation yes; NaN, duplicates, out-of-order no.
  EXPECT_TRUE(checkImuSample(at(1.5, 200.0), &prev, lim).usable());
  EXPECT_FALSE(checkImuSample(nan, &prev, lim).usable());
  EXPECT_FALSE(checkImuSample(at(0.9), &prev, lim).usable());
  EXPECT_EQ(describeImuIssues(kImuGap | kImuAccelSaturated), "gap,accel_saturated");
  EXPECT_EQ(describeImuIssues(0), "");
}

TEST(ImuSanity, LimitsFromConfigAndValidation) {
  ImuConfig cfg;
  cfg.rate = 100.0;
  cfg.accel_saturation = 80.0;
  const ImuCheckLimits lim = ImuCheckLimits::fromConfig(cfg);
  EXPECT_DOUBLE_EQ(lim.saturation.accel, 80.0);
  EXPECT_DOUBLE_EQ(lim.saturation.gyro, cfg.gyro_saturation);
  EXPECT_DOUBLE_EQ(lim.maxInterval(), 0.1);  // ten periods at 100 Hz
  EXPECT_EQ(lim.validate(), "");
  ImuCheckLimits bad;
  bad.gap.max_interval = 0.0;
  EXPECT_NE(bad.validate(), "");
  bad = ImuCheckLimits{};
  bad.saturation.gyro = -1.0;
  EXPECT_NE(bad.validate(), "");
}

TEST(ImuSanityMonitor, CountsRejectsAndRecovers) {
  ImuSanityMonitor mon;
  // Good stream, a duplicate, an out-of-order sample, a NaN, a 0.5 s gap, then good again.
  const double ts[] = {0.0, 0.005, 0.010, 0.010, 0.007, 0.015, 0.515, 0.520};
  std::vector<ImuSampleCheck> checks;
  for (double t : ts) {
    ImuSample s = at(t);
    if (t == 0.015) s.acc_B.z() = NAN;
    checks.push_back(mon.check(s));
  }
  const ImuSanityCounters& n = mon.counters();
  EXPECT_EQ(n.accepted, 5u);  // 0, 0.005, 0.010, 0.515, 0.520
  EXPECT_EQ(n.duplicate, 1u);
  EXPECT_EQ(n.out_of_order, 1u);
  EXPECT_EQ(n.non_finite, 1u);
  EXPECT_EQ(n.gaps, 1u);
  EXPECT_EQ(n.rejected(), 3u);
  EXPECT_NEAR(n.max_interval, 0.505, 1e-9);  // the gap is measured from the last good sample
  EXPECT_TRUE(checks[6].has(kImuGap));
  EXPECT_EQ(checks[7].issues, 0u);  // recovered
  ASSERT_TRUE(mon.lastAccepted().has_value());
  EXPECT_DOUBLE_EQ(mon.lastAccepted()->t, 0.520);
}

}  // namespace
}  // namespace lion
