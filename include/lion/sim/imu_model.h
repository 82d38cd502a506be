#pragma once
/// Simulated IMU: specific force acc_B = R_W_B^T (a_W - g_W), g_W = (0, 0, -gravity), and
/// angular rate omega_B, exact derivatives of the ground-truth spline, plus white noise and
/// bias random walk (continuous-time densities, as in config/ImuConfig: per-sample sigma =
/// density * sqrt(rate), bias step sigma = random_walk * sqrt(1 / rate)) and non-zero
/// initial biases. Defaults are those of a VN-100-class MEMS IMU (= ImuConfig defaults).
/// output_unit g reports the acceleration in g (the last step of every sample).
///
/// Field error sources (issue 17, docs/modules/sim-field.md "## IMU"), each off by default
/// (the output is then bit-identical to the model without them) and each drawing from a
/// random stream of its own (deriveSeed(seed, "<source-name>")):
///  - imu-scale-misalignment: measured = (I + S + M) * true, S diagonal scale-factor errors,
///    M off-diagonal misalignment terms, drawn once per run;
///  - imu-bias-instability: a first-order Gauss-Markov bias per axis on top of the random walk;
///  - imu-temperature-drift: bias = k * dT(t), dT(t) = temperature_rise * (1 - exp(-(t - t0) /
///    temperature_time_constant)) from the first sample t0, k drawn per run and axis;
///  - imu-vibration: body-frame resonant vibration (zero mean in position) excited in
///    proportion to the speed, simulated at rate * vibration_oversampling, low-passed with
///    the sensor's bandwidth and sampled at the IMU rate (what passes above rate / 2 aliases);
///  - imu-clock: the sample measured at true time t is stamped t + clock_offset, rounded up
///    to the host's read grid (stamp_quantum, phase drawn per run).
/// Order inside one sample: true specific force and rate (+ vibration), then the gain matrix,
/// then the random-walk bias and white noise as before, then the Gauss-Markov and
/// temperature biases.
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
  bool noiseless = false;               ///< no noise, no biases, no field source (oracle tests)
  /// Unit of the reported acceleration: mps2 (m/s^2) or g (the reading in m/s^2 divided by
  /// the standard gravity 9.80665, as the Livox Mid-360's built-in IMU and driver report it).
  /// The noise and bias keys stay in m/s^2 (the sensor's physics, before the unit).
  std::string output_unit = "mps2";

  // imu-scale-misalignment (per run)
  double gyro_scale_factor_sigma = 0.0;   ///< [ppm] per-axis gyro gain error sigma
  double accel_scale_factor_sigma = 0.0;  ///< [ppm] per-axis accelerometer gain error sigma
  double gyro_misalignment_sigma = 0.0;   ///< [mrad] sigma of each of the 6 off-diagonal gyro terms
  double accel_misalignment_sigma = 0.0;  ///< [mrad] sigma of each of the 6 off-diagonal accel terms
  // imu-bias-instability (first-order Gauss-Markov, stationary from the first sample)
  double gyro_bias_instability = 0.0;          ///< [rad/s] GM sigma per axis
  double gyro_bias_correlation_time = 300.0;   ///< [s]
  double accel_bias_instability = 0.0;         ///< [m/s^2] GM sigma per axis
  double accel_bias_correlation_time = 300.0;  ///< [s]
  // imu-temperature-drift
  double temperature_rise = 0.0;                     ///< [K] self-heating reached at the end of warm-up
  double temperature_time_constant = 300.0;          ///< [s] warm-up time constant
  double gyro_temperature_coefficient_sigma = 0.0;   ///< [rad/s/K] per-axis coefficient sigma (per run)
  double accel_temperature_coefficient_sigma = 0.0;  ///< [m/s^2/K] per-axis coefficient sigma (per run)
  // imu-vibration
  std::vector<double> vibration_accel_rms{0.0, 0.0, 0.0};  ///< [m/s^2] body x y z rms at the reference speed
  std::vector<double> vibration_gyro_rms{0.0, 0.0, 0.0};   ///< [rad/s] body x y z rms at the reference speed
  double vibration_reference_speed = 1.0;   ///< [m/s] the rms scale linearly with speed (0 at rest)
  std::vector<double> vibration_frequencies{13.0, 140.0, 290.0};  ///< [Hz] structural resonances (equal shares)
  double vibration_damping = 0.05;          ///< [-] damping ratio of each resonance
  double vibration_bandwidth = 255.0;       ///< [Hz] sensor's internal first-order low-pass (-3 dB)
  int vibration_oversampling = 10;          ///< internal rate = rate * this
  // imu-clock
  double clock_offset = 0.0;    ///< [s] constant stamp offset: stamp = true time + offset (+ quantization)
  double stamp_quantum = 0.0;   ///< [s] host read grid the stamps are rounded up to (0: none)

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
    v("output_unit", output_unit, cfg::oneOf({"mps2", "g"}), "unit of the reported acceleration: mps2 or g");
    v("gyro_scale_factor_sigma", gyro_scale_factor_sigma, cfg::range(0.0, 1.0e5), "per-axis gyro gain error sigma, drawn per run [ppm]");
    v("accel_scale_factor_sigma", accel_scale_factor_sigma, cfg::range(0.0, 1.0e5), "per-axis accelerometer gain error sigma, drawn per run [ppm]");
    v("gyro_misalignment_sigma", gyro_misalignment_sigma, cfg::range(0.0, 100.0), "sigma of each off-diagonal gyro axis term, drawn per run [mrad]");
    v("accel_misalignment_sigma", accel_misalignment_sigma, cfg::range(0.0, 100.0), "sigma of each off-diagonal accelerometer axis term, drawn per run [mrad]");
    v("gyro_bias_instability", gyro_bias_instability, cfg::nonNegative(), "Gauss-Markov gyro bias sigma per axis [rad/s]");
    v("gyro_bias_correlation_time", gyro_bias_correlation_time, cfg::positive(), "Gauss-Markov gyro bias correlation time [s]");
    v("accel_bias_instability", accel_bias_instability, cfg::nonNegative(), "Gauss-Markov accelerometer bias sigma per axis [m/s^2]");
    v("accel_bias_correlation_time", accel_bias_correlation_time, cfg::positive(), "Gauss-Markov accelerometer bias correlation time [s]");
    v("temperature_rise", temperature_rise, cfg::range(0.0, 100.0), "IMU self-heating over the run (exponential warm-up) [K]");
    v("temperature_time_constant", temperature_time_constant, cfg::positive(), "warm-up time constant [s]");
    v("gyro_temperature_coefficient_sigma", gyro_temperature_coefficient_sigma, cfg::nonNegative(), "per-axis gyro bias temperature coefficient sigma, drawn per run [rad/s/K]");
    v("accel_temperature_coefficient_sigma", accel_temperature_coefficient_sigma, cfg::nonNegative(), "per-axis accelerometer bias temperature coefficient sigma, drawn per run [m/s^2/K]");
    v("vibration_accel_rms", vibration_accel_rms, cfg::ofSize(3), "body x y z vibration rms of the specific force at the reference speed [m/s^2]");
    v("vibration_gyro_rms", vibration_gyro_rms, cfg::ofSize(3), "body x y z vibration rms of the angular rate at the reference speed [rad/s]");
    v("vibration_reference_speed", vibration_reference_speed, cfg::positive(), "speed at which the vibration has the rms above (linear in speed) [m/s]");
    v("vibration_frequencies", vibration_frequencies, cfg::any(), "structural resonances, each an equal share of the variance [Hz]");
    v("vibration_damping", vibration_damping, cfg::range(0.001, 0.7), "damping ratio of each resonance [-]");
    v("vibration_bandwidth", vibration_bandwidth, cfg::positive(), "sensor's internal first-order low-pass, -3 dB [Hz]");
    v("vibration_oversampling", vibration_oversampling, cfg::range(2, 100), "internal vibration rate = rate * this [-]");
    v("clock_offset", clock_offset, cfg::range(-1.0, 1.0), "constant offset of the IMU stamps against true time [s]");
    v("stamp_quantum", stamp_quantum, cfg::range(0.0, 1.0), "host read grid the stamps are rounded up to, 0: none [s]");
  }
  std::string validate() const;
};

