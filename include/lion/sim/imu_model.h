#pragma once
/// Simulated IMU: specific force acc_B = R_W_B^T (a_W - g_W), g_W = (0, 0, -gravity), and
/// angular rate omega_B, exact derivatives of the ground-truth spline, plus white noise and
/// bias random walk (continuous-time densities, as in config/ImuConfig: per-sample sigma =
/// density * sqrt(rate), bias step sigma = random_walk * sqrt(1 / rate)) and non-zero
/// initial biases. Defaults are those of a VN-100-class MEMS IMU (= ImuConfig defaults).
#include <string>
#include <vector>

#include "lion/config/field.h"
#include "lion/core/types.h"
#include "lion/sim/random.h"
#include "lion/sim/spline_trajectory.h"

namespace lion::sim {

struct ImuModelConfig : cfg::Section {
  double rate = 200.0;                  ///< [Hz]
  double accel_noise_density = 0.002;   ///< [m/s^2/sqrt(Hz)]
  double gyro_noise_density = 0.0002;   ///< [rad/s/sqrt(Hz)]
  double accel_random_walk = 1.0e-4;    ///< [m/s^3/sqrt(Hz)]
  double gyro_random_walk = 1.0e-5;     ///< [rad/s^2/sqrt(Hz)]
  double gravity = 9.81;                ///< [m/s^2]
  /// Initial biases: given (3 numbers) or, when empty, drawn with the sigmas below.
  std::vector<double> initial_accel_bias{};   ///< [m/s^2]
  std::vector<double> initial_gyro_bias{};    ///< [rad/s]
  double initial_accel_bias_sigma = 0.05;     ///< [m/s^2]
  double initial_gyro_bias_sigma = 0.002;     ///< [rad/s]
  bool noiseless = false;               ///< no noise, no biases (oracle tests)

  template <class V>
  void visit(V& v) {
    v("rate", rate, cfg::range(1.0, 10000.0));
    v("accel_noise_density", accel_noise_density, cfg::nonNegative());
    v("gyro_noise_density", gyro_noise_density, cfg::nonNegative());
    v("accel_random_walk", accel_random_walk, cfg::nonNegative());
    v("gyro_random_walk", gyro_random_walk, cfg::nonNegative());
    v("gravity", gravity, cfg::range(9.7, 9.9));
    v("initial_accel_bias", initial_accel_bias);
    v("initial_gyro_bias", initial_gyro_bias);
    v("initial_accel_bias_sigma", initial_accel_bias_sigma, cfg::nonNegative());
    v("initial_gyro_bias_sigma", initial_gyro_bias_sigma, cfg::nonNegative());
    v("noiseless", noiseless);
  }
  std::string validate() const;
};

/// Noise-free IMU reading of the trajectory at t (gravity g along -z of W).
ImuSample idealImu(const SplineTrajectory& trajectory, double t, double gravity);

class ImuModel {
 public:
  ImuModel(const ImuModelConfig& config, std::uint64_t seed);
  /// The reading at t (call with increasing t, one call per sample: the biases walk).
  ImuSample measure(const SplineTrajectory& trajectory, double t);
  const Vec3& accelBias() const { return b_a_; }
  const Vec3& gyroBias() const { return b_g_; }

 private:
  ImuModelConfig config_;
  Rng rng_;
  Vec3 b_a_ = Vec3::Zero(), b_g_ = Vec3::Zero();
};

}  // namespace lion::sim
