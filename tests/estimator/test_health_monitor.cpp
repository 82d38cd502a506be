// HealthMonitor and the run verdict: closed-form stretches, and the estimator on streams a
// user can hand it by mistake (IMU only, lidar only, a turning start, a 2 Hz lidar).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lidar/synthetic_scene.h"
#include "lion/estimator/estimator.h"
#include "lion/estimator/health_monitor.h"
#include "lion/estimator/input_guard.h"
#include "lion/estimator/run_verdict.h"

namespace lion {
namespace {

TEST(HealthMonitor, DeadReckoningStretchesAndImplausibleMotion) {
  HealthConfig c;
  c.max_dead_reckoning = 3.0;
  c.max_speed = 10.0;
  c.max_acceleration = 20.0;
  HealthMonitor m(c);
  m.start(0.0);
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(m.keyframe(0.1 * k, true, Vec3(1.0, 0.0, 0.0)), "");
  // Lidar lost from t = 1.0 to 5.0 (4 s), then back.
  for (int k = 11; k <= 49; ++k) m.keyframe(0.1 * k, false, Vec3(1.0, 0.0, 0.0));
  EXPECT_TRUE(m.deadReckoning(4.5));
  EXPECT_NEAR(m.withoutLidar(4.5), 3.5, 1e-9);
  m.keyframe(5.0, true, Vec3(1.0, 0.0, 0.0));
  EXPECT_FALSE(m.deadReckoning(5.05));
  // A jump of 5 m/s in 0.1 s: 50 m/s^2.
  EXPECT_NE(m.keyframe(5.1, true, Vec3(6.0, 0.0, 0.0)).find("acceleration"), std::string::npos);
  EXPECT_NE(m.keyframe(5.2, true, Vec3(12.0, 0.0, 0.0)).find("speed"), std::string::npos);
  const HealthTotals t = m.finish(5.2);
  EXPECT_EQ(t.dead_reckoning_episodes, 1u);
  EXPECT_NEAR(t.longest_without_lidar, 4.0, 1e-9);
  EXPECT_NEAR(t.time_without_lidar, 4.0, 1e-9);
  EXPECT_EQ(t.implausible_motion, 2u);
  EXPECT_NEAR(t.max_speed, 12.0, 1e-12);
}

TEST(HealthMonitor, StarvationCountsOncePerInterval) {
  HealthConfig c;
  c.max_keyframe_interval = 2.0;
  HealthMonitor m(c);
  m.start(0.0);
  EXPECT_FALSE(m.starving(1.5));
  EXPECT_TRUE(m.starving(2.5));
  EXPECT_TRUE(m.starving(3.0));
  m.keyframe(3.1, true, Vec3::Zero());
  EXPECT_FALSE(m.starving(3.2));
  EXPECT_EQ(m.totals().starvation_episodes, 1u);
}

TEST(RunVerdict, OkWarnError) {
  HealthConfig c;
  EstimatorSummary s;
  s.initialized = true;
  s.keyframes = 1000;
  s.health.longest_without_lidar = 0.2;
  EXPECT_EQ(judgeRun(s, c).level, HealthState::kOk);
  EXPECT_NE(judgeRun(s, c).text.find("100.0 % of 1000 keyframes"), std::string::npos);
  s.moving_start = true;
  EXPECT_EQ(judgeRun(s, c).level, HealthState::kWarn);
  s.health.dead_reckoning_episodes = 1;
  s.health.time_without_lidar = 237.0;
  s.health.longest_without_lidar = 237.0;
  const RunVerdict v = judgeRun(s, c);
  EXPECT_EQ(v.level, HealthState::kError);
  EXPECT_NE(v.text.find("237.0 s without a lidar factor"), std::string::npos) << v.text;
  EXPECT_NE(v.text.find("initialized while moving"), std::string::npos) << v.text;
  // Implausible motion: a glitch on 5 of 1000 keyframes is a WARN, on 20 an ERROR.
  EstimatorSummary m;
  m.initialized = true;
  m.keyframes = 1000;
  m.health.implausible_motion = 5;
  EXPECT_EQ(judgeRun(m, c).level, HealthState::kWarn);
  m.health.implausible_motion = 20;
  EXPECT_EQ(judgeRun(m, c).level, HealthState::kError);
  EstimatorSummary none;
  none.no_imu = true;
  EXPECT_EQ(judgeRun(none, c).level, HealthState::kError);
}

ImuSample staticImu(double t, const Vec3& omega = Vec3::Zero()) {
  ImuSample s;
  s.t = t;
  s.acc_B = Vec3(0.0, 0.0, 9.81);
  s.omega_B = omega;
  return s;
}

/// Callbacks that keep every health report.
EstimatorCallbacks recordHealth(std::vector<HealthOutput>& health) {
  EstimatorCallbacks cb;
  cb.on_health = [&health](const HealthOutput& h) { health.push_back(h); };
  return cb;
}

TEST(EstimatorHealth, ImuOnlyStreamIsDeadReckoningError) {
  // A recording whose lidar never arrives: the IMU-rate output is dead reckoning, and the
  // health and the verdict say so (not "OK").
  LionConfig config;
  std::vector<HealthOutput> health;
  Estimator est(config, EstimatorMethod::kLion, recordHealth(health));
  for (int i = 0; i <= 200 * 20; ++i) est.addImu(staticImu(100.0 + i / 200.0));
  est.finish();
  const EstimatorSummary s = est.summary();
  EXPECT_TRUE(s.initialized);
  EXPECT_EQ(s.final_state, HealthState::kError);
  ASSERT_FALSE(health.empty());
  EXPECT_EQ(health.back().event, HealthEvent::kDeadReckoning);
  const RunVerdict v = judgeRun(s, config.health);
  EXPECT_EQ(v.level, HealthState::kError) << v.text;
  EXPECT_GT(s.health.longest_without_lidar, 18.0);
}

TEST(EstimatorHealth, LionWithoutImuStopsWithAnError) {
  LionConfig config;
  std::vector<HealthOutput> health;
  Estimator est(config, EstimatorMethod::kLion, recordHealth(health));
  const LidarScan scan = test::roomScan(Pose::Identity(), 0.0, 6000, 5);
  for (int k = 0; k < 120; ++k) {
    LidarScan s = scan;
    s.stamp = 100.0 + 0.1 * k;
    est.addLidar(s);
  }
  est.finish();
  const EstimatorSummary s = est.summary();
  EXPECT_TRUE(s.no_imu);
  EXPECT_EQ(s.scans_dropped_no_imu, 120u);
  EXPECT_EQ(s.final_state, HealthState::kError);
  // One health report of the missing IMU, not one per scan.
  std::size_t no_imu_reports = 0;
  for (const HealthOutput& h : health) no_imu_reports += h.event == HealthEvent::kNoImu;
  EXPECT_EQ(no_imu_reports, 1u);
  EXPECT_EQ(judgeRun(s, config.health).level, HealthState::kError);
}

TEST(EstimatorHealth, LateImuStartsLion) {
  // 8 s of lidar before the IMU starts: the early scans are dropped, LION then runs.
  LionConfig config;
  Estimator est(config, EstimatorMethod::kLion, {});
  const LidarScan scan = test::roomScan(Pose::Identity(), 0.0, 6000, 5);
  for (int k = 0; k < 200; ++k) {
    const double t = 100.0 + 0.1 * k;
    if (t >= 108.0) {
      for (int i = 0; i < 20; ++i) est.addImu(staticImu(t - 0.1 + 0.005 * (i + 1)));
    }
    LidarScan s = scan;
    s.stamp = t;
    est.addLidar(s);
  }
  est.finish();
  const EstimatorSummary s = est.summary();
  EXPECT_FALSE(s.no_imu);
  EXPECT_TRUE(s.initialized);
  EXPECT_GT(s.scans_dropped_no_imu, 50u);
  EXPECT_GT(s.keyframes, 80u);
}

TEST(EstimatorHealth, SteadyTurnAtStartIsReported) {
  // 0.03 rad/s of yaw with no noise: a small rate spread, like a bias, but above
  // init.max_gyro_bias: the health and the verdict warn (a 0.01 rad/s bias does not).
  LionConfig config;
  std::vector<HealthOutput> health;
  Estimator est(config, EstimatorMethod::kLion, recordHealth(health));
  for (int i = 0; i <= 400; ++i) est.addImu(staticImu(100.0 + i / 200.0, Vec3(0.0, 0.0, 0.03)));
  est.finish();
  EXPECT_TRUE(est.summary().initialized);
  EXPECT_TRUE(est.summary().init_large_gyro_mean);
  bool warned = false;
  for (const HealthOutput& h : health) warned |= h.event == HealthEvent::kInitializedWhileMoving;
  EXPECT_TRUE(warned);
  EstimatorSummary s = est.summary();
  s.health = HealthTotals{};  // the IMU-only stream's dead reckoning aside
  s.keyframes = 100;
  EXPECT_NE(judgeRun(s, config.health).text.find("was it turning"), std::string::npos);

  Estimator small(config, EstimatorMethod::kLion, {});
  for (int i = 0; i <= 400; ++i) small.addImu(staticImu(100.0 + i / 200.0, Vec3(0.0, 0.0, 0.01)));
  EXPECT_FALSE(small.summary().init_large_gyro_mean);
}

TEST(StreamGuardLearning, TwoHertzLidarIsNotAGapEveryScan) {
  StreamGuard g = StreamGuard::learning("lidar", 0.25, 2.5);
  for (int k = 0; k < 40; ++k) g.check(100.0 + 0.5 * k, true);
  EXPECT_EQ(g.stats().gaps, 0u);
  EXPECT_NEAR(g.stats().period, 0.5, 1e-9);
  EXPECT_NEAR(g.gapThreshold(), 1.25, 1e-9);
  g.check(100.0 + 0.5 * 39 + 2.0, true);  // a 2 s gap
  EXPECT_EQ(g.stats().gaps, 1u);
  EXPECT_TRUE(g.stats().in_gap);
  // A 10 Hz stream keeps the 0.25 s floor.
  StreamGuard f = StreamGuard::learning("lidar", 0.25, 2.5);
  for (int k = 0; k < 40; ++k) f.check(0.1 * k, true);
  EXPECT_NEAR(f.gapThreshold(), 0.25, 1e-9);
  f.check(0.1 * 39 + 0.3, true);
  EXPECT_EQ(f.stats().gaps, 1u);
}

}  // namespace
}  // namespace lion
