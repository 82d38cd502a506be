#pragma once
/// Props as closed triangle meshes appended to a world mesh: boxes and prisms (pipes), and
/// the generator that places timber sets, pipes, ducts, rails and crates along tunnels.
#include <Eigen/Core>
#include <cstdint>

#include "lion/sim/mesh_field.h"
#include "lion/sim/world.h"
#include "lion/sim/world_spec.h"

namespace lion::sim {

/// Closed box: centre c [m], half extents along the box axes, yaw about z [rad].
/// Outward-facing winding (normals point away from the box, into the free space).
void appendBox(TriangleMesh& mesh, const Eigen::Vector3d& c, const Eigen::Vector3d& half, double yaw, Material m);
/// Closed n-gon prism (a pipe) from a to b with the given radius [m].
void appendPrism(TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int sides,
                 Material m);

/// Appends the layout's explicit boxes and the props of `spec` along the layout's corridors.
/// Heights follow field.floorHeight(). Returns the number of props placed.
std::size_t appendProps(TriangleMesh& mesh, const WorldField& field, const PropsSpec& spec, std::uint64_t seed);

}  // namespace lion::sim
