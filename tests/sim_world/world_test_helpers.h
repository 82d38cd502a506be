#pragma once
// Small worlds of each kind and helpers shared by the world tests.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "lion/config/yaml_io.h"
#include "lion/sim/mesh_field.h"
#include "lion/sim/mine.h"
#include "lion/sim/office.h"
#include "lion/sim/random.h"
#include "lion/sim/tiles.h"
#include "lion/sim/world.h"
#include "lion/sim/world_spec.h"

namespace lion::sim::test {

inline WorldSpec specFromYaml(const std::string& yaml) {
  WorldSpec spec;
  cfg::readSection(YAML::Load(yaml), spec);
  return spec;
}

/// Every tile type, joined: D0 T2 R0 B2 / . S1 . S1 / . X0 S0 B1 (12 m tiles).
inline WorldSpec smallTilesSpec() {
  return specFromYaml(R"(
kind: tiles
cell_size: 0.4
tiles:
  rows: ["D0 T2 R0 B2", ". S1 . S1", ". X0 S0 B1"]
  tile_size: 12
  tunnel_width: 3.5
  tunnel_height: 3.0
  room_size: 8
  room_height: 4
)");
}

inline WorldSpec smallMineSpec() {
  return specFromYaml(R"(
kind: mine
cell_size: 0.4
mine: {entries: 3, crosscuts: 3, pillar_length: 10, pillar_width: 8, entry_width: 5, height: 2.2}
props: {timber_spacing: 4, pipes: true, box_spacing: 5}
)");
}

inline WorldSpec smallOfficeSpec() {
  return specFromYaml(R"(
kind: office
cell_size: 0.25
office:
  segments: ["features 8", "plain 6", "left", "room 5", "right", "features 6"]
)");
}

/// The field World::build polygonizes for this spec and seed.
inline WorldField fieldOf(const WorldSpec& spec, std::uint64_t seed) {
  return WorldField(buildWorldLayout(spec, seed), spec.roughness, seed, spec.cell_size);
}

/// Points at least `clearance` inside the free space (field < -clearance), uniformly drawn.
inline std::vector<Eigen::Vector3f> interiorPoints(const WorldField& field, std::size_t n, double clearance, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3f> pts;
  const Eigen::AlignedBox3d& b = field.bounds();
  for (std::size_t tries = 0; pts.size() < n && tries < 1000 * n; ++tries) {
    const Eigen::Vector3d p(rng.uniform(b.min().x(), b.max().x()), rng.uniform(b.min().y(), b.max().y()),
                            rng.uniform(b.min().z(), b.max().z()));
    if (field.eval(p.x(), p.y(), p.z()) < -clearance) pts.push_back(p.cast<float>());
  }
  return pts;
}

inline Eigen::Vector3f randomUnit(Rng& rng) {
  const double z = rng.uniform(-1.0, 1.0), a = rng.uniform(0.0, 6.283185307179586);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Eigen::Vector3f(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), static_cast<float>(z));
}

}  // namespace lion::sim::test