/// Noise-free IMU reading of the trajectory at t (gravity g along -z of W).
ImuSample idealImu(const SplineTrajectory& trajectory, double t, double gravity);

class ImuModel {
 public:
  ImuModel(const ImuModelConfig& config, std::uint64_t seed);
  /// The reading of the motion at true time t (call with increasing t, one call per sample
  /// 1 / rate apart: the biases walk, the vibration filters step). Its stamp .t is stamp(t).
  ImuSample measure(const SplineTrajectory& trajectory, double t);
  /// The stamp of a sample measured at true time t (imu-clock; t itself when it is off).
  /// Strictly increasing in t for samples 1 / rate apart (validate() requires
  /// stamp_quantum < 1 / rate).
  double stamp(double t) const;
  /// The random-walk biases (initial value: the truth behind calibration.yaml).
  const Vec3& accelBias() const { return b_a_; }
  const Vec3& gyroBias() const { return b_g_; }

  // The field sources' per-run draws and state (tests, diagnostics).
  /// I + S + M of the accelerometer / gyro (identity when imu-scale-misalignment is off).
  const Mat3& accelGain() const { return gain_a_; }
  const Mat3& gyroGain() const { return gain_g_; }
  /// Gauss-Markov biases of the next sample.
  const Vec3& accelInstabilityBias() const { return gm_a_; }
  const Vec3& gyroInstabilityBias() const { return gm_g_; }
  /// Temperature coefficients [m/s^2/K], [rad/s/K], and the temperature rise at true time t
  /// (from the first sample; 0 before it).
  const Vec3& accelTemperatureCoefficient() const { return k_a_; }
  const Vec3& gyroTemperatureCoefficient() const { return k_g_; }
  double temperatureRise(double t) const;
  /// Phase of the host read grid in [0, stamp_quantum).
  double clockPhase() const { return clock_phase_; }
  /// The vibration (specific force, angular rate) added to the last sample.
  const Vec3& lastAccelVibration() const { return vib_a_; }
  const Vec3& lastGyroVibration() const { return vib_g_; }

