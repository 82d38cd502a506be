#include "lion/sim/mesh_surface_nets.h"

#include <array>
#include <cstdint>
#include <unordered_map>

namespace lion::sim {
namespace {

// Corner c of a cell: offsets (c & 1, (c >> 1) & 1, (c >> 2) & 1).
constexpr std::array<std::array<int, 2>, 12> kCellEdges{{{0, 1}, {2, 3}, {4, 5}, {6, 7},    // along x
                                                         {0, 2}, {1, 3}, {4, 6}, {5, 7},    // along y
                                                         {0, 4}, {1, 5}, {2, 6}, {3, 7}}};  // along z

bool inside(float v) { return v < 0.0f; }

}  // namespace

TriangleMesh surfaceNets(const ScalarGrid& g) {
  TriangleMesh mesh;
  if (g.nx < 2 || g.ny < 2 || g.nz < 2) return mesh;
  const std::int64_t cx = g.nx - 1, cy = g.ny - 1;
  auto cellKey = [&](int i, int j, int k) { return static_cast<std::int64_t>(i) + cx * (j + cy * static_cast<std::int64_t>(k)); };
  std::unordered_map<std::int64_t, int> cell_vertex;
  cell_vertex.reserve(g.values.size() / 8);

  // Vertices: one per crossed cell.
  for (int k = 0; k + 1 < g.nz; ++k) {
    for (int j = 0; j + 1 < g.ny; ++j) {
      for (int i = 0; i + 1 < g.nx; ++i) {
        float v[8];
        int mask = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = g.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          if (inside(v[c])) mask |= 1 << c;
        }
        if (mask == 0 || mask == 255) continue;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int n = 0;
        for (const auto& e : kCellEdges) {
          const float a = v[e[0]], b = v[e[1]];
          if (inside(a) == inside(b)) continue;
          const double t = static_cast<double>(a) / (static_cast<double>(a) - static_cast<double>(b));
          const Eigen::Vector3d pa((e[0] & 1), ((e[0] >> 1) & 1), ((e[0] >> 2) & 1));
          const Eigen::Vector3d pb((e[1] & 1), ((e[1] >> 1) & 1), ((e[1] >> 2) & 1));
          sum += pa + t * (pb - pa);
          ++n;
        }
        const Eigen::Vector3d p = g.node(i, j, k) + g.cell * (sum / n);
        cell_vertex.emplace(cellKey(i, j, k), static_cast<int>(mesh.vertices.size()));
        mesh.vertices.push_back(p.cast<float>());
      }
    }
  }

  // Faces: one quad per grid edge with a sign change, joining the four cells around it.
  auto vertexOf = [&](int i, int j, int k) { return cell_vertex.at(cellKey(i, j, k)); };
  auto emitQuad = [&](int a, int b, int c, int d, bool flip) {
    // Quad a-b-c-d (cyclic); split along the shorter diagonal.
    if (flip) std::swap(b, d);
    const float ac = (mesh.vertices[a] - mesh.vertices[c]).squaredNorm();
    const float bd = (mesh.vertices[b] - mesh.vertices[d]).squaredNorm();
    if (ac <= bd) {
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    } else {
      mesh.triangles.emplace_back(a, b, d);
      mesh.triangles.emplace_back(b, c, d);
    }
  };
  for (int k = 1; k + 1 < g.nz; ++k) {
    for (int j = 1; j + 1 < g.ny; ++j) {
      for (int i = 1; i + 1 < g.nx; ++i) {
        const bool in0 = inside(g.at(i, j, k));
        // Edge along +x from node (i, j, k): cells (i, j-1..j, k-1..k).
        if (i + 1 < g.nx && in0 != inside(g.at(i + 1, j, k)))
          emitQuad(vertexOf(i, j - 1, k - 1), vertexOf(i, j, k - 1), vertexOf(i, j, k), vertexOf(i, j - 1, k), in0);
        if (j + 1 < g.ny && in0 != inside(g.at(i, j + 1, k)))
          emitQuad(vertexOf(i - 1, j, k - 1), vertexOf(i - 1, j, k), vertexOf(i, j, k), vertexOf(i, j, k - 1), in0);
        if (k + 1 < g.nz && in0 != inside(g.at(i, j, k + 1)))
          emitQuad(vertexOf(i - 1, j - 1, k), vertexOf(i, j - 1, k), vertexOf(i, j, k), vertexOf(i - 1, j, k), in0);
      }
    }
  }
  return mesh;
}

}  // namespace lion::sim
