#include "lion/sim/route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lion/sim/random.h"

namespace lion::sim {

std::string RouteConfig::validate() const {
  if (mode == "waypoints") {
    if (waypoints.size() < 4 || waypoints.size() % 2 != 0) {
      return "waypoints mode needs an even list x0, y0, x1, y1, ... of at least two waypoints";
    }
  }
  if (stops.size() % 2 != 0) return "stops must be pairs (waypoint index, dwell seconds)";
  for (std::size_t i = 0; i < stops.size(); i += 2) {
    if (stops[i] < 0.0 || stops[i] != std::floor(stops[i])) return "stop waypoint index must be a non-negative integer";
    if (stops[i + 1] < 0.0) return "stop dwell must be non-negative";
    if (mode == "waypoints" && stops[i] >= static_cast<double>(waypoints.size() / 2)) {
      return "stop waypoint index " + std::to_string(static_cast<int>(stops[i])) + " is past the last waypoint";
    }
  }
  return "";
}

double Route::length() const {
  double s = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) s += (points[i] - points[i - 1]).norm();
  return s;
}

namespace {
void appendReturn(Route& route) {
  const std::size_t n = route.points.size();
  std::vector<RouteStop> back;
  for (const auto& st : route.stops) {
    if (st.index + 1 < n) back.push_back({2 * (n - 1) - st.index, st.dwell});
  }
  for (std::size_t i = n - 1; i-- > 0;) route.points.push_back(route.points[i]);
  // The turn-around point keeps its dwell (or gets a short one: a U-turn is a stop).
  for (auto& st : route.stops) {
    if (st.index == n - 1 && st.dwell < 1.0) st.dwell = 1.0;
  }
  route.stops.insert(route.stops.end(), back.rbegin(), back.rend());
}

void normalizeStops(Route& route) {
  std::sort(route.stops.begin(), route.stops.end(), [](const RouteStop& a, const RouteStop& b) { return a.index < b.index; });
  std::vector<RouteStop> merged;
  for (const auto& st : route.stops) {
    if (st.index == 0) continue;  // standing at the start is start_still
    if (!merged.empty() && merged.back().index == st.index) {
      merged.back().dwell += st.dwell;
    } else {
      merged.push_back(st);
    }
  }
  const std::size_t last = route.points.size() - 1;
  if (merged.empty() || merged.back().index != last) merged.push_back({last, 0.0});
  route.stops = std::move(merged);
}
}  // namespace

Route makeRoute(const RouteConfig& config, const World* world, Rng& rng) {
  Route route;
  if (config.mode == "explore") {
    if (world == nullptr) throw std::runtime_error("route mode 'explore' needs a world");
    route = exploreRoute(config, *world, rng);
  } else {
    for (std::size_t i = 0; i + 1 < config.waypoints.size(); i += 2) {
      const Eigen::Vector2d p(config.waypoints[i], config.waypoints[i + 1]);
      if (!route.points.empty() && (p - route.points.back()).norm() < 1e-6) continue;
      route.points.push_back(p);
    }
    if (route.points.size() < 2) throw std::runtime_error("route: fewer than two distinct waypoints");
    for (std::size_t i = 0; i + 1 < config.stops.size(); i += 2) {
      route.stops.push_back({static_cast<std::size_t>(config.stops[i]), config.stops[i + 1]});
    }
  }
  normalizeStops(route);
  if (config.out_and_back) {
    appendReturn(route);
    normalizeStops(route);
  }
  return route;
}

// ---- Path ---------------------------------------------------------------------------
Path::Path(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("Path needs at least two points");
  cum_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) cum_[i] = cum_[i - 1] + (points_[i] - points_[i - 1]).norm();
}

std::size_t Path::segmentAt(double s) const {
  if (s <= 0.0) return 0;
  const auto it = std::upper_bound(cum_.begin(), cum_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cum_.begin());
  return std::min(i == 0 ? 0 : i - 1, points_.size() - 2);
}

Eigen::Vector2d Path::pointAt(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segmentAt(s);
  const double len = cum_[i + 1] - cum_[i];
  const double a = len > 0.0 ? (s - cum_[i]) / len : 0.0;
  return points_[i] + a * (points_[i + 1] - points_[i]);
}

double Path::headingAt(double s) const {
  std::size_t i = segmentAt(std::clamp(s, 0.0, length()));
  // Skip zero-length segments.
  while (i + 2 < points_.size() && (points_[i + 1] - points_[i]).norm() < 1e-9) ++i;
  const Eigen::Vector2d d = points_[i + 1] - points_[i];
  return std::atan2(d.y(), d.x());
}

double Path::project(const Eigen::Vector2d& p, double s_lo, double s_hi) const {
  s_lo = std::clamp(s_lo, 0.0, length());
  s_hi = std::clamp(s_hi, s_lo, length());
  const std::size_t i0 = segmentAt(s_lo), i1 = segmentAt(s_hi);
  double best_s = s_lo, best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = i0; i <= i1; ++i) {
    const Eigen::Vector2d a = points_[i], d = points_[i + 1] - points_[i];
    const double len2 = d.squaredNorm();
    double u = len2 > 0.0 ? (p - a).dot(d) / len2 : 0.0;
    u = std::clamp(u, 0.0, 1.0);
    double s = cum_[i] + u * std::sqrt(len2);
    s = std::clamp(s, s_lo, s_hi);
    const double dist = (pointAt(s) - p).squaredNorm();
    if (dist < best_d) {
      best_d = dist;
      best_s = s;
    }
  }
  return best_s;
}

}  // namespace lion::sim
