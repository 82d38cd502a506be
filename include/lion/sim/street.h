#pragma once
/// The `street` world: an outdoor town grid for a car. A flat ground plane (z = 0), a grid of
/// `blocks_x` x `blocks_y` city blocks separated by streets, each block a raised sidewalk slab
/// lined on its four sides by box-shaped buildings of random length, depth, height and
/// set-back (with random gaps between them), street poles along the sidewalks and parked
/// cars (boxes) along the curbs. Streets cross at intersections, which stay clear.
///
/// The mesh is built directly from boxes (no distance field): the shell is the ground and a
/// far enclosure (walls `margin` beyond the outer blocks, a ceiling at 250 m) that no lidar
/// of the presets reaches, so the sky gives no returns; buildings, sidewalks, poles and
/// parked cars are props (World::floorHeight ignores them, so it is the ground everywhere).
#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "lion/sim/world.h"
#include "lion/sim/world_spec.h"

namespace lion::sim {

/// Centre of the intersection of the streets i (along y, at x = i * (block_length +
/// street_width)) and j (along x) [m], i in [0, blocks_x], j in [0, blocks_y].
Eigen::Vector2d streetIntersection(const StreetSpec& spec, int i, int j);

/// The mesh (materials set) and the number of shell triangles (the first ones).
TriangleMesh buildStreetMesh(const StreetSpec& spec, std::uint64_t seed, std::size_t& num_shell);

}  // namespace lion::sim
