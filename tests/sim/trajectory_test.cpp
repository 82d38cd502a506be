// Ground-truth trajectory and IMU oracles: analytic derivatives vs finite differences,
// noiseless IMU integrated back to the trajectory, robot-motion realism.
#include <gtest/gtest.h>

#include <cmath>

#include "lion/core/so3.h"
#include "lion/sim/imu_model.h"
#include "lion/sim/random.h"
#include "lion/sim/simulator.h"
#include "test_meshes.h"

namespace lion::sim {
namespace {

const Vec3 kGravity(0.0, 0.0, -9.81);

std::unique_ptr<Simulator> noiselessRoomSim(double duration) {
  Scenario s = test::roomScenario(duration);
  s.imu.noiseless = true;
  SimulatorOptions o;
  o.seed = 7;
  o.lidar = false;
  return std::make_unique<Simulator>(s, std::shared_ptr<const World>(World::fromMesh(test::bumpyRoom())), o);
}

TEST(SplineTrajectory, AnalyticDerivativesMatchFiniteDifferences) {
  Rng rng(3);
  std::vector<Vec6> c(60);
  for (auto& p : c) {
    for (int i = 0; i < 6; ++i) p[i] = rng.uniform(-1.0, 1.0) * (i < 3 ? 2.0 : 0.4);
  }
  const SplineTrajectory traj(10.0, 0.05, c);
  for (int k = 0; k < 40; ++k) {
    const double t = 10.2 + rng.uniform(0.0, 2.5);
    const double h = 1e-5;
    Vec6 v, d1, d2, vp, vm, d1p, d1m, tmp;
    traj.channels(t, v, d1, d2);
    traj.channels(t + h, vp, d1p, tmp);
    traj.channels(t - h, vm, d1m, tmp);
    EXPECT_LT(((vp - vm) / (2 * h) - d1).norm(), 1e-5 * (1.0 + d1.norm()));
    EXPECT_LT(((d1p - d1m) / (2 * h) - d2).norm(), 1e-4 * (1.0 + d2.norm()));
    // Body rate from the Euler rates equals the rotation's finite difference.
    const TrajectoryState s = traj.evaluate(t);
    const Vec3 w_fd = logSO3(traj.pose(t - h).linear().transpose() * traj.pose(t + h).linear()) / (2 * h);
    EXPECT_LT((w_fd - s.omega_B).norm(), 1e-5 * (1.0 + s.omega_B.norm()));
  }
}

TEST(SplineTrajectory, AccelerationIsContinuousAcrossKnots) {
  Rng rng(5);
  std::vector<Vec6> c(20);
  for (auto& p : c) p.setRandom();
  const SplineTrajectory traj(0.0, 0.1, c);
  for (int i = 2; i < 17; ++i) {
    const double t = 0.1 * i;
    const TrajectoryState a = traj.evaluate(t - 1e-9), b = traj.evaluate(t + 1e-9);
    EXPECT_LT((a.a_W - b.a_W).norm(), 1e-4);  // a jump would be ~ |c| / dt^2 = 100
    EXPECT_LT((a.omega_B - b.omega_B).norm(), 1e-6);
  }
}

TEST(Trajectory, StartsAtRestAtTheOriginAndDrivesLikeAHusky) {
  auto sim = noiselessRoomSim(40.0);
  const GroundTruthTrajectory& gt = sim->trajectory();
  const TrajectoryState s0 = gt.spline.evaluate(sim->startTime());
  EXPECT_LT(s0.T_W_B.translation().norm(), 1e-9);
  // Gravity-aligned W starting at the IMU: no yaw at the start.
  EXPECT_NEAR(s0.T_W_B.linear()(1, 0), 0.0, 1e-9);
  double max_speed = 0.0, max_roll_pitch = 0.0;
  for (double t = sim->startTime(); t < sim->startTime() + 2.0; t += 0.01) {
    EXPECT_LT(gt.spline.evaluate(t).v_W.norm(), 1e-12) << "not standing still at t = " << t;
  }
  for (double t = sim->startTime(); t < sim->startTime() + 40.0; t += 0.01) {
    const TrajectoryState s = gt.spline.evaluate(t);
    max_speed = std::max(max_speed, s.v_W.norm());
    const Vec3 z_B = s.T_W_B.linear().col(2);
    max_roll_pitch = std::max(max_roll_pitch, std::acos(std::min(1.0, z_B.z())));
  }
  EXPECT_GT(max_speed, 0.5);
  EXPECT_LT(max_speed, 1.6);
  EXPECT_GT(max_roll_pitch, 0.01);  // the bumpy floor tilts the robot
  EXPECT_LT(max_roll_pitch, 0.3);
  EXPECT_GT(gt.path_length, 25.0);
}

TEST(ImuModel, NoiselessReadingsAreFiniteDifferencesOfGroundTruth) {
  auto sim = noiselessRoomSim(30.0);
  const SplineTrajectory& traj = sim->trajectory().spline;
  Rng rng(11);
  for (int k = 0; k < 60; ++k) {
    const double t = sim->startTime() + rng.uniform(1.0, 29.0);
    const double h = 1e-4;
    const Vec3 p0 = traj.pose(t).translation(), pp = traj.pose(t + h).translation(), pm = traj.pose(t - h).translation();
    const Vec3 a_fd = (pp - 2.0 * p0 + pm) / (h * h);
    const Mat3 R = traj.pose(t).linear();
    const Vec3 acc_fd = R.transpose() * (a_fd - kGravity);
    const Vec3 w_fd = logSO3(traj.pose(t - h).linear().transpose() * traj.pose(t + h).linear()) / (2 * h);
    const ImuSample imu = idealImu(traj, t, 9.81);
    EXPECT_LT((imu.acc_B - acc_fd).norm(), 2e-3 * (1.0 + imu.acc_B.norm())) << "t = " << t;
    EXPECT_LT((imu.omega_B - w_fd).norm(), 1e-5 * (1.0 + imu.omega_B.norm())) << "t = " << t;
  }
}

TEST(ImuModel, NoiselessImuIntegratesBackToGroundTruth) {
  auto sim = noiselessRoomSim(30.0);
  const SplineTrajectory& traj = sim->trajectory().spline;
  std::vector<ImuSample> imu;
  sim->run({[&](const ImuSample& s) { imu.push_back(s); }, nullptr, nullptr, nullptr});
  ASSERT_GT(imu.size(), 5900u);
  const TrajectoryState s0 = traj.evaluate(imu.front().t);
  Mat3 R = s0.T_W_B.linear();
  Vec3 v = s0.v_W, p = s0.T_W_B.translation();
  double max_p_err = 0.0, max_r_err = 0.0;
  for (std::size_t k = 0; k + 1 < imu.size(); ++k) {
    const double dt = imu[k + 1].t - imu[k].t;
    const Vec3 a0 = R * imu[k].acc_B + kGravity;
    // Rotation: midpoint rate with the second-order coning term.
    const Vec3 w0 = imu[k].omega_B, w1 = imu[k + 1].omega_B;
    const Vec3 dphi = 0.5 * (w0 + w1) * dt + (dt * dt / 12.0) * w0.cross(w1);
    const Mat3 R1 = R * expSO3(dphi);
    const Vec3 a1 = R1 * imu[k + 1].acc_B + kGravity;
    p += v * dt + (2.0 * a0 + a1) * dt * dt / 6.0;
    v += 0.5 * (a0 + a1) * dt;
    R = R1;
    const Pose T = traj.pose(imu[k + 1].t);
    max_p_err = std::max(max_p_err, (p - T.translation()).norm());
    max_r_err = std::max(max_r_err, rotationAngleBetween(R, T.linear()));
  }
  EXPECT_LT(max_p_err, 0.05) << "position error of the integrated noiseless IMU over 30 s";
  EXPECT_LT(max_r_err, 2e-3);
  RecordProperty("max_position_error_m", std::to_string(max_p_err));
}

TEST(ImuModel, NoiseAndBiasesHaveTheConfiguredStatistics) {
  const SplineTrajectory still(0.0, 0.01, std::vector<Vec6>(10, Vec6::Zero()));
  ImuModelConfig c;
  c.rate = 200.0;
  ImuModel imu(c, 42);
  const Vec3 b_a = imu.accelBias(), b_g = imu.gyroBias();
  EXPECT_GT(b_a.norm(), 1e-4);  // non-zero initial biases
  EXPECT_GT(b_g.norm(), 1e-6);
  const int n = 20000;
  Vec3 sum_a = Vec3::Zero(), sum_g = Vec3::Zero();
  Eigen::Array3d sq_a = Eigen::Array3d::Zero(), sq_g = Eigen::Array3d::Zero();
  for (int k = 0; k < n; ++k) {
    const ImuSample s = imu.measure(still, k / c.rate);
    const Vec3 ea = s.acc_B - Vec3(0, 0, 9.81), eg = s.omega_B;
    sum_a += ea;
    sum_g += eg;
    sq_a += ea.array().square();
    sq_g += eg.array().square();
  }
  const Vec3 mean_a = sum_a / n, mean_g = sum_g / n;
  const double sd_a = std::sqrt((sq_a / n - mean_a.array().square()).mean());
  const double sd_g = std::sqrt((sq_g / n - mean_g.array().square()).mean());
  EXPECT_NEAR(sd_a, c.accel_noise_density * std::sqrt(c.rate), 0.05 * c.accel_noise_density * std::sqrt(c.rate));
  EXPECT_NEAR(sd_g, c.gyro_noise_density * std::sqrt(c.rate), 0.05 * c.gyro_noise_density * std::sqrt(c.rate));
  // The mean over 100 s is the initial bias plus a little random walk.
  EXPECT_LT((mean_a - b_a).norm(), 5.0 * c.accel_random_walk * std::sqrt(100.0) + 1e-3);
  EXPECT_LT((mean_g - b_g).norm(), 5.0 * c.gyro_random_walk * std::sqrt(100.0) + 1e-4);
}

}  // namespace
}  // namespace lion::sim
