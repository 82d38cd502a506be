#include "lion/sim/imu_model.h"

#include "lion/config/sensor_config.h"

#include <algorithm>
#include <cmath>

namespace lion::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

ImuSample idealFromState(const TrajectoryState& s, double t, double gravity) {
  ImuSample imu;
  imu.t = t;
  imu.acc_B = s.T_W_B.linear().transpose() * (s.a_W - Vec3(0.0, 0.0, -gravity));
  imu.omega_B = s.omega_B;
  return imu;
}

/// I + diag(scale) + off-diagonal misalignment, drawn from rng (9 draws in a fixed order).
Mat3 drawGain(Rng& rng, double scale_sigma_ppm, double misalignment_sigma_mrad) {
  Mat3 K = Mat3::Identity();
  for (int i = 0; i < 3; ++i) K(i, i) += rng.normal(scale_sigma_ppm * 1e-6);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) K(i, j) = rng.normal(misalignment_sigma_mrad * 1e-3);
    }
  }
  return K;
}

/// The reading in the configured output unit (output_unit g: specific force / standard gravity,
/// as the Livox Mid-360's built-in IMU reports it).
ImuSample inOutputUnit(ImuSample imu, const ImuModelConfig& c) {
  if (c.output_unit == "g") imu.acc_B /= kStandardGravity;
  return imu;
}

}  // namespace

std::string ImuModelConfig::validate() const {
  if (!initial_accel_bias.empty() && initial_accel_bias.size() != 3) return "initial_accel_bias needs 3 numbers (or none)";
  if (!initial_gyro_bias.empty() && initial_gyro_bias.size() != 3) return "initial_gyro_bias needs 3 numbers (or none)";
  if (stamp_quantum > 0.0 && !(stamp_quantum < 1.0 / rate))
    return "stamp_quantum must be shorter than the sample period 1 / rate (else two samples share a stamp)";
  const double internal_rate = rate * vibration_oversampling;
  for (double f : vibration_frequencies) {
    if (!(f > 0.0) || !(f < 0.45 * internal_rate))
      return "vibration_frequencies must be in (0, 0.45 * rate * vibration_oversampling) Hz";
  }
  for (double r : vibration_accel_rms) if (r < 0.0) return "vibration_accel_rms must be >= 0";
  for (double r : vibration_gyro_rms) if (r < 0.0) return "vibration_gyro_rms must be >= 0";
  return "";
}

ImuSample idealImu(const SplineTrajectory& trajectory, double t, double gravity) {
  return idealFromState(trajectory.evaluate(t), t, gravity);
}

