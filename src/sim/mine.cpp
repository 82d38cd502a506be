#include "lion/sim/mine.h"

namespace lion::sim {

Eigen::Vector2d mineIntersection(const MineSpec& s, int entry, int crosscut) {
  return Eigen::Vector2d(s.origin[0] + crosscut * (s.pillar_length + s.entry_width),
                         s.origin[1] + entry * (s.pillar_width + s.entry_width));
}

Layout buildMineLayout(const MineSpec& s) {
  Layout layout;
  layout.rough = true;
  const double w = s.entry_width, h = s.height;
  const Eigen::Vector2d lo = mineIntersection(s, 0, 0) - Eigen::Vector2d::Constant(0.5 * w);
  const Eigen::Vector2d hi = mineIntersection(s, s.entries - 1, s.crosscuts - 1) + Eigen::Vector2d::Constant(0.5 * w);
  // The whole panel is one free box; pillars are cut out of it.
  layout.free.push_back({Shape2::box(0.5 * (lo + hi), 0.5 * (hi - lo), 0.0), h, s.corner_radius});
  for (int i = 0; i + 1 < s.entries; ++i) {
    for (int j = 0; j + 1 < s.crosscuts; ++j) {
      const Eigen::Vector2d c = 0.5 * (mineIntersection(s, i, j) + mineIntersection(s, i + 1, j + 1));
      layout.solid.push_back({Shape2::box(c, Eigen::Vector2d(0.5 * s.pillar_length, 0.5 * s.pillar_width), 0.0)});
    }
  }
  // Tunnel axes between intersections, for props (kept clear of the intersections).
  const double clear = 0.5 * w + 0.5;
  for (int i = 0; i < s.entries; ++i)
    for (int j = 0; j + 1 < s.crosscuts; ++j)
      layout.corridors.push_back({mineIntersection(s, i, j), mineIntersection(s, i, j + 1), w, h, clear});
  for (int j = 0; j < s.crosscuts; ++j)
    for (int i = 0; i + 1 < s.entries; ++i)
      layout.corridors.push_back({mineIntersection(s, i, j), mineIntersection(s, i + 1, j), w, h, clear});
  return layout;
}

}  // namespace lion::sim
