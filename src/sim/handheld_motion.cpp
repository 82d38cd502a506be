#include "lion/sim/handheld_motion.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "lion/sim/random.h"
#include "lion/sim/world.h"

namespace lion::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kFloorStride = 5;  ///< floor sampled every 5 planar samples (20 Hz)

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

double catmullRom(double a, double b, double c, double d, double u) {
  return b + 0.5 * u * (c - a + u * (2.0 * a - 5.0 * b + 4.0 * c - d + u * (3.0 * (b - c) + d - a)));
}

/// A there-and-back excursion: amplitude * sin^2(pi (t - t0) / duration) on [t0, t0 + duration].
struct Excursion {
  double t0 = 0.0, duration = 1.0, amplitude = 0.0;
  double eval(double t) const {
    if (t <= t0 || t >= t0 + duration) return 0.0;
    const double s = std::sin(kPi * (t - t0) / duration);
    return amplitude * s * s;
  }
};

/// Two sines in [3, 8] Hz, amplitudes 0.6 and 0.4.
struct Tremor {
  std::array<double, 2> f{}, phase{};
  double eval(double t) const {
    return 0.6 * std::sin(2.0 * kPi * f[0] * t + phase[0]) + 0.4 * std::sin(2.0 * kPi * f[1] * t + phase[1]);
  }
};

Tremor makeTremor(Rng& rng) {
  Tremor tr;
  for (std::size_t i = 0; i < 2; ++i) {
    tr.f[i] = rng.uniform(3.0, 8.0);
    tr.phase[i] = rng.uniform(0.0, 2.0 * kPi);
  }
  return tr;
}

/// The calibration wave (HandheldConfig::wave_*): roll, pitch, yaw [rad] and height [m] at time t.
struct Wave {
  double roll = 0.0, pitch = 0.0, yaw = 0.0, height = 0.0;
};

Wave calibrationWave(const HandheldConfig& h, double t) {
  const double w = 2.0 * kPi / h.wave_period;
  return {h.wave_roll * std::sin(w * t), h.wave_pitch * std::sin(w * t / 1.37 + 1.0),
          h.wave_yaw * std::sin(w * t / 0.71 + 2.0), h.wave_height * std::sin(w * t / 1.19 + 3.0)};
}

double exponentialGap(Rng& rng, double rate) { return -std::log(1.0 - rng.uniform()) / rate; }

}  // namespace