ImuModel::ImuModel(const ImuModelConfig& config, std::uint64_t seed)
    : config_(config),
      rng_(deriveSeed(seed, "imu")),
      gm_rng_(deriveSeed(seed, "imu-bias-instability")),
      vib_rng_(deriveSeed(seed, "imu-vibration")) {
  if (config_.noiseless) return;
  for (int i = 0; i < 3; ++i) {
    b_a_[i] = config_.initial_accel_bias.empty() ? rng_.normal(config_.initial_accel_bias_sigma)
                                                 : config_.initial_accel_bias[static_cast<std::size_t>(i)];
    b_g_[i] = config_.initial_gyro_bias.empty() ? rng_.normal(config_.initial_gyro_bias_sigma)
                                                : config_.initial_gyro_bias[static_cast<std::size_t>(i)];
  }
  // imu-scale-misalignment: drawn once per run.
  gain_on_ = config_.gyro_scale_factor_sigma > 0.0 || config_.accel_scale_factor_sigma > 0.0 ||
             config_.gyro_misalignment_sigma > 0.0 || config_.accel_misalignment_sigma > 0.0;
  if (gain_on_) {
    Rng rng(deriveSeed(seed, "imu-scale-misalignment"));
    gain_a_ = drawGain(rng, config_.accel_scale_factor_sigma, config_.accel_misalignment_sigma);
    gain_g_ = drawGain(rng, config_.gyro_scale_factor_sigma, config_.gyro_misalignment_sigma);
  }
  // imu-bias-instability: stationary start.
  gm_on_ = config_.gyro_bias_instability > 0.0 || config_.accel_bias_instability > 0.0;
  if (gm_on_) {
    const double dt = 1.0 / config_.rate;
    phi_a_ = std::exp(-dt / config_.accel_bias_correlation_time);
    phi_g_ = std::exp(-dt / config_.gyro_bias_correlation_time);
    for (int i = 0; i < 3; ++i) {
      gm_a_[i] = gm_rng_.normal(config_.accel_bias_instability);
      gm_g_[i] = gm_rng_.normal(config_.gyro_bias_instability);
    }
  }
  // imu-temperature-drift: coefficients drawn once per run.
  temp_on_ = config_.temperature_rise > 0.0 &&
             (config_.gyro_temperature_coefficient_sigma > 0.0 || config_.accel_temperature_coefficient_sigma > 0.0);
  if (temp_on_) {
    Rng rng(deriveSeed(seed, "imu-temperature-drift"));
    for (int i = 0; i < 3; ++i) k_a_[i] = rng.normal(config_.accel_temperature_coefficient_sigma);
    for (int i = 0; i < 3; ++i) k_g_[i] = rng.normal(config_.gyro_temperature_coefficient_sigma);
  }
  // imu-vibration: resonator coefficients and the input gains that give the configured rms.
  double max_rms = 0.0;
  for (double r : config_.vibration_accel_rms) max_rms = std::max(max_rms, r);
  for (double r : config_.vibration_gyro_rms) max_rms = std::max(max_rms, r);
  vib_on_ = max_rms > 0.0 && !config_.vibration_frequencies.empty();
  if (vib_on_) {
    const double fs = config_.rate * config_.vibration_oversampling;
    const std::size_t n_res = config_.vibration_frequencies.size();
    const double Q = 1.0 / (2.0 * config_.vibration_damping);
    std::vector<double> energy(n_res, 0.0);
    for (std::size_t j = 0; j < n_res; ++j) {
      // Band-pass biquad, constant 0 dB peak gain (bilinear transform, prewarped at f):
      // zeros at z = +1 and z = -1, so the cascade of two has a double zero at DC and the
      // vibration's displacement (its double sum) is stationary and zero mean.
      const double w0 = 2.0 * kPi * config_.vibration_frequencies[j] / fs;
      const double alpha = std::sin(w0) / (2.0 * Q);
      const double a0 = 1.0 + alpha;
      Biquad b;
      b.b0 = alpha / a0;
      b.b2 = -alpha / a0;
      b.a1 = -2.0 * std::cos(w0) / a0;
      b.a2 = (1.0 - alpha) / a0;
      vib_filter_.push_back(b);
      // Energy of the cascade's impulse response (= output variance for unit white input).
      double s[4] = {0, 0, 0, 0}, e = 0.0, peak = 0.0;
      for (long k = 0; k < 20000000; ++k) {
        const double x = k == 0 ? 1.0 : 0.0;
        const double y1 = b.b0 * x + s[0];
        s[0] = -b.a1 * y1 + s[1];
        s[1] = b.b2 * x - b.a2 * y1;
        const double y2 = b.b0 * y1 + s[2];
        s[2] = -b.a1 * y2 + s[3];
        s[3] = b.b2 * y1 - b.a2 * y2;
        e += y2 * y2;
        peak = std::max(peak, std::abs(y2));
        if (k > 100 && std::abs(s[0]) + std::abs(s[1]) + std::abs(s[2]) + std::abs(s[3]) < 1e-12 * peak) break;
      }
      energy[j] = e;
    }
    vib_gain_.assign(6 * n_res, 0.0);
    vib_state_.assign(6 * n_res * 4, 0.0);
    for (int c = 0; c < 6; ++c) {
      const double rms = c < 3 ? config_.vibration_accel_rms[static_cast<std::size_t>(c)]
                               : config_.vibration_gyro_rms[static_cast<std::size_t>(c - 3)];
      for (std::size_t j = 0; j < n_res; ++j)
        vib_gain_[static_cast<std::size_t>(c) * n_res + j] = rms / std::sqrt(static_cast<double>(n_res) * energy[j]);
    }
    vib_lpf_alpha_ = 1.0 - std::exp(-2.0 * kPi * config_.vibration_bandwidth / fs);
  }
  // imu-clock: the phase of the host's read grid.
  clock_on_ = config_.clock_offset != 0.0 || config_.stamp_quantum > 0.0;
  if (clock_on_ && config_.stamp_quantum > 0.0) {
    Rng rng(deriveSeed(seed, "imu-clock"));
    clock_phase_ = rng.uniform(0.0, config_.stamp_quantum);
  }
}

