#include "lion/sim/street.h"

#include <algorithm>
#include <cmath>

#include "lion/sim/mesh_props.h"
#include "lion/sim/random.h"

namespace lion::sim {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kCurbHeight = 0.15;     // [m] sidewalk slab above the street
constexpr double kCeiling = 250.0;       // [m] enclosure ceiling (beyond every lidar's range)


Material facadeMaterial(Rng& rng) {
  const double u = rng.uniform();
  return u < 0.5 ? Material::kConcrete : u < 0.85 ? Material::kWall : Material::kGlass;
}

}  // namespace

Eigen::Vector2d streetIntersection(const StreetSpec& spec, int i, int j) {
  return Eigen::Vector2d(spec.origin[0] + i * (spec.block_length + spec.street_width),
                         spec.origin[1] + j * (spec.block_width + spec.street_width));
}

TriangleMesh buildStreetMesh(const StreetSpec& s, std::uint64_t seed, std::size_t& num_shell) {
  Rng rng(seed);
  TriangleMesh mesh;
  const double hw = 0.5 * s.street_width;
  const Eigen::Vector2d lo = streetIntersection(s, 0, 0) - Eigen::Vector2d::Constant(hw + s.margin);
  const Eigen::Vector2d hi = streetIntersection(s, s.blocks_x, s.blocks_y) + Eigen::Vector2d::Constant(hw + s.margin);

  // Shell: the ground and the enclosure seen from inside.
  using V = Eigen::Vector3f;
  const float x0 = static_cast<float>(lo.x()), y0 = static_cast<float>(lo.y()), x1 = static_cast<float>(hi.x()),
              y1 = static_cast<float>(hi.y()), zt = static_cast<float>(kCeiling), zb = 0.0f;
  addQuad(mesh, V(x0, y0, zb), V(x1, y0, zb), V(x1, y1, zb), V(x0, y1, zb), V(0, 0, 1), Material::kFloor);
  addQuad(mesh, V(x0, y0, zt), V(x1, y0, zt), V(x1, y1, zt), V(x0, y1, zt), V(0, 0, -1), Material::kConcrete);
  addQuad(mesh, V(x0, y0, zb), V(x0, y1, zb), V(x0, y1, zt), V(x0, y0, zt), V(1, 0, 0), Material::kConcrete);
  addQuad(mesh, V(x1, y0, zb), V(x1, y1, zb), V(x1, y1, zt), V(x1, y0, zt), V(-1, 0, 0), Material::kConcrete);
  addQuad(mesh, V(x0, y0, zb), V(x1, y0, zb), V(x1, y0, zt), V(x0, y0, zt), V(0, 1, 0), Material::kConcrete);
  addQuad(mesh, V(x0, y1, zb), V(x1, y1, zb), V(x1, y1, zt), V(x0, y1, zt), V(0, -1, 0), Material::kConcrete);
  num_shell = mesh.triangles.size();

  for (int bj = 0; bj < s.blocks_y; ++bj) {
    for (int bi = 0; bi < s.blocks_x; ++bi) {
      const Eigen::Vector2d a = streetIntersection(s, bi, bj) + Eigen::Vector2d::Constant(hw);
      const Eigen::Vector2d b = streetIntersection(s, bi + 1, bj + 1) - Eigen::Vector2d::Constant(hw);
      const Eigen::Vector2d centre = 0.5 * (a + b), size = b - a;
      // Sidewalk slab over the whole block (its top is the curb).
      appendBox(mesh, Eigen::Vector3d(centre.x(), centre.y(), 0.5 * kCurbHeight - 0.05),
                Eigen::Vector3d(0.5 * size.x(), 0.5 * size.y(), 0.5 * kCurbHeight + 0.05), 0.0, Material::kConcrete);
      // The four sides, counter-clockwise: start corner, direction along the side, inward normal.
      for (int side = 0; side < 4; ++side) {
        const double ang = kHalfPi * side;
        const Eigen::Vector2d u(std::cos(ang), std::sin(ang)), in(-u.y(), u.x());
        const Eigen::Vector2d start = side == 0 ? a : side == 1 ? Eigen::Vector2d(b.x(), a.y()) : side == 2 ? b : Eigen::Vector2d(a.x(), b.y());
        const double len = side % 2 == 0 ? size.x() : size.y();
        const double across = side % 2 == 0 ? size.y() : size.x();
        const double yaw = ang;
        // Buildings along the side.
        double t = 0.0;
        while (t < len - 4.0) {
          if (rng.bernoulli(s.gap_probability)) t += rng.uniform(s.gap_min, s.gap_max);
          double bl = rng.uniform(s.building_length_min, s.building_length_max);
          const double setback = s.sidewalk_width + rng.uniform(0.0, s.setback_max);
          const double depth = std::min(rng.uniform(s.building_depth_min, s.building_depth_max), 0.5 * across - setback);
          const double height = rng.uniform(s.building_height_min, s.building_height_max);
          const Material mat = facadeMaterial(rng);
          bl = std::min(bl, len - t);
          if (bl < 4.0 || depth < 3.0) break;
          const Eigen::Vector2d c = start + (t + 0.5 * bl) * u + (setback + 0.5 * depth) * in;
          appendBox(mesh, Eigen::Vector3d(c.x(), c.y(), 0.5 * height), Eigen::Vector3d(0.5 * bl, 0.5 * depth, 0.5 * height), yaw,
                    mat);
          t += bl;
        }
        // Poles on the sidewalk, 0.6 m from the curb.
        if (s.pole_spacing > 0.0) {
          for (double q = 0.5 * s.pole_spacing * rng.uniform(0.5, 1.5); q < len - 1.0; q += s.pole_spacing * rng.uniform(0.8, 1.2)) {
            const Eigen::Vector2d p = start + q * u + 0.6 * in;
            const double h = rng.uniform(5.0, 8.0);
            appendPrism(mesh, Eigen::Vector3d(p.x(), p.y(), kCurbHeight - 0.05), Eigen::Vector3d(p.x(), p.y(), h), 0.12, 8,
                        Material::kMetal);
          }
        }
        // Parked cars along the curb, clear of the intersections.
        if (s.parked_car_spacing > 0.0) {
          for (double q = 6.0 + 0.5 * s.parked_car_spacing; q < len - 6.0; q += s.parked_car_spacing) {
            if (!rng.bernoulli(s.parked_car_probability)) continue;
            const Eigen::Vector2d p = start + q * u - 1.2 * in;
            const Eigen::Vector3d half(0.5 * rng.uniform(4.0, 4.8), 0.5 * rng.uniform(1.7, 1.9), 0.5 * rng.uniform(1.4, 1.7));
            appendBox(mesh, Eigen::Vector3d(p.x(), p.y(), half.z()), half, yaw + rng.uniform(-0.03, 0.03), Material::kMetal);
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace lion::sim
