#include "lion/sim/planar_motion.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lion/sim/random.h"

namespace lion::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;

double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}
}  // namespace

double SpeedProfile::at(double s) const {
  if (speed.empty()) return 0.0;
  const auto it = std::upper_bound(s_begin.begin(), s_begin.end(), s);
  const std::size_t i = it == s_begin.begin() ? 0 : static_cast<std::size_t>(it - s_begin.begin()) - 1;
  return speed[i];
}

SpeedProfile makeSpeedProfile(double length, const RobotConfig& robot, Rng& rng) {
  SpeedProfile p;
  double s = 0.0;
  while (s < length || p.s_begin.empty()) {
    p.s_begin.push_back(s);
    const double v = robot.cruise_speed * (1.0 + robot.speed_variation * rng.uniform(-1.0, 1.0));
    p.speed.push_back(std::clamp(v, robot.min_speed, robot.max_speed));
    s += robot.leg_length * rng.uniform(0.5, 1.5);
  }
  return p;
}

PlanarMotion followRoute(const Route& route, const SpeedProfile& speeds, const RobotConfig& robot,
                         double start_still, double end_still) {
  const Path path(route.points);
  PlanarMotion m;
  const double dt = m.dt;
  PlanarSample st;
  st.x = route.points.front().x();
  st.y = route.points.front().y();
  st.yaw = path.headingAt(0.0);
  const auto push_still = [&](double seconds) {
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int k = 0; k < n; ++k) {
      st.v = approach(st.v, 0.0, robot.max_accel * dt);
      st.omega = approach(st.omega, 0.0, robot.max_yaw_accel * dt);
      st.yaw += st.omega * dt;
      st.x += st.v * std::cos(st.yaw) * dt;
      st.y += st.v * std::sin(st.yaw) * dt;
      m.driven_length += std::abs(st.v) * dt;
      m.samples.push_back(st);
    }
  };
  m.samples.push_back(st);
  push_still(start_still);

  double s_prog = 0.0;
  double stuck_timer = 0.0, best_prog = 0.0;
  for (const RouteStop& stop : route.stops) {
    const double s_stop = path.vertexArc(stop.index);
    for (;;) {
      const Eigen::Vector2d pos(st.x, st.y);
      s_prog = path.project(pos, s_prog, std::min(s_prog + 2.0, s_stop));  // progress never goes back
      const double to_stop = s_stop - s_prog;
      const Eigen::Vector2d stop_p = path.pointAt(s_stop);
      if (to_stop < 0.03 && (stop_p - pos).norm() < 0.08) break;  // arrived
      const Eigen::Vector2d carrot = path.pointAt(std::min(s_prog + robot.lookahead, s_stop));
      const Eigen::Vector2d d = carrot - pos;
      const double want_heading = d.norm() > 0.02 ? std::atan2(d.y(), d.x()) : path.headingAt(s_stop - 1e-6);
      const double err = wrapAngle(want_heading - st.yaw);
      // Speed: leg cruise, slower in sharp turns and close to the stop, zero when the
      // heading error is large (the skid-steer turns in place).
      double v_des = speeds.at(s_prog);
      const double turn_ahead = std::abs(wrapAngle(path.headingAt(s_prog + 2.5) - path.headingAt(s_prog)));
      if (turn_ahead > 0.3) v_des = std::min(v_des, std::max(robot.corner_speed, v_des * (1.0 - (turn_ahead - 0.3))));
      if (robot.corner_preview > 0.0) {
        // Brake ahead so that sharp turns further on are reached at corner speed.
        const double a_brake = 0.8 * robot.max_accel, v_leg = v_des;
        for (double d = 1.0; d <= robot.corner_preview && s_prog + d < s_stop; d += 1.0) {
          const double turn = std::abs(wrapAngle(path.headingAt(s_prog + d + 2.5) - path.headingAt(s_prog + d)));
          if (turn <= 0.3) continue;
          const double vc = std::max(robot.corner_speed, v_leg * (1.0 - (turn - 0.3)));
          // The follower starts turning a lookahead before the turn: be at corner speed there.
          v_des = std::min(v_des, std::sqrt(vc * vc + 2.0 * a_brake * std::max(0.0, d - robot.lookahead)));
        }
      }
      const double c = std::cos(err);
      if (robot.min_turn_radius > 0.0) {
        v_des *= std::max(0.3, c > 0.0 ? c * c : 0.0);  // a car slows for a large heading error, but keeps rolling
      } else {
        v_des *= std::abs(err) > 1.0 ? 0.0 : c * c;
      }
      const double brake = std::sqrt(2.0 * 0.8 * robot.max_accel * std::max(0.0, (stop_p - pos).norm() - 0.02));
      v_des = std::min(v_des, std::max(brake, 0.05));
      double w_des = std::clamp(robot.heading_gain * err, -robot.max_yaw_rate, robot.max_yaw_rate);
      if (robot.min_turn_radius > 0.0) {
        // A car steers along the pure-pursuit arc through the carrot (curvature
        // 2 sin(err) / distance), no tighter than its turning radius.
        const double kappa = 2.0 * std::sin(err) / std::max(d.norm(), 0.5);
        const double w_lim = std::min(robot.max_yaw_rate, std::abs(st.v) / robot.min_turn_radius);
        w_des = std::clamp(st.v * kappa, -w_lim, w_lim);
      }
      st.v = approach(st.v, v_des, robot.max_accel * dt);
      st.omega = approach(st.omega, w_des, robot.max_yaw_accel * dt);
      st.yaw += st.omega * dt;
      st.x += st.v * std::cos(st.yaw) * dt;
      st.y += st.v * std::sin(st.yaw) * dt;
      m.driven_length += std::abs(st.v) * dt;
      m.samples.push_back(st);
      if (s_prog > best_prog + 0.05) {
        best_prog = s_prog;
        stuck_timer = 0.0;
      } else if ((stuck_timer += dt) > 120.0) {
        throw std::runtime_error("route follower is stuck at arc length " + std::to_string(s_prog) + " m");
      }
    }
    // Come to rest (rate limited) and dwell.
    const std::size_t before = m.samples.size();
    push_still(0.0);
    while (std::abs(st.v) > 1e-9 || std::abs(st.omega) > 1e-9) push_still(dt);
    const double settle = dt * static_cast<double>(m.samples.size() - before);
    const bool last = &stop == &route.stops.back();
    push_still(std::max(0.0, (last ? end_still : stop.dwell) - settle));
  }
  return m;
}

