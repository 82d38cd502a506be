#pragma once
/// The route the robot drives: waypoints from the scenario, or generated through the world
/// ("explore": shortest paths between far-apart navigable places until a length is reached).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "lion/config/field.h"

namespace lion::sim {

class World;
class Rng;

struct RouteConfig : cfg::Section {
  std::string mode = "waypoints";        ///< waypoints | explore
  std::vector<double> waypoints{};       ///< waypoints mode: x0, y0, x1, y1, ... in the world frame [m]
  std::vector<double> stops{};           ///< pairs (waypoint index, dwell [s]): stand still there
  bool out_and_back = false;             ///< append the reversed route, back to the start
  std::vector<double> start{0.0, 0.0};   ///< explore mode: start (x, y) [m], snapped to the nearest navigable cell
  double explore_length = 200.0;         ///< explore mode: route length [m]
  double explore_grid = 1.0;             ///< explore mode: navigation grid cell [m]
  double explore_min_leg = 20.0;         ///< explore mode: minimum distance to the next goal [m]
  double clearance = 0.7;                ///< explore mode: robot radius kept from walls [m]
  double start_still = 3.0;              ///< standing still at the start [s]
  double end_still = 3.0;                ///< standing still at the end of the route [s]
  bool fill_duration = true;             ///< add pauses so that the route ends at the scenario duration
  double mean_pause = 20.0;              ///< mean length of one added pause [s]

  template <class V>
  void visit(V& v) {
    v("mode", mode, cfg::oneOf({"waypoints", "explore"}));
    v("waypoints", waypoints);
    v("stops", stops);
    v("out_and_back", out_and_back);
    v("start", start, cfg::ofSize(2));
    v("explore_length", explore_length, cfg::range(1.0, 100000.0));
    v("explore_grid", explore_grid, cfg::range(0.2, 10.0));
    v("explore_min_leg", explore_min_leg, cfg::range(1.0, 10000.0));
    v("clearance", clearance, cfg::range(0.1, 5.0));
    v("start_still", start_still, cfg::range(2.0, 600.0));
    v("end_still", end_still, cfg::range(0.0, 600.0));
    v("fill_duration", fill_duration);
    v("mean_pause", mean_pause, cfg::range(1.0, 3600.0));
  }
  std::string validate() const;
};

/// A stop on the route: stand still `dwell` seconds at waypoint `index`.
struct RouteStop {
  std::size_t index = 0;
  double dwell = 0.0;   ///< [s]
};

/// A polyline in the world frame (x, y) with stops at some of its vertices.
struct Route {
  std::vector<Eigen::Vector2d> points;
  std::vector<RouteStop> stops;        ///< sorted by index; the last vertex is always a stop
  double length() const;
};

/// Builds the route of the config. `world` may be null for waypoints mode. Throws
/// std::runtime_error when explore mode finds no navigable start or no route.
Route makeRoute(const RouteConfig& config, const World* world, Rng& rng);

/// Explore mode alone (route_explore.cpp).
Route exploreRoute(const RouteConfig& config, const World& world, Rng& rng);

/// Polyline with arc-length queries.
class Path {
 public:
  explicit Path(std::vector<Eigen::Vector2d> points);
  double length() const { return cum_.back(); }
  Eigen::Vector2d pointAt(double s) const;
  /// Unit tangent direction angle [rad] at s.
  double headingAt(double s) const;
  /// Arc length of the vertex i.
  double vertexArc(std::size_t i) const { return cum_[i]; }
  /// Arc length of the point of the path in [s_lo, s_hi] nearest to p.
  double project(const Eigen::Vector2d& p, double s_lo, double s_hi) const;
  const std::vector<Eigen::Vector2d>& points() const { return points_; }

 private:
  std::size_t segmentAt(double s) const;
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cum_;
};

}  // namespace lion::sim
