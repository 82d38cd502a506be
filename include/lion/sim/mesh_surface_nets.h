#pragma once
/// Naive surface nets: polygonizes the zero level of a sampled field into a closed,
/// consistently oriented triangle mesh. One vertex per grid cell that the surface crosses
/// (the mean of the edge crossings), one quad (two triangles) per grid edge with a sign
/// change. Each quad edge is shared by exactly two quads when the outer layer of the grid is
/// solid, so the mesh has no boundary: no ray can leave the free space without a hit.
#include "lion/sim/mesh_field.h"
#include "lion/sim/world.h"

namespace lion::sim {

/// Triangles are wound so that (v1 - v0) x (v2 - v0) points into the free space (value < 0).
/// materials is left empty.
TriangleMesh surfaceNets(const ScalarGrid& grid);

}  // namespace lion::sim
