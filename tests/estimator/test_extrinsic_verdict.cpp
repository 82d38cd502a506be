// judgeExtrinsic: the per-axis observed / not observed rule and the calibrated extrinsic
// that keeps the configured value on the axes not observed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lion/core/so3.h"
#include "lion/estimator/extrinsic_verdict.h"

namespace lion {
namespace {

Pose pose(const Vec3& phi, const Vec3& t) {
  Pose T = Pose::Identity();
  T.linear() = expSO3(phi);
  T.translation() = t;
  return T;
}

TEST(ExtrinsicVerdict, ObservedWhenTheSigmaIsWellBelowThePriorAndTheBound) {
  ExtrinsicsConfig c;  // prior 0.2 m, 0.0873 rad
  Vec6 sigma;
  //       rx: 0.1 x prior   ry: 0.6 x prior  rz: 0.3 x prior but 1.4 deg   tx: 1 cm  ty: 4 cm  tz: 0.19 m
  sigma << 0.00873, 0.0524, 0.025, 0.01, 0.04, 0.19;
  const ExtrinsicVerdict v = judgeExtrinsic(Pose::Identity(), Pose::Identity(), sigma, c);
  EXPECT_TRUE(v.observed[0]);
  EXPECT_FALSE(v.observed[1]);  // above half the prior
  EXPECT_FALSE(v.observed[2]);  // above the 1 deg bound
  EXPECT_TRUE(v.observed[3]);
  EXPECT_FALSE(v.observed[4]);  // below half the prior, above the 3 cm bound
  EXPECT_FALSE(v.observed[5]);
  EXPECT_STREQ(v.word(0), "observed");
  EXPECT_STREQ(v.word(5), "not observed");
  EXPECT_TRUE(v.anyObserved());
  EXPECT_FALSE(v.allObserved());
  // A smaller prior makes the same sigma the prior's, not the data's.
  c.prior_sigma_translation = 0.015;
  EXPECT_FALSE(judgeExtrinsic(Pose::Identity(), Pose::Identity(), sigma, c).observed[3]);
}

TEST(ExtrinsicVerdict, NanSigmaIsNotObserved) {
  const Vec6 sigma = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
  const ExtrinsicVerdict v = judgeExtrinsic(Pose::Identity(), pose(Vec3(0.1, 0, 0), Vec3(1, 2, 3)), sigma, {});
  EXPECT_FALSE(v.anyObserved());
  EXPECT_TRUE(v.calibrated.isApprox(Pose::Identity(), 1e-12));
}

TEST(ExtrinsicVerdict, CalibratedKeepsTheConfiguredValueOnAxesNotObserved) {
  const Pose configured = pose(Vec3(0.0, 0.0, 0.5), Vec3(0.1, 0.2, 0.3));
  const Vec3 phi(0.01, -0.02, 0.03), rho(0.05, -0.04, 0.07);
  Pose estimate = configured;
  estimate.linear() = configured.linear() * expSO3(phi);
  estimate.translation() += rho;
  Vec6 sigma;
  sigma << 0.001, 0.5, 0.001, 0.005, 0.005, 0.5;  // ry and tz not observed
  const ExtrinsicVerdict v = judgeExtrinsic(configured, estimate, sigma, {});
  EXPECT_NEAR(v.calibrated.translation().x(), 0.15, 1e-12);
  EXPECT_NEAR(v.calibrated.translation().y(), 0.16, 1e-12);
  EXPECT_NEAR(v.calibrated.translation().z(), 0.3, 1e-12);  // configured
  const Vec3 kept = logSO3(configured.linear().transpose() * v.calibrated.linear());
  EXPECT_NEAR(kept(0), phi(0), 1e-9);
  EXPECT_NEAR(kept(1), 0.0, 1e-9);  // configured
  EXPECT_NEAR(kept(2), phi(2), 1e-9);
  // --force: every axis from the estimate, the verdicts unchanged.
  const ExtrinsicVerdict f = judgeExtrinsic(configured, estimate, sigma, {}, {}, true);
  EXPECT_TRUE(f.calibrated.isApprox(estimate, 1e-9));
  EXPECT_EQ(f.observed, v.observed);
}

TEST(ExtrinsicVerdict, CalibrationRunSettings) {
  LionConfig c;
  configureCalibrationRun(c);
  EXPECT_TRUE(c.extrinsics.estimate_online);
  EXPECT_EQ(c.frontend.registration, FrontendRegistration::kScanToScan);
  EXPECT_EQ(c.long_baseline.keyframes, 10);
  c.long_baseline.keyframes = 5;  // a configured link length is kept
  configureCalibrationRun(c);
  EXPECT_EQ(c.long_baseline.keyframes, 5);
}

}  // namespace
}  // namespace lion
