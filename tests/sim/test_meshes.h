#pragma once
// Small closed meshes for the simulator tests (normals by winding point into free space).
#include <cmath>

#include "lion/sim/scenario.h"
#include "lion/sim/world.h"

namespace lion::sim::test {

/// Axis-aligned box seen from inside (a room), or from outside (a pillar) when inside=false.
inline void addBox(TriangleMesh& m, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, bool inside, Material mat) {
  const float s = inside ? 1.0f : -1.0f;
  using V = Eigen::Vector3f;
  addQuad(m, V(lo.x(), lo.y(), lo.z()), V(hi.x(), lo.y(), lo.z()), V(hi.x(), hi.y(), lo.z()), V(lo.x(), hi.y(), lo.z()), V(0, 0, s), inside ? Material::kFloor : mat);
  addQuad(m, V(lo.x(), lo.y(), hi.z()), V(hi.x(), lo.y(), hi.z()), V(hi.x(), hi.y(), hi.z()), V(lo.x(), hi.y(), hi.z()), V(0, 0, -s), mat);
  addQuad(m, V(lo.x(), lo.y(), lo.z()), V(lo.x(), hi.y(), lo.z()), V(lo.x(), hi.y(), hi.z()), V(lo.x(), lo.y(), hi.z()), V(s, 0, 0), mat);
  addQuad(m, V(hi.x(), lo.y(), lo.z()), V(hi.x(), hi.y(), lo.z()), V(hi.x(), hi.y(), hi.z()), V(hi.x(), lo.y(), hi.z()), V(-s, 0, 0), mat);
  addQuad(m, V(lo.x(), lo.y(), lo.z()), V(hi.x(), lo.y(), lo.z()), V(hi.x(), lo.y(), hi.z()), V(lo.x(), lo.y(), hi.z()), V(0, s, 0), mat);
  addQuad(m, V(lo.x(), hi.y(), lo.z()), V(hi.x(), hi.y(), lo.z()), V(hi.x(), hi.y(), hi.z()), V(lo.x(), hi.y(), hi.z()), V(0, -s, 0), mat);
}

/// A 24 x 12 x 3 m room with two pillars: every ray from inside hits something.
inline TriangleMesh boxRoom() {
  TriangleMesh m;
  addBox(m, {-12, -6, 0}, {12, 6, 3}, true, Material::kConcrete);
  addBox(m, {-3, -1, 0}, {-2, 1, 3}, false, Material::kRock);
  addBox(m, {4, 2, 0}, {5, 3, 3}, false, Material::kMetal);
  return m;
}

/// A room whose floor undulates (terrain following: roll, pitch and height change).
inline TriangleMesh bumpyRoom() {
  TriangleMesh m;
  const float x0 = -12, x1 = 12, y0 = -6, y1 = 6, step = 0.25f;
  const auto h = [](float x, float y) { return 0.05f * std::sin(1.1f * x) * std::cos(0.8f * y) + 0.15f * std::sin(0.25f * x + 0.3f * y); };
  const int nx = static_cast<int>((x1 - x0) / step), ny = static_cast<int>((y1 - y0) / step);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const float xa = x0 + i * step, xb = xa + step, ya = y0 + j * step, yb = ya + step;
      addQuad(m, {xa, ya, h(xa, ya)}, {xb, ya, h(xb, ya)}, {xb, yb, h(xb, yb)}, {xa, yb, h(xa, yb)}, {0, 0, 1}, Material::kFloor);
    }
  }
  TriangleMesh shell;
  addBox(shell, {x0, y0, -1}, {x1, y1, 3}, true, Material::kRock);
  // Keep the shell's walls and ceiling only (its flat floor lies under the bumpy one).
  for (std::size_t t = 2; t < shell.triangles.size(); ++t) {
    const int base = static_cast<int>(m.vertices.size());
    const Eigen::Vector3i tri = shell.triangles[t];
    for (int k = 0; k < 3; ++k) m.vertices.push_back(shell.vertices[static_cast<std::size_t>(tri[k])]);
    m.triangles.emplace_back(base, base + 1, base + 2);
    m.materials.push_back(Material::kRock);
  }
  return m;
}

/// A scenario driving a loop in the 24 x 12 m rooms.
inline Scenario roomScenario(double duration = 30.0) {
  Scenario s;
  s.name = "room-test";
  s.duration = duration;
  s.route.waypoints = {-9, -3, 8, -3, 8, 3, -8, 3, -8, -2, 0, 0};
  s.route.stops = {2, 2.0};
  s.route.start_still = 2.5;
  s.route.fill_duration = false;
  s.robot.cruise_speed = 1.0;
  s.T_B_L = PoseConfig::fromPose(makePose(expSO3(Vec3(0.02, -0.01, 0.05)), Vec3(0.1, 0.05, 0.3)));
  return s;
}

}  // namespace lion::sim::test
