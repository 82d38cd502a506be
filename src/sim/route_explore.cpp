// Explore mode of the route: shortest paths on a navigation grid between far-apart goals,
// preferring places not yet visited, until the route reaches the requested length.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "lion/sim/random.h"
#include "lion/sim/route.h"
#include "lion/sim/world.h"

namespace lion::sim {
namespace {

struct NavGrid {
  double x0 = 0.0, y0 = 0.0, cell = 1.0;
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> free;   ///< robot fits
  std::vector<double> cost;         ///< step cost factor (higher near walls)

  int index(int ix, int iy) const { return iy * nx + ix; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx && iy < ny; }
  Eigen::Vector2d center(int i) const { return {x0 + (i % nx + 0.5) * cell, y0 + (i / nx + 0.5) * cell}; }
  int cellOf(const Eigen::Vector2d& p) const {
    const int ix = static_cast<int>(std::floor((p.x() - x0) / cell));
    const int iy = static_cast<int>(std::floor((p.y() - y0) / cell));
    return inside(ix, iy) ? index(ix, iy) : -1;
  }
  bool freeAt(const Eigen::Vector2d& p) const {
    const int i = cellOf(p);
    return i >= 0 && free[static_cast<std::size_t>(i)] != 0;
  }
};

NavGrid buildGrid(const World& world, double cell, double clearance) {
  NavGrid g;
  const Eigen::Vector3f lo = world.boundsMin(), hi = world.boundsMax();
  g.cell = cell;
  g.x0 = lo.x();
  g.y0 = lo.y();
  g.nx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
  g.ny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
  const std::size_t n = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  if (n > 4000000) throw std::runtime_error("explore route: navigation grid too large; raise route.explore_grid");
  g.free.assign(n, 0);
  g.cost.assign(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d c = g.center(static_cast<int>(i));
    if (!world.isNavigable(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(clearance))) continue;
    g.free[i] = 1;
    if (!world.isNavigable(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(2.0 * clearance))) {
      g.cost[i] = 3.0;
    } else if (!world.isNavigable(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(3.0 * clearance))) {
      g.cost[i] = 1.5;
    }
  }
  return g;
}

/// Dijkstra over the 8-connected free cells; returns distances and parents.
void dijkstra(const NavGrid& g, int source, std::vector<double>& dist, std::vector<int>& parent) {
  const std::size_t n = g.free.size();
  dist.assign(n, std::numeric_limits<double>::infinity());
  parent.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[static_cast<std::size_t>(source)] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(i)]) continue;
    const int ix = i % g.nx, iy = i / g.nx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int jx = ix + dx, jy = iy + dy;
        if (!g.inside(jx, jy)) continue;
        const int j = g.index(jx, jy);
        if (!g.free[static_cast<std::size_t>(j)]) continue;
        if (dx != 0 && dy != 0 && (!g.free[static_cast<std::size_t>(g.index(ix + dx, iy))] ||
                                   !g.free[static_cast<std::size_t>(g.index(ix, iy + dy))])) {
          continue;
        }
        const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * g.cell *
                            0.5 * (g.cost[static_cast<std::size_t>(i)] + g.cost[static_cast<std::size_t>(j)]);
        const double nd = d + step;
        if (nd < dist[static_cast<std::size_t>(j)]) {
          dist[static_cast<std::size_t>(j)] = nd;
          parent[static_cast<std::size_t>(j)] = i;
          open.push({nd, j});
        }
      }
    }
  }
}

/// Multi-source breadth-first distance (in cells) from the visited cells: novelty.
std::vector<int> noveltyMap(const NavGrid& g, const std::vector<std::uint8_t>& visited) {
  std::vector<int> d(g.free.size(), std::numeric_limits<int>::max());
  std::queue<int> q;
  for (std::size_t i = 0; i < visited.size(); ++i) {
    if (visited[i]) {
      d[i] = 0;
      q.push(static_cast<int>(i));
    }
  }
  while (!q.empty()) {
    const int i = q.front();
    q.pop();
    const int ix = i % g.nx, iy = i / g.nx;
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& o : nb) {
      const int jx = ix + o[0], jy = iy + o[1];
      if (!g.inside(jx, jy)) continue;
      const int j = g.index(jx, jy);
      if (!g.free[static_cast<std::size_t>(j)] || d[static_cast<std::size_t>(j)] != std::numeric_limits<int>::max()) continue;
      d[static_cast<std::size_t>(j)] = d[static_cast<std::size_t>(i)] + 1;
      q.push(j);
    }
  }
  return d;
}