PlanarMotion planMotion(Route route, const RouteConfig& route_config, const RobotConfig& robot, double duration,
                        Rng& rng) {
  const SpeedProfile speeds = makeSpeedProfile(route.length(), robot, rng);
  PlanarMotion m = followRoute(route, speeds, robot, route_config.start_still, route_config.end_still);
  const double spare = duration - m.duration();
  if (spare < 0.0) {
    spdlog::warn("route takes {:.1f} s, longer than the duration {:.1f} s: the run ends mid-route", m.duration(), duration);
    return m;
  }
  if (!route_config.fill_duration || spare < 1.0) return m;
  if (route.points.size() < 3) {
    // Pauses need an interior vertex: split the (single) segment in the middle.
    route.points.insert(route.points.begin() + 1, 0.5 * (route.points[0] + route.points[1]));
    for (auto& st : route.stops) ++st.index;
  }
  // Pauses at random interior vertices, then one correction of the last pause's dwell for
  // the braking/starting time the pauses themselves add.
  const std::size_t n_pause = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(spare / route_config.mean_pause)));
  std::vector<double> weights(n_pause);
  double wsum = 0.0;
  for (double& w : weights) wsum += (w = rng.uniform(0.5, 1.5));
  const std::size_t last = route.points.size() - 1;
  for (std::size_t k = 0; k < n_pause; ++k) {
    const std::size_t idx = 1 + static_cast<std::size_t>(rng.uniform() * static_cast<double>(last - 1)) % (last - 1);
    route.stops.push_back({idx, spare * weights[k] / wsum});
  }
  std::sort(route.stops.begin(), route.stops.end(), [](const RouteStop& a, const RouteStop& b) { return a.index < b.index; });
  std::vector<RouteStop> merged;
  for (const auto& s : route.stops) {
    if (!merged.empty() && merged.back().index == s.index) merged.back().dwell += s.dwell;
    else merged.push_back(s);
  }
  route.stops = merged;
  for (int iter = 0; iter < 3; ++iter) {
    m = followRoute(route, speeds, robot, route_config.start_still, route_config.end_still);
    const double residual = duration - m.duration();
    if (std::abs(residual) < 0.5 * m.dt) break;
    // Adjust the longest pause (never the final stop).
    auto it = std::max_element(route.stops.begin(), route.stops.end() - 1,
                               [](const RouteStop& a, const RouteStop& b) { return a.dwell < b.dwell; });
    if (it == route.stops.end() - 1) break;
    it->dwell = std::max(0.0, it->dwell + residual);
  }
  return m;
}

}  // namespace lion::sim
