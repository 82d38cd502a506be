#pragma once
/// Layout of a room-and-pillar mine (NIOSH-like): entries along x, crosscuts along y.
#include "lion/sim/mesh_layout.h"
#include "lion/sim/world_spec.h"

namespace lion::sim {

/// Centre of the intersection of entry i and crosscut j [m].
Eigen::Vector2d mineIntersection(const MineSpec& spec, int entry, int crosscut);

Layout buildMineLayout(const MineSpec& spec);

}  // namespace lion::sim
