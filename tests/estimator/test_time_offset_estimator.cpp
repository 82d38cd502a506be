// TimeOffsetEstimator against a closed-form oracle: a body rotating with a known rate
// omega_B(t), its attitude integrated finely, each registration built as a scan deskewed
// with the offset applied at the time returns it (the model in time_offset_estimator.h:
// the points' mean of the deskew error over the scan's time bins).
#include "lion/estimator/time_offset_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace lion {
namespace {

using RateFn = std::function<Vec3(double)>;

/// A hand-held-like rotation rate [rad/s] in B.
Vec3 handheldRate(double t) {
  return Vec3(0.8 * std::sin(2.1 * t), 0.6 * std::cos(1.3 * t + 0.4), 0.3 + 0.5 * std::sin(0.7 * t));
}

/// R_W_B(t) by fine integration from t = 0 (0.1 ms steps, midpoint rate).
struct Attitude {
  RateFn rate;
  double dt = 1e-4;
  std::vector<Mat3> R;
  Attitude(RateFn w, double t_max) : rate(std::move(w)) {
    R.push_back(Mat3::Identity());
    for (double t = 0.0; t < t_max; t += dt) R.push_back(orthonormalize(R.back() * expSO3(rate(t + 0.5 * dt) * dt)));
  }
  Mat3 at(double t) const {
    const auto i = static_cast<std::size_t>(t / dt);
    const double rest = t - static_cast<double>(i) * dt;
    return R[i] * expSO3(rate(t - 0.5 * rest) * rest);
  }
};

struct Rig {
  Mat3 R_B_L = expSO3(Vec3(0.1, -0.2, 0.3));
  double td = 0.0;        ///< truth: t_imu = t_lidar + td
  double noise = 0.0;     ///< [rad] per axis on each registration
  Vec3 gyro_bias = Vec3::Zero();
};

/// A 0.1 s sweep ending at t: per-point times relative to a stamp at t - 0.1.
std::vector<float> sweepTimes() {
  std::vector<float> dt;
  for (int i = 0; i < 1000; ++i) dt.push_back(static_cast<float>(0.1 * i / 999.0));
  return dt;
}

/// The registered lidar attitude of a scan whose times are s (deskewed with s.applied).
Mat3 registered(const Attitude& att, const Rig& rig, const TimeOffsetEstimator::ScanTimes& s) {
  const auto R_W_L = [&](double x) { return Mat3(att.at(x) * rig.R_B_L); };
  const Mat3 ref = R_W_L(s.t + s.applied);
  Vec3 phi = Vec3::Zero();
  for (std::size_t j = 0; j < s.bins; ++j) {
    const double u = s.t - s.lag[j];
    phi += s.weight[j] * logSO3(ref.transpose() * R_W_L(u + rig.td) * R_W_L(u + s.applied).transpose() * ref);
  }
  return ref * expSO3(phi);
}

struct RunResult {
  TimeOffsetEstimate estimate;
  std::size_t solves = 0;
};

/// 20 s of 10 Hz scans; applied(k): the offset the k-th scan was deskewed with.
RunResult runOn(const Rig& rig, const std::function<double(int)>& applied, const RateFn& rate = handheldRate,
          double prior = 0.0, const std::function<bool(int)>& corrupt = {}) {
  const Attitude att(rate, 30.0);
  TimeOffsetEstimatorOptions opt;
  opt.prior = prior;
  TimeOffsetEstimator est(opt);
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  const std::vector<float> dt = sweepTimes();
  double t_imu = 0.5;
  TimeOffsetEstimator::ScanTimes prev;
  Mat3 R_prev;
  RunResult out;
  for (int k = 0; k < 200; ++k) {
    const double t = 1.0 + 0.1 * k;  // scan end, lidar clock
    for (; t_imu < t + 0.35; t_imu += 0.005) est.addGyro(t_imu, rate(t_imu) + rig.gyro_bias);
    const double o = applied(k);
    const TimeOffsetEstimator::ScanTimes s = TimeOffsetEstimator::scanTimes(dt, t - 0.1 + o, t + o, o);
    Mat3 R = registered(att, rig, s) * expSO3(rig.noise * Vec3(n01(rng), n01(rng), n01(rng)));
    if (corrupt && corrupt(k)) R = R * expSO3(Vec3(0.05, -0.03, 0.04));  // a bad registration
    if (k > 0 && est.addRotation(prev, s, R_prev.transpose() * R, rig.R_B_L)) ++out.solves;
    prev = s;
    R_prev = R;
  }
  est.solve(rig.R_B_L);
  out.estimate = est.estimate();
  return out;
}

TEST(TimeOffsetEstimator, ScanTimesBinThePointTimes) {
  std::vector<float> dt = sweepTimes();
  dt.push_back(std::numeric_limits<float>::quiet_NaN());  // ignored
  // Stamp and end in the IMU clock (shifted by the 20 ms applied), as the estimator passes them.
  const TimeOffsetEstimator::ScanTimes s = TimeOffsetEstimator::scanTimes(dt, 10.0 + 0.02, 10.1 + 0.02, 0.02);
  EXPECT_NEAR(s.t, 10.1, 1e-12);
  EXPECT_DOUBLE_EQ(s.applied, 0.02);
  ASSERT_EQ(s.bins, TimeOffsetEstimator::kTimeBins);
  double total = 0.0, mean_lag = 0.0;
  for (std::size_t j = 0; j < s.bins; ++j) {
    total += s.weight[j];
    mean_lag += s.weight[j] * s.lag[j];
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(mean_lag, 0.05, 1e-6);  // the points' mean 0.05 s before the end
  EXPECT_NEAR(s.lag[0], 0.09, 1e-3);  // the earliest bin's mean
  // No per-point times: one bin at the stamp.
  const TimeOffsetEstimator::ScanTimes flat = TimeOffsetEstimator::scanTimes(std::vector<float>(10, 0.0f), 5.0, 5.0, 0.0);
  ASSERT_EQ(flat.bins, 1u);
  EXPECT_DOUBLE_EQ(flat.lag[0], 0.0);
  EXPECT_DOUBLE_EQ(flat.weight[0], 1.0);
}

TEST(TimeOffsetEstimator, FindsTheOffsetWithTheRightOneApplied) {
  for (double td : {-0.03, 0.0, 0.02}) {
    Rig rig;
    rig.td = td;
    const TimeOffsetEstimate e = runOn(rig, [&](int) { return td; }, handheldRate, td + 0.01).estimate;
    EXPECT_TRUE(e.solved);
    EXPECT_NEAR(e.offset, td, 1e-4) << "td " << td;
    EXPECT_TRUE(e.usable);
  }
}

TEST(TimeOffsetEstimator, FindsTheOffsetFromScansDeskewedWithAWrongOne) {
  for (double td : {0.02, -0.03}) {
    for (double applied : {0.0, 0.015, -0.04}) {
      Rig rig;
      rig.td = td;
      rig.gyro_bias = Vec3(0.002, -0.001, 0.003);
      const TimeOffsetEstimate e = runOn(rig, [&](int k) { return applied + 0.002 * (k % 3); }).estimate;
      EXPECT_NEAR(e.offset, rig.td, 1e-4) << "td " << td << " applied " << applied;
      EXPECT_NEAR((e.gyro_bias - rig.gyro_bias).norm(), 0.0, 1e-4);
    }
  }
}

TEST(TimeOffsetEstimator, ItsSigmaMatchesItsErrorWithNoisyRegistrations) {
  Rig rig;
  rig.td = -0.012;
  rig.noise = 2e-4;  // 0.011 deg per axis
  const TimeOffsetEstimate e = runOn(rig, [](int) { return 0.0; }).estimate;
  EXPECT_GT(e.sigma, 0.0);
  EXPECT_LT(e.sigma, 0.001);
  EXPECT_LT(std::abs(e.offset - rig.td), 4.0 * e.sigma) << e.offset << " +- " << e.sigma;
  // A pair's residual holds two registrations' noise.
  EXPECT_NEAR(e.rotation_noise.mean(), std::sqrt(2.0) * rig.noise, 0.2 * rig.noise);
}

TEST(TimeOffsetEstimator, BadRegistrationsDoNotMoveIt) {
  Rig rig;
  rig.td = 0.025;
  rig.noise = 1e-4;
  const TimeOffsetEstimate e = runOn(rig, [](int) { return 0.0; }, handheldRate, 0.0, [](int k) { return k % 17 == 5; }).estimate;
  EXPECT_NEAR(e.offset, rig.td, 5e-4);
}

// A constant rotation rate shifts the same in time: the offset is not observed, the estimate
// stays at its prior with the prior's sigma and is not usable.
TEST(TimeOffsetEstimator, AConstantRateDoesNotObserveIt) {
  Rig rig;
  rig.td = 0.02;
  rig.noise = 1e-4;
  const RunResult r = runOn(rig, [](int) { return 0.0; }, [](double) { return Vec3(0.0, 0.0, 0.4); }, 0.005);
  EXPECT_GT(r.solves, 0u);
  EXPECT_NEAR(r.estimate.offset, 0.005, 0.005);
  EXPECT_GT(r.estimate.sigma, 0.01);
  EXPECT_FALSE(r.estimate.usable);
}

TEST(TimeOffsetEstimator, RejectsPairsItCannotUse) {
  TimeOffsetEstimator est;
  TimeOffsetEstimator::ScanTimes a, b;
  a.t = 1.0;
  b.t = 1.1;
  a.bins = b.bins = 1;
  a.weight[0] = b.weight[0] = 1.0;
  Mat3 bad = Mat3::Identity();
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(est.addRotation(a, b, bad, Mat3::Identity()));
  EXPECT_FALSE(est.addRotation(b, a, Mat3::Identity(), Mat3::Identity()));  // not in time order
  EXPECT_EQ(est.pairs(), 0u);
  // Without gyroscope readings over the pairs, solving leaves the prior.
  for (int i = 0; i < 20; ++i) est.addRotation(a, b, Mat3::Identity(), Mat3::Identity());
  est.solve(Mat3::Identity());
  EXPECT_FALSE(est.estimate().solved);
  EXPECT_EQ(est.estimate().offset, 0.0);
}

TEST(TimeOffsetEstimator, IgnoresBadReadingsAndNoPairSpansAGap) {
  TimeOffsetEstimator::ScanTimes a, b;
  a.t = 1.0;
  b.t = 1.1;
  a.bins = b.bins = 1;
  a.weight[0] = b.weight[0] = 1.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    TimeOffsetEstimator est;
    for (int i = 0; i <= 400; ++i) {
      const double t = 0.005 * i;
      est.addGyro(t, Vec3::Zero());
      est.addGyro(t + 0.0025, Vec3::Constant(nan));  // not finite: ignored
      est.addGyro(t - 0.001, Vec3::Constant(1.0));   // out of order: ignored
    }
    for (int i = 0; i < 20; ++i) est.addRotation(a, b, Mat3::Identity(), Mat3::Identity());
    est.solve(Mat3::Identity());
    ASSERT_TRUE(est.estimate().solved);
    EXPECT_TRUE(std::isfinite(est.estimate().offset));
    EXPECT_NEAR(est.estimate().gyro_bias.norm(), 0.0, 1e-9);
  }
  {
    // A 0.2 s gap in the readings over the pairs: none is used.
    TimeOffsetEstimator est;
    for (int i = 0; i <= 400; ++i) {
      const double t = 0.005 * i;
      if (t > 0.95 && t < 1.15) continue;
      est.addGyro(t, Vec3::Zero());
    }
    for (int i = 0; i < 20; ++i) est.addRotation(a, b, Mat3::Identity(), Mat3::Identity());
    est.solve(Mat3::Identity());
    EXPECT_FALSE(est.estimate().solved);
  }
}

// One lidar axis that follows another offset (as a ground robot's vibrating roll did): the
// axes disagree and the estimate is not usable; consistent axes agree.
TEST(TimeOffsetEstimator, AxesThatTellDifferentOffsetsMakeItUnusable) {
  const Attitude att(handheldRate, 30.0);
  const std::vector<float> dt = sweepTimes();
  for (const bool split : {false, true}) {
    TimeOffsetEstimator est;
    Rig rig, other;
    rig.td = 0.01;
    other.td = 0.03;
    double t_imu = 0.5;
    TimeOffsetEstimator::ScanTimes prev;
    Mat3 R_prev, R_prev_other;
    for (int k = 0; k < 200; ++k) {
      const double t = 1.0 + 0.1 * k;
      for (; t_imu < t + 0.35; t_imu += 0.005) est.addGyro(t_imu, handheldRate(t_imu));
      const TimeOffsetEstimator::ScanTimes s = TimeOffsetEstimator::scanTimes(dt, t - 0.1 + rig.td, t + rig.td, rig.td);
      const Mat3 R = registered(att, rig, s), R_other = registered(att, other, s);
      if (k > 0) {
        Vec3 phi = logSO3(R_prev.transpose() * R);
        if (split) phi.x() = logSO3(R_prev_other.transpose() * R_other).x();
        est.addRotation(prev, s, expSO3(phi), rig.R_B_L);
      }
      prev = s;
      R_prev = R;
      R_prev_other = R_other;
    }
    est.solve(rig.R_B_L);
    const TimeOffsetEstimate& e = est.estimate();
    EXPECT_EQ(e.axes_disagree, split);
    EXPECT_EQ(e.usable, !split);
    if (!split) {
      EXPECT_NEAR(e.offset, rig.td, 1e-4);
    }
  }
}

}  // namespace
}  // namespace lion