GroundTruthTrajectory followHandheld(const PlanarMotion& motion, const World* world, const HandheldConfig& h,
                                     double t_start, Rng& rng) {
  GroundTruthTrajectory gt;
  const auto& ps = motion.samples;
  const std::size_t n = ps.size();
  const double dt = motion.dt;
  const double t_end = dt * static_cast<double>(n - 1);  // motion time (0 at the first sample)

  // 1. Floor under the walker at 20 Hz, averaged over a cross-shaped footprint.
  std::vector<double> floor_z;
  double z_floor = 0.0;
  const double r = 0.5 * h.floor_footprint;
  const std::array<std::array<double, 2>, 5> offsets{{{0.0, 0.0}, {r, 0.0}, {-r, 0.0}, {0.0, r}, {0.0, -r}}};
  for (std::size_t i = 0; i < n; i += kFloorStride) {
    // The query starts 0.5 m above the last floor height, rounded to 1 cm so that standing
    // still gives bit-identical heights (World::floorHeight rounds with the start height).
    const float hint = static_cast<float>(0.01 * std::round(100.0 * z_floor) + 0.5);
    double sum = 0.0;
    int cnt = 0;
    for (const auto& o : offsets) {
      float z = 0.0f;
      if (world != nullptr) {
        z = world->floorHeight(static_cast<float>(ps[i].x + o[0]), static_cast<float>(ps[i].y + o[1]), hint);
      }
      if (std::isfinite(z)) {
        sum += z;
        ++cnt;
      } else {
        ++gt.missing_floor;
      }
    }
    if (cnt > 0) z_floor = sum / cnt;
    floor_z.push_back(z_floor);
  }
  if (gt.missing_floor > 0) {
    spdlog::warn("handheld motion: {} floor queries found no floor; the last height was held", gt.missing_floor);
  }

  // 2. Gait phase and strength. The walker starts moving at t_move.
  std::size_t i_move = 0;
  while (i_move < n && std::abs(ps[i_move].v) < 1e-9) ++i_move;
  const double t_move = dt * static_cast<double>(std::min(i_move, n - 1));
  std::vector<double> phase(n), gait(n);
  phase[0] = rng.uniform(0.0, 2.0 * kPi);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::abs(ps[i].v);
    gait[i] = smoothstep(v / (0.5 * h.nominal_speed));
    if (i + 1 < n) {
      const double f = h.step_frequency * std::sqrt(std::max(v, 0.2) / h.nominal_speed);
      phase[i + 1] = phase[i] + 2.0 * kPi * f * dt;
    }
  }
  const double ph_yaw = rng.uniform(0.0, 2.0 * kPi), ph_pitch = rng.uniform(0.0, 2.0 * kPi);

  // 3. Look-around excursions (while walking straight or standing) and pitch swings, after
  //    the walker set off and at least 1 s before the end.
  const auto turning = [&](double ta, double tb) {
    const std::size_t a = static_cast<std::size_t>(std::max(0.0, ta / dt));
    const std::size_t b = std::min(n - 1, static_cast<std::size_t>(tb / dt) + 1);
    for (std::size_t i = a; i <= b; ++i)
      if (std::abs(ps[i].omega) > 0.3) return true;
    return false;
  };
  std::vector<Excursion> looks, tilts;
  if (h.look_rate > 0.0) {
    double t = t_move + 0.5, free_from = t;
    for (;;) {
      t += exponentialGap(rng, h.look_rate);
      const double amp = rng.uniform(h.look_angle_min, h.look_angle_max) * (rng.bernoulli(0.5) ? 1.0 : -1.0);
      const double peak = rng.uniform(h.look_rate_min, h.look_rate_max);
      if (t >= t_end - 1.0) break;
      const double dur = std::max(0.2, kPi * std::abs(amp) / peak);  // peak rate of A sin^2(pi t / T) is pi A / T
      if (t < free_from || t + dur > t_end - 1.0 || turning(t, t + dur)) continue;
      looks.push_back({t, dur, amp});
      free_from = t + dur + 0.5;
    }
  }
  if (h.tilt_rate > 0.0) {
    double t = t_move + 0.5, free_from = t;
    for (;;) {
      t += exponentialGap(rng, h.tilt_rate);
      const double amp = rng.uniform(h.tilt_angle_min, h.tilt_angle_max) * (rng.bernoulli(0.5) ? 1.0 : -1.0);
      if (t >= t_end - 1.0) break;
      if (t < free_from || t + h.tilt_duration > t_end - 1.0) continue;
      tilts.push_back({t, h.tilt_duration, amp});
      free_from = t + h.tilt_duration + 1.0;
    }
  }
  const Tremor tr_yaw = makeTremor(rng), tr_pitch = makeTremor(rng), tr_roll = makeTremor(rng);

  // 4. Control points at the planar samples.
  std::vector<Vec6> control(n);
  const auto floorAt = [&](long k) { return floor_z[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(floor_z.size()) - 1))]; };
  std::size_t look_i = 0, tilt_i = 0;
  const bool waving = h.wave_roll > 0.0 || h.wave_pitch > 0.0 || h.wave_yaw > 0.0 || h.wave_height > 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    const long k = static_cast<long>(i / kFloorStride);
    const double u = static_cast<double>(i % kFloorStride) / kFloorStride;
    const double fz = catmullRom(floorAt(k - 1), floorAt(k), floorAt(k + 1), floorAt(k + 2), u);
    const double g = gait[i], ph = phase[i];
    const double tremor = h.tremor_angle * smoothstep(t - (t_move - 1.0));
    while (look_i < looks.size() && looks[look_i].t0 + looks[look_i].duration < t) ++look_i;
    while (tilt_i < tilts.size() && tilts[tilt_i].t0 + tilts[tilt_i].duration < t) ++tilt_i;
    const double look = look_i < looks.size() ? looks[look_i].eval(t) : 0.0;
    const double tilt = tilt_i < tilts.size() ? tilts[tilt_i].eval(t) : 0.0;

    const double yaw = ps[i].yaw + look + h.sway_yaw * g * std::sin(0.5 * ph + ph_yaw) + tremor * tr_yaw.eval(t);
    const double pitch = tilt + h.sway_pitch * g * std::cos(ph + ph_pitch) + tremor * tr_pitch.eval(t);
    const double roll = h.sway_roll * g * std::sin(0.5 * ph) + tremor * tr_roll.eval(t);
    const double lateral = h.sway_lateral * g * std::sin(0.5 * ph);
    const double cy = std::cos(ps[i].yaw), sy = std::sin(ps[i].yaw);
    const double z = fz + h.carry_height + h.bob_amplitude * g * std::cos(ph);
    control[i] << ps[i].x - sy * lateral, ps[i].y + cy * lateral, z, yaw, pitch, roll;
    if (waving) {
      const double on = smoothstep(0.5 * (t - t_move));
      const Wave w = calibrationWave(h, t - t_move);
      control[i].tail<4>() += Eigen::Vector4d(on * w.height, on * w.yaw, on * w.pitch, on * w.roll);
    }
  }
  spdlog::info("handheld motion: {} look-around excursions, {} pitch swings over {:.1f} s", looks.size(), tilts.size(), t_end);

  // 5. Odometry frame W at the start pose, the spline (as the terrain follower does).
  finishGroundTruth(std::move(control), motion, t_start, gt);
  return gt;
}

}  // namespace lion::sim
