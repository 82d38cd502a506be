// World::build: spec -> layout -> signed distance field -> surface nets -> materials -> props -> Embree.
#include <Eigen/Geometry>
#include <spdlog/spdlog.h>

#include "lion/sim/mesh_field.h"
#include "lion/sim/mesh_props.h"
#include "lion/sim/mesh_surface_nets.h"
#include "lion/sim/mine.h"
#include "lion/sim/office.h"
#include "lion/sim/street.h"
#include "lion/sim/tiles.h"
#include "lion/sim/world.h"
#include "lion/sim/world_spec.h"

namespace lion::sim {
namespace {

// Floor (upward-facing, at the floor surface), roof (downward-facing) or wall, per triangle.
void assignMaterials(TriangleMesh& mesh, const WorldField& field, const Layout& layout, double cell) {
  mesh.materials.resize(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    const Eigen::Vector3f a = mesh.vertices[static_cast<std::size_t>(t[0])], b = mesh.vertices[static_cast<std::size_t>(t[1])],
                          c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3f m = (a + b + c) / 3.0f;
    const double above_floor = m.z() - field.floorHeight(m.x(), m.y());
    const bool smooth = !layout.smooth.empty() && field.roughWeight(m.x(), m.y()) < 0.5;
    if (n.z() > 0.6f && above_floor < 0.5 * cell) {
      mesh.materials[i] = Material::kFloor;
    } else if (n.z() < -0.6f) {
      mesh.materials[i] = smooth ? layout.smooth_ceiling_material : layout.ceiling_material;
    } else {
      mesh.materials[i] = smooth ? layout.smooth_wall_material : layout.wall_material;
    }
  }
}

}  // namespace

Layout buildWorldLayout(const WorldSpec& spec, std::uint64_t seed) {
  if (spec.kind == "mine") return buildMineLayout(spec.mine);
  if (spec.kind == "office") return buildOfficeLayout(spec.office, mixHash(seed ^ 0x0FF1CEULL));
  if (spec.kind == "office-tunnel") return buildOfficeTunnelLayout(spec.office, spec.tiles, mixHash(seed ^ 0x0FF1CEULL));
  return buildTilesLayout(spec.tiles);
}

std::unique_ptr<World> World::build(const WorldSpec& spec_in, std::uint64_t seed) {
  WorldSpec spec = spec_in;
  validateConfig(spec);  // throws ConfigError naming the key
  if (spec.kind == "street") {
    std::size_t shell = 0;
    TriangleMesh mesh = buildStreetMesh(spec.street, mixHash(seed ^ 0x57EE7ULL), shell);
    auto world = fromMeshWithProps(std::move(mesh), shell);
    spdlog::info("world 'street': {} triangles ({} shell), {} vertices, {:.1f} MB", world->mesh().triangles.size(), shell,
                 world->mesh().vertices.size(), world->memoryBytes() / 1e6);
    return world;
  }
  const Layout layout = buildWorldLayout(spec, seed);
  const WorldField field(layout, spec.roughness, seed, spec.cell_size);
  const ScalarGrid grid = field.sample();
  TriangleMesh mesh = surfaceNets(grid);
  assignMaterials(mesh, field, layout, spec.cell_size);
  const std::size_t shell = mesh.triangles.size();
  const std::size_t props = appendProps(mesh, field, spec.props, mixHash(seed ^ 0x960905ULL));
  auto world = fromMeshWithProps(std::move(mesh), shell);
  spdlog::info("world '{}': {} triangles ({} shell, {} props), {} vertices, {:.1f} MB, grid {}x{}x{} at {} m", spec.kind,
               world->mesh().triangles.size(), shell, props, world->mesh().vertices.size(), world->memoryBytes() / 1e6, grid.nx,
               grid.ny, grid.nz, spec.cell_size);
  return world;
}

}  // namespace lion::sim
