// The supervisor's switching logic on synthetic sources: start, failure hand-over,
// kappa hysteresis, hold times, continuity at a switch, timeouts, all sources failing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lion/config/lion_config.h"
#include "lion/core/se3.h"
#include "lion/hero/supervisor.h"

namespace lion::hero {
namespace {

constexpr double kDt = 0.005;  // IMU rate

/// The true pose on a curving path (1 m/s, turning 0.2 rad/s, gentle climb).
Pose truePose(double t) {
  const double yaw = 0.2 * t;
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  T.translation() = Vec3(5.0 * std::sin(yaw), 5.0 * (1.0 - std::cos(yaw)), 0.01 * t);
  return T;
}

/// A source sees the truth in its own world frame (its start differs).
OdometryOutput sourceOutput(double t, const Pose& T_Wsrc_W) {
  OdometryOutput o;
  o.t = t;
  o.T_W_B = T_Wsrc_W * truePose(t);
  o.health = HealthState::kOk;
  return o;
}

struct Harness {
  HeroConfig config;
  Supervisor sup;
  Pose frame_a = Pose::Identity();
  Pose frame_b = makePose(Mat3(Eigen::AngleAxisd(0.5, Vec3::UnitZ())), Vec3(5.0, -3.0, 0.2));
  std::vector<SupervisedOutput> out;
  bool a_outputs = true;
  bool b_outputs = true;

  static HeroConfig defaults() {
    HeroConfig c;
    c.min_hold = 1.0;
    c.recover_hold = 2.0;
    return c;
  }
  explicit Harness(HeroConfig c = defaults()) : config(c), sup(c) {}

