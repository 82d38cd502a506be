#include "lion/sim/imu_model.h"

#include <cmath>

namespace lion::sim {

std::string ImuModelConfig::validate() const {
  if (!initial_accel_bias.empty() && initial_accel_bias.size() != 3) return "initial_accel_bias needs 3 numbers (or none)";
  if (!initial_gyro_bias.empty() && initial_gyro_bias.size() != 3) return "initial_gyro_bias needs 3 numbers (or none)";
  return "";
}

ImuSample idealImu(const SplineTrajectory& trajectory, double t, double gravity) {
  const TrajectoryState s = trajectory.evaluate(t);
  ImuSample imu;
  imu.t = t;
  imu.acc_B = s.T_W_B.linear().transpose() * (s.a_W - Vec3(0.0, 0.0, -gravity));
  imu.omega_B = s.omega_B;
  return imu;
}

ImuModel::ImuModel(const ImuModelConfig& config, std::uint64_t seed) : config_(config), rng_(deriveSeed(seed, "imu")) {
  if (config_.noiseless) return;
  for (int i = 0; i < 3; ++i) {
    b_a_[i] = config_.initial_accel_bias.empty() ? rng_.normal(config_.initial_accel_bias_sigma)
                                                 : config_.initial_accel_bias[static_cast<std::size_t>(i)];
    b_g_[i] = config_.initial_gyro_bias.empty() ? rng_.normal(config_.initial_gyro_bias_sigma)
                                                : config_.initial_gyro_bias[static_cast<std::size_t>(i)];
  }
}

ImuSample ImuModel::measure(const SplineTrajectory& trajectory, double t) {
  ImuSample imu = idealImu(trajectory, t, config_.gravity);
  if (config_.noiseless) return imu;
  const double sq_rate = std::sqrt(config_.rate);
  const double sq_dt = 1.0 / sq_rate;
  for (int i = 0; i < 3; ++i) {
    imu.acc_B[i] += b_a_[i] + rng_.normal(config_.accel_noise_density * sq_rate);
    imu.omega_B[i] += b_g_[i] + rng_.normal(config_.gyro_noise_density * sq_rate);
  }
  for (int i = 0; i < 3; ++i) {
    b_a_[i] += rng_.normal(config_.accel_random_walk * sq_dt);
    b_g_[i] += rng_.normal(config_.gyro_random_walk * sq_dt);
  }
  return imu;
}

}  // namespace lion::sim