double ImuModel::stamp(double t) const {
  if (!clock_on_) return t;
  const double t_read = t + config_.clock_offset;
  if (!(config_.stamp_quantum > 0.0)) return t_read;
  const double q = config_.stamp_quantum;
  return clock_phase_ + q * std::ceil((t_read - clock_phase_) / q);
}

double ImuModel::temperatureRise(double t) const {
  if (!started_ || t < t0_) return 0.0;
  return config_.temperature_rise * (1.0 - std::exp(-(t - t0_) / config_.temperature_time_constant));
}

void ImuModel::stepVibration(double speed) {
  const std::size_t n_res = vib_filter_.size();
  const double scale = speed / config_.vibration_reference_speed;
  const bool excited = scale > 0.0;
  double state_sum = 0.0;
  for (int step = 0; step < config_.vibration_oversampling; ++step) {
    for (std::size_t c = 0; c < 6; ++c) {
      if (vib_gain_[c * n_res] == 0.0) continue;  // channel off: no draws
      double raw = 0.0;
      for (std::size_t j = 0; j < n_res; ++j) {
        const Biquad& b = vib_filter_[j];
        double* s = &vib_state_[(c * n_res + j) * 4];
        const double x = excited ? vib_gain_[c * n_res + j] * scale * vib_rng_.normal() : 0.0;
        const double y1 = b.b0 * x + s[0];
        s[0] = -b.a1 * y1 + s[1];
        s[1] = b.b2 * x - b.a2 * y1;
        const double y2 = b.b0 * y1 + s[2];
        s[2] = -b.a1 * y2 + s[3];
        s[3] = b.b2 * y1 - b.a2 * y2;
        raw += y2;
      }
      vib_lpf_[c] += vib_lpf_alpha_ * (raw - vib_lpf_[c]);
    }
  }
  for (double s : vib_state_) state_sum += std::abs(s);
  if (!excited && state_sum < 1e-30) {  // rung down at rest: exactly zero (and no denormals)
    std::fill(vib_state_.begin(), vib_state_.end(), 0.0);
    std::fill(std::begin(vib_lpf_), std::end(vib_lpf_), 0.0);
  }
  vib_a_ = Vec3(vib_lpf_[0], vib_lpf_[1], vib_lpf_[2]);
  vib_g_ = Vec3(vib_lpf_[3], vib_lpf_[4], vib_lpf_[5]);
}

ImuSample ImuModel::measure(const SplineTrajectory& trajectory, double t) {
  const TrajectoryState state = trajectory.evaluate(t);
  ImuSample imu = idealFromState(state, t, config_.gravity);
  if (config_.noiseless) return inOutputUnit(imu, config_);
  if (!started_) {
    started_ = true;
    t0_ = t;
  }
  if (vib_on_) {
    stepVibration(state.v_W.norm());
    imu.acc_B += vib_a_;
    imu.omega_B += vib_g_;
  }
  if (gain_on_) {
    imu.acc_B = (gain_a_ * imu.acc_B).eval();
    imu.omega_B = (gain_g_ * imu.omega_B).eval();
  }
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
  if (gm_on_) {
    imu.acc_B += gm_a_;
    imu.omega_B += gm_g_;
    const double qa = config_.accel_bias_instability * std::sqrt(1.0 - phi_a_ * phi_a_);
    const double qg = config_.gyro_bias_instability * std::sqrt(1.0 - phi_g_ * phi_g_);
    for (int i = 0; i < 3; ++i) {
      gm_a_[i] = phi_a_ * gm_a_[i] + gm_rng_.normal(qa);
      gm_g_[i] = phi_g_ * gm_g_[i] + gm_rng_.normal(qg);
    }
  }
  if (temp_on_) {
    const double dT = temperatureRise(t);
    imu.acc_B += k_a_ * dT;
    imu.omega_B += k_g_ * dT;
  }
  imu.t = stamp(t);
  return inOutputUnit(imu, config_);
}

}  // namespace lion::sim
