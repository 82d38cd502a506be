#pragma once
/// Planar motion of the skid-steer robot along a route: a pure-pursuit follower with
/// acceleration and yaw-rate limits, slowing for sharp turns, turning in place when the
/// heading error is large, and standing still at stops. Integrated at 100 Hz; the
/// terrain follower turns the samples into the C2 ground-truth spline.
#include <vector>

#include "lion/sim/robot_config.h"
#include "lion/sim/route.h"

namespace lion::sim {

struct PlanarSample {
  double x = 0.0, y = 0.0;  ///< world frame [m]
  double yaw = 0.0;         ///< heading, unwrapped [rad]
  double v = 0.0;           ///< forward speed [m/s]
  double omega = 0.0;       ///< yaw rate [rad/s]
};

/// Piecewise-constant cruise speed along the route (legs of random length and speed).
struct SpeedProfile {
  std::vector<double> s_begin;  ///< arc length where each leg starts [m]
  std::vector<double> speed;    ///< [m/s]
  double at(double s) const;
};
SpeedProfile makeSpeedProfile(double length, const RobotConfig& robot, Rng& rng);

struct PlanarMotion {
  double dt = 0.01;                    ///< sample spacing [s]
  std::vector<PlanarSample> samples;   ///< samples[i] at i * dt from the start
  double driven_length = 0.0;          ///< [m]
  double duration() const { return samples.empty() ? 0.0 : dt * static_cast<double>(samples.size() - 1); }
};

/// Follows the route once. Throws std::runtime_error when the follower gets stuck.
PlanarMotion followRoute(const Route& route, const SpeedProfile& speeds, const RobotConfig& robot,
                         double start_still, double end_still);

/// Follows the route; with route.fill_duration, inserts pauses at random vertices so the
/// motion lasts `duration` seconds (when the route alone is shorter).
PlanarMotion planMotion(Route route, const RouteConfig& route_config, const RobotConfig& robot, double duration,
                        Rng& rng);

}  // namespace lion::sim
