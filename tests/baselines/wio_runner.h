#pragma once
// Feeds a PlanarMotion to the WIO as a merged, time-ordered stream and measures the error
// of its output against the analytic ground truth, expressed in the WIO's frame W.
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "lion/baselines/wio.h"
#include "planar_motion.h"

namespace lion::testing {

struct RunOptions {
  double duration = 60.0;     ///< [s]
  double imu_rate = 100.0;    ///< [Hz]
  double wheel_rate = 20.0;   ///< [Hz]
  double accel_sigma = 0.0;   ///< white noise per sample [m/s^2]
  double gyro_sigma = 0.0;    ///< [rad/s]
  Vec3 gyro_bias = Vec3::Zero();
  double speed_sigma = 0.0;   ///< [m/s]
  unsigned seed = 1;
  /// Wheel samples inside [gap_start, gap_end) are not delivered.
  double wheel_gap_start = 1e9, wheel_gap_end = 1e9;
};

struct RunResult {
  std::vector<OdometryOutput> outputs;
  std::vector<Pose> truth;          ///< T_W_B of the ground truth at each output
  double max_position_error = 0.0;  ///< [m]
  double final_position_error = 0.0;
  double max_rotation_error = 0.0;  ///< [rad]
  double path_length = 0.0;         ///< [m]
};

inline Pose truthInW(const PlanarMotion& m, double t, double t_init) {
  // W: origin at B at the initialization, x along O's forward (the motion starts along
  // world x or, for a circle, its tangent at t_init), z up.
  Pose T_world_O0;
  Vec3 v, a;
  double w, wd;
  m.base(t_init, T_world_O0, v, a, w, wd);
  const Pose T_world_W = makePose(T_world_O0.linear(), m.T_W_B(t_init).translation());
  return T_world_W.inverse() * m.T_W_B(t);
}

/// `feed` lets a test reorder or corrupt the stream; by default imu and wheel in time order.
inline RunResult runWio(WheelInertialOdometry& wio, const PlanarMotion& m, const RunOptions& o) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  RunResult r;
  const double dt_imu = 1.0 / o.imu_rate, dt_wheel = 1.0 / o.wheel_rate;
  std::size_t iw = 0;
  double t_init = -1.0;
  Vec3 p_prev = Vec3::Zero();
  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * dt_imu;
    if (t > o.duration) break;
    while (static_cast<double>(iw) * dt_wheel <= t) {
      const double tw = static_cast<double>(iw) * dt_wheel;
      ++iw;
      if (tw >= o.wheel_gap_start && tw < o.wheel_gap_end) continue;
      WheelSample ws = m.wheel(tw);
      ws.v_forward += o.speed_sigma * n01(rng);
      ws.var_v_forward = std::max(1e-4, o.speed_sigma * o.speed_sigma);
      wio.addWheel(ws);
    }
    ImuSample s = m.imu(t);
    s.acc_B += o.accel_sigma * Vec3(n01(rng), n01(rng), n01(rng));
    s.omega_B += o.gyro_bias + o.gyro_sigma * Vec3(n01(rng), n01(rng), n01(rng));
    const auto out = wio.addImu(s);
    if (!out) continue;
    if (t_init < 0.0) t_init = out->t;
    const Pose gt = truthInW(m, out->t, t_init);
    if (!r.outputs.empty()) r.path_length += (gt.translation() - p_prev).norm();
    p_prev = gt.translation();
    r.outputs.push_back(*out);
    r.truth.push_back(gt);
    const double ep = (out->T_W_B.translation() - gt.translation()).norm();
    r.max_position_error = std::max(r.max_position_error, ep);
    r.final_position_error = ep;
    r.max_rotation_error = std::max(r.max_rotation_error, rotationAngleBetween(out->T_W_B.linear(), gt.linear()));
  }
  return r;
}

}  // namespace lion::testing