bool segmentFree(const NavGrid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * g.cell))));
  for (int k = 0; k <= n; ++k) {
    if (!g.freeAt(a + (b - a) * (static_cast<double>(k) / n))) return false;
  }
  return true;
}

/// String pulling: keeps a cell path's vertices only where a straight line would leave free space.
std::vector<Eigen::Vector2d> pull(const NavGrid& g, const std::vector<Eigen::Vector2d>& cells) {
  std::vector<Eigen::Vector2d> out{cells.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < cells.size()) {
    std::size_t j = anchor + 1;
    while (j + 1 < cells.size() && segmentFree(g, cells[anchor], cells[j + 1])) ++j;
    out.push_back(cells[j]);
    anchor = j;
  }
  return out;
}

}  // namespace

Route exploreRoute(const RouteConfig& config, const World& world, Rng& rng) {
  const NavGrid g = buildGrid(world, config.explore_grid, config.clearance);
  // Start: the free cell nearest to the requested start.
  const Eigen::Vector2d want(config.start[0], config.start[1]);
  int current = -1;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g.free.size(); ++i) {
    if (!g.free[i]) continue;
    const double d = (g.center(static_cast<int>(i)) - want).squaredNorm();
    if (d < best) {
      best = d;
      current = static_cast<int>(i);
    }
  }
  if (current < 0) throw std::runtime_error("explore route: the world has no navigable cell");

  Route route;
  route.points.push_back(g.center(current));
  std::vector<std::uint8_t> visited(g.free.size(), 0);
  visited[static_cast<std::size_t>(current)] = 1;
  double length = 0.0;
  std::vector<double> dist;
  std::vector<int> parent;
  int legs = 0;
  while (length < config.explore_length) {
    if (++legs > 10000) throw std::runtime_error("explore route: cannot reach the requested length");
    dijkstra(g, current, dist, parent);
    const std::vector<int> novelty = noveltyMap(g, visited);
    int goal = -1;
    double goal_score = -1.0;
    for (int attempt = 0; attempt < 400; ++attempt) {
      const int i = static_cast<int>(rng.uniform() * static_cast<double>(g.free.size())) % static_cast<int>(g.free.size());
      const std::size_t ui = static_cast<std::size_t>(i);
      if (!g.free[ui] || !std::isfinite(dist[ui]) || dist[ui] < config.explore_min_leg) continue;
      const double nov = novelty[ui] == std::numeric_limits<int>::max() ? 0.0 : static_cast<double>(novelty[ui]);
      const double score = nov + rng.uniform(0.0, 5.0);
      if (score > goal_score) {
        goal_score = score;
        goal = i;
      }
    }
    if (goal < 0) throw std::runtime_error("explore route: no reachable goal farther than route.explore_min_leg");
    std::vector<Eigen::Vector2d> cells;
    for (int i = goal; i != -1; i = parent[static_cast<std::size_t>(i)]) {
      cells.push_back(g.center(i));
      visited[static_cast<std::size_t>(i)] = 1;
    }
    std::reverse(cells.begin(), cells.end());
    const std::vector<Eigen::Vector2d> pulled = pull(g, cells);
    for (std::size_t k = 1; k < pulled.size(); ++k) {
      const double seg = (pulled[k] - route.points.back()).norm();
      if (length + seg >= config.explore_length) {
        const double a = (config.explore_length - length) / seg;
        route.points.push_back(route.points.back() + a * (pulled[k] - route.points.back()));
        length = config.explore_length;
        break;
      }
      route.points.push_back(pulled[k]);
      length += seg;
    }
    current = goal;
  }
  spdlog::debug("explore route: {} legs, {} vertices, {:.1f} m", legs, route.points.size(), length);
  return route;
}

}  // namespace lion::sim