 private:
  void stepVibration(double speed);

  ImuModelConfig config_;
  Rng rng_;
  Vec3 b_a_ = Vec3::Zero(), b_g_ = Vec3::Zero();
  // imu-scale-misalignment
  bool gain_on_ = false;
  Mat3 gain_a_ = Mat3::Identity(), gain_g_ = Mat3::Identity();
  // imu-bias-instability
  bool gm_on_ = false;
  Rng gm_rng_;
  Vec3 gm_a_ = Vec3::Zero(), gm_g_ = Vec3::Zero();
  double phi_a_ = 0.0, phi_g_ = 0.0;
  // imu-temperature-drift
  bool temp_on_ = false;
  Vec3 k_a_ = Vec3::Zero(), k_g_ = Vec3::Zero();
  bool started_ = false;
  double t0_ = 0.0;
  // imu-vibration: per channel (acc x y z, gyro x y z) and resonance, two cascaded band-pass
  // biquads (transposed direct form II), then a one-pole low-pass per channel.
  bool vib_on_ = false;
  Rng vib_rng_;
  struct Biquad {
    double b0 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;  // b1 = 0
  };
  std::vector<Biquad> vib_filter_;   // per resonance
  std::vector<double> vib_gain_;     // per channel * resonance: input scale at the reference speed
  std::vector<double> vib_state_;    // per channel * resonance: 4 states
  double vib_lpf_alpha_ = 1.0;
  double vib_lpf_[6] = {0, 0, 0, 0, 0, 0};
  Vec3 vib_a_ = Vec3::Zero(), vib_g_ = Vec3::Zero();
  // imu-clock
  bool clock_on_ = false;
  double clock_phase_ = 0.0;
};

}  // namespace lion::sim