  /// One IMU tick: both sources get their inputs and (if enabled) produce an output.
  void tick(double t, bool lidar = true) {
    auto& lion = sup.monitor(0);
    auto& wio = sup.monitor(1);
    lion.input(SourceInput::kImu, t);
    wio.input(SourceInput::kImu, t);
    wio.input(SourceInput::kWheel, t);
    if (lidar) lion.input(SourceInput::kLidar, t);
    if (a_outputs)
      if (auto s = sup.addOutput(0, sourceOutput(t, frame_a))) out.push_back(*s);
    if (b_outputs)
      if (auto s = sup.addOutput(1, sourceOutput(t, frame_b))) out.push_back(*s);
  }
  void run(double t0, double t1, bool lidar = true) {
    const int n = static_cast<int>(std::lround((t1 - t0) / kDt));
    for (int k = 0; k < n; ++k) tick(t0 + k * kDt, lidar);
  }
  /// Largest deviation of an output step from the true step [m].
  double maxStepError() const {
    double worst = 0.0;
    for (std::size_t k = 1; k < out.size(); ++k) {
      const Vec3 d_out = out[k].odometry.T_W_B.translation() - out[k - 1].odometry.T_W_B.translation();
      const Vec3 d_true = truePose(out[k].odometry.t).translation() - truePose(out[k - 1].odometry.t).translation();
      worst = std::max(worst, (d_out - d_true).norm());
    }
    return worst;
  }
};

TEST(Supervisor, StartsOnThePreferredSourceAndStays) {
  Harness h;
  h.run(0.0, 5.0);
  ASSERT_EQ(h.sup.switches().size(), 1u);
  EXPECT_EQ(h.sup.switches()[0].from, "");
  EXPECT_EQ(h.sup.switches()[0].to, "lion");
  EXPECT_EQ(h.sup.active(), 0);
  EXPECT_EQ(h.out.size(), 1000u);  // one output per IMU tick
  // The preferred source starts the output: it is that source's pose unchanged.
  EXPECT_LT((h.out.back().odometry.T_W_B.translation() - truePose(h.out.back().odometry.t).translation()).norm(), 1e-9);
}

TEST(Supervisor, KappaHysteresisAndHoldTimes) {
  Harness h;
  h.run(0.0, 2.0);
  h.sup.monitor(0).kappa(2.0, 12.0);   // degenerate: above kappa_high
  h.run(2.0, 3.0);
  ASSERT_EQ(h.sup.switches().size(), 2u);
  EXPECT_EQ(h.sup.switches()[1].to, "wio");
  EXPECT_NEAR(h.sup.switches()[1].t, 2.0, kDt + 1e-9);
  EXPECT_NE(h.sup.switches()[1].reason.find("kappa"), std::string::npos);
  h.sup.monitor(0).kappa(3.0, 8.5);    // between kappa_low and kappa_high: still degenerate
  h.run(3.0, 6.0);
  EXPECT_EQ(h.sup.active(), 1);
  h.sup.monitor(0).kappa(6.0, 5.0);    // below kappa_low: healthy again
  h.run(6.0, 7.99);
  EXPECT_EQ(h.sup.active(), 1) << "recover_hold (2 s) not yet over";
  h.run(7.99, 8.2);
  ASSERT_EQ(h.sup.switches().size(), 3u);
  EXPECT_EQ(h.sup.switches()[2].to, "lion");
  EXPECT_NEAR(h.sup.switches()[2].t, 8.0, kDt + 1e-9);
  EXPECT_LT(h.maxStepError(), 1e-3) << "a jump at a switch";
}

TEST(Supervisor, MinHoldDelaysTheSwitchBack) {
  HeroConfig c = Harness::defaults();
  c.recover_hold = 0.0;
  c.min_hold = 1.5;
  Harness h(c);
  h.run(0.0, 1.0);
  h.sup.monitor(0).kappa(1.0, 50.0);
  h.run(1.0, 1.2);
  h.sup.monitor(0).kappa(1.2, 2.0);  // recovers at once, but wio must be held 1.5 s
  h.run(1.2, 2.45);
  EXPECT_EQ(h.sup.active(), 1);
  h.run(2.45, 2.6);
  EXPECT_EQ(h.sup.active(), 0);
  ASSERT_EQ(h.sup.switches().size(), 3u);
  EXPECT_NEAR(h.sup.switches()[2].t, 2.5, kDt + 1e-9);
}

TEST(Supervisor, ContinuityAtSwitchesBothModes) {
  for (const HeroContinuity mode : {HeroContinuity::kYawOnly, HeroContinuity::kFull}) {
    HeroConfig c = Harness::defaults();
    c.continuity = mode;
    Harness h(c);
    h.run(0.0, 1.0);
    h.sup.monitor(0).kappa(1.0, 30.0);
    h.run(1.0, 4.0);
    h.sup.monitor(0).kappa(4.0, 3.0);
    h.run(4.0, 8.0);
    ASSERT_EQ(h.sup.switches().size(), 3u) << cfg::enumName(mode);
    EXPECT_LT(h.maxStepError(), 1e-3) << cfg::enumName(mode);
    // Both sources see the same motion, so the output stays on the true trajectory.
    const auto& last = h.out.back().odometry;
    EXPECT_LT((last.T_W_B.translation() - truePose(last.t).translation()).norm(), 1e-6) << cfg::enumName(mode);
  }
}

TEST(Supervisor, LidarTimeoutHandsOverAndComesBack) {
  Harness h;
  h.run(0.0, 3.0);
  h.run(3.0, 5.0, /*lidar=*/false);
  ASSERT_GE(h.sup.switches().size(), 2u);
  EXPECT_EQ(h.sup.switches()[1].to, "wio");
  EXPECT_NEAR(h.sup.switches()[1].t, 3.0 + h.config.lidar_timeout, 2 * kDt);
  EXPECT_NE(h.sup.switches()[1].reason.find("lidar"), std::string::npos);
  h.run(5.0, 8.0);
  ASSERT_EQ(h.sup.switches().size(), 3u);
  EXPECT_NEAR(h.sup.switches()[2].t, 5.0 + h.config.recover_hold, 2 * kDt);
  // The output never stopped: one per tick.
  for (std::size_t k = 1; k < h.out.size(); ++k)
    ASSERT_NEAR(h.out[k].odometry.t - h.out[k - 1].odometry.t, kDt, 1e-9);
  EXPECT_LT(h.maxStepError(), 1e-3);
}

TEST(Supervisor, OutputTimeoutOfTheActiveSource) {
  Harness h;
  h.run(0.0, 2.0);
  h.a_outputs = false;  // LION stops producing output
  h.run(2.0, 3.0);
  ASSERT_EQ(h.sup.switches().size(), 2u);
  EXPECT_EQ(h.sup.switches()[1].to, "wio");
  EXPECT_NE(h.sup.switches()[1].reason.find("no output"), std::string::npos);
  // The hand-over continues from the last emitted pose, with the motion made in between.
  EXPECT_LT(h.maxStepError(), 1e-3);
  EXPECT_LT((h.out.back().odometry.T_W_B.translation() - truePose(h.out.back().odometry.t).translation()).norm(), 1e-6);
}

TEST(Supervisor, AllSourcesFailingMarksTheOutput) {
  Harness h;
  h.run(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double t = 1.0 + k * kDt;
    // No inputs reach either source: both fail the IMU timeout at the same time.
    if (auto s = h.sup.addOutput(0, sourceOutput(t, h.frame_a))) h.out.push_back(*s);
    h.sup.addOutput(1, sourceOutput(t, h.frame_b));
  }
  EXPECT_EQ(h.sup.active(), 0) << "stays on the active source when no other passes";
  EXPECT_EQ(h.out.back().odometry.health, HealthState::kError);
  EXPECT_EQ(h.out.size(), 400u) << "the output does not stop";
}

TEST(Supervisor, IgnoresOutputsThatDoNotAdvance) {
  Harness h;
  h.run(0.0, 1.0);
  const std::size_t n = h.out.size();
  EXPECT_FALSE(h.sup.addOutput(0, sourceOutput(0.5, h.frame_a)).has_value());
  EXPECT_EQ(h.out.size(), n);
  EXPECT_THROW(h.sup.addOutput(7, sourceOutput(2.0, h.frame_a)), std::out_of_range);
}

TEST(Supervisor, WaitsForThePreferredSourceAtStartup) {
  HeroConfig c = Harness::defaults();
  c.startup_wait = 1.0;
  Harness h(c);
  h.a_outputs = false;
  h.run(0.0, 0.5);
  EXPECT_EQ(h.sup.active(), -1);
  h.run(0.5, 1.5);
  EXPECT_EQ(h.sup.active(), 1);
  EXPECT_NE(h.sup.switches()[0].reason.find("not ready"), std::string::npos);
}

TEST(HeroConfig, Validation) {
  LionConfig ok;
  EXPECT_NO_THROW(validateConfig(ok));
  EXPECT_THROW(loadConfigString("hero: {kappa_low: 12, kappa_high: 10}"), ConfigError);
  EXPECT_THROW(loadConfigString("hero: {sources: [lion, lion]}"), ConfigError);
  EXPECT_THROW(loadConfigString("hero: {sources: [lion, gps]}"), ConfigError);
  EXPECT_THROW(loadConfigString("hero: {continuity: sideways}"), ConfigError);
  const LionConfig c = loadConfigString("hero: {sources: [wio], recover_hold: 4}");
  ASSERT_EQ(c.hero.sources.size(), 1u);
  EXPECT_EQ(c.hero.sources[0], HeroSource::kWio);
  EXPECT_DOUBLE_EQ(c.hero.recover_hold, 4.0);
}

TEST(SourceMonitor, TestsFromConfig) {
  HeroConfig c;
  const SourceTests lion = sourceTestsFromConfig(HeroSource::kLion, c);
  EXPECT_TRUE(lion.uses_kappa);
  EXPECT_GT(lion.input_timeout[static_cast<int>(SourceInput::kLidar)], 0.0);
  const SourceTests wio = sourceTestsFromConfig(HeroSource::kWio, c);
  EXPECT_FALSE(wio.uses_kappa);
  EXPECT_GT(wio.input_timeout[static_cast<int>(SourceInput::kWheel)], 0.0);

  SourceMonitor m("lion", lion);
  EXPECT_FALSE(m.evaluate(0.0).ok);
  m.output(0.0, HealthState::kOk);
  m.input(SourceInput::kImu, 0.0);
  m.input(SourceInput::kLidar, 0.0);
  EXPECT_TRUE(m.evaluate(0.05).ok);
  m.inputFailure(SourceInput::kImu, 0.06, "accel_saturated");
  EXPECT_FALSE(m.evaluate(0.07).ok);
  m.input(SourceInput::kImu, 0.08);
  EXPECT_TRUE(m.evaluate(0.09).ok);
  m.kappa(0.1, std::nan(""));
  EXPECT_TRUE(m.degenerate()) << "a non-finite kappa counts as degenerate";
}

TEST(SourceMonitor, WheelAidedScansAreNotDegenerate) {
  SourceMonitor m("lion", sourceTestsFromConfig(HeroSource::kLion, HeroConfig{}));
  m.kappa(1.0, 25.0, /*aided=*/true);
  EXPECT_FALSE(m.degenerate()) << "the wheel factor observes the direction the scene does not";
  EXPECT_DOUBLE_EQ(m.lastKappa(), 25.0);
  m.kappa(1.1, 25.0);
  EXPECT_TRUE(m.degenerate());
  m.kappa(1.2, 8.0, /*aided=*/true);  // between the thresholds, aided: healthy at once
  EXPECT_FALSE(m.degenerate());
}

}  // namespace
}  // namespace lion::hero
