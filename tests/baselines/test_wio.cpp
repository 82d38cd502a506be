// Wheel-inertial odometry on analytic motion with exact IMU and wheel readings: straight
// line and circle (with a rotated, offset IMU), noise, wheel gaps, bad and reordered input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lion/config/yaml_io.h"
#include "wio_runner.h"

namespace lion {
namespace {

using testing::PlanarMotion;
using testing::RunOptions;
using testing::RunResult;

/// The wheel section with the wheel frame at T_B_wheel.
WheelConfig wheelAt(const Pose& T_B_wheel) {
  WheelConfig w;
  w.T_B_wheel = PoseConfig::fromPose(T_B_wheel);
  return w;
}

/// A Husky-like mounting: IMU rotated (y up, z backwards) and 0.3 m off the base origin.
Pose rotatedMount() { return makePose(expSO3(Vec3(0, 0, -M_PI / 2)) * expSO3(Vec3(M_PI / 2, 0, 0)), Vec3(0.1, -0.3, 0.5)); }

TEST(Wio, StraightLineNoiselessHasNegligibleDrift) {
  PlanarMotion m;
  WheelInertialOdometry wio(WioConfig{}, ImuConfig{}, WheelConfig{});
  const RunResult r = testing::runWio(wio, m, RunOptions{});
  std::printf("straight line: path %.1f m, max position error %.3g m, max attitude error %.3g rad\n", r.path_length,
              r.max_position_error, r.max_rotation_error);
  ASSERT_GT(r.outputs.size(), 5900u);
  EXPECT_TRUE(wio.stats().static_start);
  EXPECT_GT(r.path_length, 90.0);
  // Measured: max position error 4.9e-6 m over 102 m; attitude 4e-7 rad.
  EXPECT_LT(r.max_position_error, 1e-3);
  EXPECT_LT(r.max_rotation_error, 1e-5);
  EXPECT_EQ(r.outputs.back().health, HealthState::kOk);
}

TEST(Wio, CircleWithRotatedOffsetImuNoiseless) {
  PlanarMotion m;
  m.radius = 15.0;
  m.T_O_B = rotatedMount();
  WheelInertialOdometry wio(WioConfig{}, ImuConfig{}, wheelAt(m.T_O_B.inverse()));
  const RunResult r = testing::runWio(wio, m, RunOptions{});
  std::printf("circle: path %.1f m, max position error %.3g m, max attitude error %.3g rad\n", r.path_length,
              r.max_position_error, r.max_rotation_error);
  EXPECT_GT(r.path_length, 90.0);  // more than one full turn
  // Measured: 1.6 mm and 2.2e-5 rad over 104 m.
  EXPECT_LT(r.max_position_error, 0.02);
  EXPECT_LT(r.max_rotation_error, 5e-4);
  // The body rate is reported bias-corrected in B.
  EXPECT_NEAR(r.outputs.back().omega_B.norm(), m.wheel(r.outputs.back().t).yaw_rate, 1e-3);
  // Letting the velocity measurements correct heading and gyro bias too works as well here.
  WioConfig coupled;
  coupled.velocity_updates_heading = true;
  coupled.wheel_yaw_rate_moving = true;  // exact wheel yaw rate here
  WheelInertialOdometry wio2(coupled, ImuConfig{}, wheelAt(m.T_O_B.inverse()));
  const RunResult r2 = testing::runWio(wio2, m, RunOptions{});
  EXPECT_LT(r2.max_position_error, 0.02);
  EXPECT_LT(r2.max_rotation_error, 5e-4);
}

TEST(Wio, MovingStartIsBestEffort) {
  PlanarMotion m;
  m.speed.t_start = -10.0;  // already at speed when the data starts
  WheelInertialOdometry wio(WioConfig{}, ImuConfig{}, WheelConfig{});
  const RunResult r = testing::runWio(wio, m, RunOptions{});
  std::printf("moving start: max position error %.3g m, max attitude error %.3g rad\n", r.max_position_error,
              r.max_rotation_error);
  EXPECT_FALSE(wio.stats().static_start);
  // The wheel data removes the acceleration from the gravity estimate. Measured: 3.6e-6 m.
  EXPECT_LT(r.max_position_error, 1e-3);
}

TEST(Wio, NoisyRunsStayConsistent) {
  // IMU and wheel noise, a gyro bias: the error stays small and within the reported
  // uncertainty (normalized estimation error squared of the final position).
  PlanarMotion m;
  m.radius = 20.0;
  m.T_O_B = rotatedMount();
  ImuConfig imu;
  imu.gyro_noise_density = 0.001;
  imu.accel_noise_density = 0.01;
  imu.gyro_random_walk = 1e-5;
  imu.accel_random_walk = 1e-4;
  RunOptions o;
  o.duration = 40.0;
  o.gyro_sigma = imu.gyro_noise_density * std::sqrt(o.imu_rate);
  o.accel_sigma = imu.accel_noise_density * std::sqrt(o.imu_rate);
  o.gyro_bias = Vec3(0.002, -0.001, 0.003);
  o.speed_sigma = 0.03;
  WioConfig cfg;
  cfg.min_speed_sigma = 0.03;
  cfg.init_sigma_gyro_bias = 0.01;
  cfg.wheel_yaw_rate_moving = true;  // the wheel yaw rate has white noise only here (no slip)
  const int runs = 6;
  int within_3sigma = 0;
  double worst = 0.0;
  for (int k = 0; k < runs; ++k) {
    o.seed = 100 + static_cast<unsigned>(k);
    WheelInertialOdometry wio(cfg, imu, wheelAt(m.T_O_B.inverse()));
    const RunResult r = testing::runWio(wio, m, o);
    worst = std::max(worst, r.final_position_error / r.path_length);
    const OdometryOutput& last = r.outputs.back();
    const Vec3 e = last.T_W_B.linear().transpose() * (r.truth.back().translation() - last.T_W_B.translation());
    const Mat3 P = last.covariance.bottomRightCorner<3, 3>();
    const double nees = e.dot(P.ldlt().solve(e));
    // The horizontal position is rank-deficient at most in z; 3 dof, chi2 99.7 % ~ 14.2.
    std::printf("noisy run %d: final error %.3f m of %.1f m, NEES %.2f\n", k, r.final_position_error, r.path_length,
                nees);
    if (nees < 14.2) ++within_3sigma;
  }
  // Measured: final errors 0.06-1.0 m (0.1-1.5 %) of the 66 m path; NEES 0.03-4.0, all
  // runs within 3 sigma (the filter is on the conservative side).
  EXPECT_LT(worst, 0.02);
  EXPECT_GE(within_3sigma, runs - 1);
}

TEST(Wio, WheelGapIsFlaggedAndRecovers) {
  PlanarMotion m;
  m.radius = 25.0;
  RunOptions o;
  o.duration = 30.0;
  o.wheel_gap_start = 10.0;
  o.wheel_gap_end = 15.0;
  WheelInertialOdometry wio(WioConfig{}, ImuConfig{}, WheelConfig{});
  const RunResult r = testing::runWio(wio, m, o);
  std::printf("wheel gap: max position error %.3g m\n", r.max_position_error);
  bool warned_in_gap = false, ok_after = false;
  for (const auto& out : r.outputs) {
    if (out.t > 11.0 && out.t < 15.0 && out.health == HealthState::kWarn) warned_in_gap = true;
    if (out.t > 16.0) ok_after = out.health == HealthState::kOk;
  }
  EXPECT_TRUE(warned_in_gap);
  EXPECT_TRUE(ok_after);
  // IMU and the constraints carry it through 5 s. Measured: 0.24 mm.
  EXPECT_LT(r.max_position_error, 0.01);
}

TEST(Wio, BadAndReorderedInputIsDroppedAndLogged) {
  PlanarMotion m;
  m.radius = 15.0;
  WheelInertialOdometry clean(WioConfig{}, ImuConfig{}, WheelConfig{}), wio(WioConfig{}, ImuConfig{}, WheelConfig{});
  const double dt = 0.01;
  std::size_t outputs = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * dt;
    if (i % 5 == 0) {
      clean.addWheel(m.wheel(t));
      // Wheel data arrives 30 ms late (after the IMU sample that passes it), and twice.
      if (i >= 5) {
        EXPECT_TRUE(wio.addWheel(m.wheel(t - 0.05)));
      }
    }
    clean.addImu(m.imu(t));
    if (i == 700) {
      // Out of order, repeated, non-finite: all dropped without effect.
      EXPECT_FALSE(wio.addImu(m.imu(t - 0.5)).has_value());
      ImuSample nan = m.imu(t + 0.001);
      nan.acc_B.x() = std::nan("");
      EXPECT_FALSE(wio.addImu(nan).has_value());
      WheelSample wn = m.wheel(t);
      wn.v_forward = std::numeric_limits<double>::infinity();
      EXPECT_FALSE(wio.addWheel(wn));
      EXPECT_FALSE(wio.addWheel(m.wheel(t - 5.0)));  // far too old
    }
    if (i >= 1000 && i < 1050) continue;  // a 0.5 s IMU gap
    if (wio.addImu(m.imu(t))) ++outputs;
    if (i == 700) {
      EXPECT_FALSE(wio.addImu(m.imu(t)).has_value());  // repeated stamp
    }
  }
  const WioStats& s = wio.stats();
  EXPECT_EQ(s.imu_dropped, 3u);
  EXPECT_EQ(s.wheel_dropped, 2u);
  EXPECT_EQ(s.imu_gaps, 1u);
  EXPECT_GT(outputs, 1900u);
  // Same motion as the clean run, within a few centimetres after 20 s and 30 m.
  const Vec3 d = wio.filter().state().p_W - clean.filter().state().p_W;
  std::printf("reordered input: %.3g m from the clean run, %zu replays\n", d.norm(), s.wheel_replays);
  EXPECT_GT(s.wheel_replays, 300u);
  // Measured: 4.1 mm (late wheel samples are replayed at their own stamps).
  EXPECT_LT(d.norm(), 0.02) << d.transpose();
  EXPECT_EQ(wio.health(), HealthState::kOk);
}

TEST(Wio, ConfigRoundTripAndValidation) {
  WioConfig cfg;
  cfg::readSection(YAML::Load("nhc_sigma_lateral: 0.1"), cfg);
  EXPECT_DOUBLE_EQ(cfg.nhc_sigma_lateral, 0.1);
  WheelConfig wheel;
  cfg::readSection(YAML::Load("T_B_wheel: {translation: [0.1, 0, 0]}\nspeed_scale: 1.02"), wheel);
  EXPECT_DOUBLE_EQ(wheel.T_B_wheel.toPose().translation().x(), 0.1);
  EXPECT_DOUBLE_EQ(wheel.speed_scale, 1.02);
  WioConfig bad;
  EXPECT_THROW(cfg::readSection(YAML::Load("nhc_sigma_vertical: -1"), bad), ConfigError);
  // A prediction step longer than the IMU gap threshold (max(0.05 s, 10 / imu.rate) = 0.05 s
  // at 200 Hz) is refused, naming the key.
  WioConfig long_step;
  long_step.max_imu_step = 0.06;
  try {
    WheelInertialOdometry wio(long_step, ImuConfig{}, WheelConfig{});
    ADD_FAILURE() << "max_imu_step above the gap threshold was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "wio.max_imu_step");
  }
  long_step.max_imu_step = 0.05;  // at the threshold: accepted
  EXPECT_NO_THROW(WheelInertialOdometry(long_step, ImuConfig{}, WheelConfig{}));
  WheelConfig bad_wheel;
  bad_wheel.speed_scale = 3.0;
  EXPECT_THROW(WheelInertialOdometry(WioConfig{}, ImuConfig{}, bad_wheel), ConfigError);
}

}  // namespace
}  // namespace lion
