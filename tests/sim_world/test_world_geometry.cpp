// Geometry of the built worlds: rough rock, smooth office walls, determinism, floor height
// and navigability on known geometry, the SVG top view.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>

#include "lion/sim/mesh_props.h"
#include "world_test_helpers.h"

namespace lion::sim {
namespace {

// Points where horizontal rays (towards +y) from the axis hit the wall, over `length` [m]
// of tunnel from x0, at heights z.
std::vector<Eigen::Vector3d> wallPoints(const World& w, double x0, double length, double y0, const std::vector<double>& zs) {
  std::vector<Eigen::Vector3d> pts;
  for (double x = x0; x <= x0 + length; x += 0.1)
    for (double z : zs) {
      Ray r;
      r.origin_W = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y0), static_cast<float>(z));
      r.dir_W = Eigen::Vector3f::UnitY();
      r.max_range = 20.0f;
      const RayHit h = w.castRay(r);
      if (h.hit) pts.push_back((r.origin_W + h.range * r.dir_W).cast<double>());
    }
  return pts;
}

// RMS and max distance of points from their least-squares plane.
std::pair<double, double> planeDeviation(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const Eigen::Vector3d n = es.eigenvectors().col(0);
  double ss = 0.0, mx = 0.0;
  for (const auto& p : pts) {
    const double d = std::abs(n.dot(p - mean));
    ss += d * d;
    mx = std::max(mx, d);
  }
  return {std::sqrt(ss / static_cast<double>(pts.size())), mx};
}

TEST(WorldGeometry, RockWallsAreRoughOfficeWallsArePlanar) {
  const WorldSpec rock = test::specFromYaml("kind: tiles\ntiles: {rows: [\"D0 S0 D2\"], tile_size: 20}\n");
  const auto w = World::build(rock, 4);
  for (double x0 : {12.0, 20.0, 27.0}) {
    const auto pts = wallPoints(*w, x0, 10.0, 0.0, {1.0, 1.3, 1.6});
    ASSERT_GT(pts.size(), 250u);
    const auto [rms, mx] = planeDeviation(pts);
    EXPECT_GT(rms, 0.02) << "rock wall at x0 = " << x0 << " is too planar";
    EXPECT_GT(mx, 0.05);
    EXPECT_LT(mx, 0.6) << "rock roughness far above the spec";
    // Every metre of wall differs from a plane, too.
    const auto one_m = wallPoints(*w, x0, 1.0, 0.0, {1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6});
    EXPECT_GT(planeDeviation(one_m).second, 0.002);
  }
  const WorldSpec office = test::specFromYaml("kind: office\noffice: {segments: [\"plain 20\"]}\n");
  const auto wo = World::build(office, 4);
  const auto pts = wallPoints(*wo, 5.0, 10.0, 0.0, {1.0, 1.3, 1.6});
  ASSERT_GT(pts.size(), 250u);
  const auto [rms, mx] = planeDeviation(pts);
  EXPECT_LT(mx, 1e-4) << "plain office wall must be a plane";
  for (const auto& p : pts) EXPECT_NEAR(p.y(), 1.0, 1e-4);  // corridor 2 m wide, centred on y = 0
  (void)rms;
}

// office-tunnel: the office part is smooth construction (planar walls, flat floor, office
// materials), the tunnel beyond the portal rough rock; the two are one connected space.
TEST(WorldGeometry, OfficeTunnelIsSmoothOfficeThenRoughTunnel) {
  const WorldSpec spec = test::specFromYaml(
      "kind: office-tunnel\noffice: {segments: [\"room 6\", \"plain 14\"], corridor_width: 2.0}\n"
      "tiles: {rows: [\"S0 S0 D2\"], tile_size: 16, tunnel_width: 4, tunnel_height: 3.2}\n");
  const auto w = World::build(spec, 4);
  // Office corridor x = 6..20 (walls at y = +-1), the tunnel from x = 20 on (walls near +-2).
  const auto office = wallPoints(*w, 8.0, 9.0, 0.0, {1.0, 1.3, 1.6});
  ASSERT_GT(office.size(), 250u);
  EXPECT_LT(planeDeviation(office).second, 1e-4) << "office walls must be planes";
  const auto tunnel = wallPoints(*w, 28.0, 20.0, 0.0, {1.0, 1.3, 1.6});
  ASSERT_GT(tunnel.size(), 250u);
  const auto [rms, mx] = planeDeviation(tunnel);
  EXPECT_GT(rms, 0.02) << "tunnel walls must be rough rock";
  EXPECT_LT(mx, 0.6);
  EXPECT_NEAR(w->floorHeight(10.0f, 0.0f, 0.5f), 0.0f, 1e-3f);  // flat office floor
  // Materials: office wall and concrete ceiling in the office, rock in the tunnel.
  auto material = [&](float x, const Eigen::Vector3f& dir) {
    Ray r;
    r.origin_W = Eigen::Vector3f(x, 0.0f, 1.3f);
    r.dir_W = dir;
    r.max_range = 20.0f;
    return w->castRay(r).material;
  };
  EXPECT_EQ(material(12.0f, Eigen::Vector3f::UnitY()), Material::kWall);
  EXPECT_EQ(material(12.0f, Eigen::Vector3f::UnitZ()), Material::kConcrete);
  EXPECT_EQ(material(35.0f, Eigen::Vector3f::UnitY()), Material::kRock);
  EXPECT_EQ(material(35.0f, Eigen::Vector3f::UnitZ()), Material::kRock);
  // Connected through the portal: a robot fits all along the axis from the room to the tunnel's end.
  for (float x = 1.0f; x < 60.0f; x += 0.5f) EXPECT_TRUE(w->isNavigable(x, 0.0f, 0.6f)) << "x = " << x;
  // The office must end heading +x into a tile that opens west.
  EXPECT_THROW(test::specFromYaml("kind: office-tunnel\noffice: {segments: [\"plain 10\", \"left\", \"plain 5\"]}\n"
                                  "tiles: {rows: [\"S0 D2\"]}\n"),
               ConfigError);
  EXPECT_THROW(test::specFromYaml("kind: office-tunnel\noffice: {segments: [\"plain 10\"]}\ntiles: {rows: [\"D0 D2\"]}\n"),
               ConfigError);
}

TEST(WorldGeometry, SameSeedSameMeshOtherSeedOtherMesh) {
  const WorldSpec spec = test::smallMineSpec();
  const auto a = World::build(spec, 42), b = World::build(spec, 42), c = World::build(spec, 43);
  ASSERT_EQ(a->mesh().vertices.size(), b->mesh().vertices.size());
  ASSERT_EQ(a->mesh().triangles.size(), b->mesh().triangles.size());
  EXPECT_TRUE(a->mesh().vertices == b->mesh().vertices);
  EXPECT_TRUE(a->mesh().triangles == b->mesh().triangles);
  EXPECT_TRUE(a->mesh().materials == b->mesh().materials);
  EXPECT_FALSE(a->mesh().vertices == c->mesh().vertices);
  // The office layout (feature placement) depends on the seed as well.
  const auto o1 = World::build(test::smallOfficeSpec(), 1), o2 = World::build(test::smallOfficeSpec(), 2);
  EXPECT_FALSE(o1->mesh().vertices == o2->mesh().vertices);
}

// A closed box room [0,10] x [0,8] x [0,3], wound inwards, with a crate at (7, 4).
std::unique_ptr<World> boxRoom() {
  TriangleMesh m;
  appendBox(m, Eigen::Vector3d(5, 4, 1.5), Eigen::Vector3d(5, 4, 1.5), 0.0, Material::kConcrete);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // outward box -> inward room
  const std::size_t shell = m.triangles.size();
  appendBox(m, Eigen::Vector3d(7, 4, 0.5), Eigen::Vector3d(0.5, 0.5, 0.5), 0.0, Material::kWood);
  return World::fromMeshWithProps(std::move(m), shell);
}

TEST(WorldGeometry, FloorHeightAndNavigabilityOnKnownGeometry) {
  const auto w = boxRoom();
  EXPECT_NEAR(w->floorHeight(5.0f, 4.0f, 1.0f), 0.0f, 1e-5f);
  EXPECT_NEAR(w->floorHeight(5.0f, 4.0f, -0.5f), 0.0f, 1e-5f);  // hint under the floor
  EXPECT_NEAR(w->floorHeight(7.0f, 4.0f, 0.5f), 0.0f, 1e-5f);   // the crate is not floor
  EXPECT_TRUE(std::isnan(w->floorHeight(12.0f, 4.0f, 1.0f)));   // outside the room
  EXPECT_TRUE(w->isNavigable(3.0f, 4.0f, 0.5f));
  EXPECT_FALSE(w->isNavigable(0.3f, 4.0f, 0.5f));   // wall 0.3 m away
  EXPECT_TRUE(w->isNavigable(0.6f, 4.0f, 0.5f));
  EXPECT_FALSE(w->isNavigable(6.2f, 4.0f, 0.5f));   // crate face at x = 6.5
  EXPECT_FALSE(w->isNavigable(12.0f, 4.0f, 0.5f));  // no floor
  // Material of what the rays see.
  Ray r;
  r.origin_W = Eigen::Vector3f(2, 4, 0.5f);
  r.dir_W = Eigen::Vector3f::UnitX();
  const RayHit h = w->castRay(r);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 4.5f, 1e-5f);
  EXPECT_EQ(h.material, Material::kWood);
  EXPECT_NEAR(h.normal_W.x(), -1.0f, 1e-6f);
  // Degenerate rays return no hit instead of failing.
  r.dir_W = Eigen::Vector3f::Zero();
  EXPECT_FALSE(w->castRay(r).hit);
}

TEST(WorldGeometry, BuiltWorldsHaveTheirFloorWhereTheSpecSays) {
  // Office: flat floor at z = 0, ceiling at 2.7 m; walls at |y| = 1.
  const auto w = World::build(test::specFromYaml("kind: office\noffice: {segments: [\"plain 10\"]}\n"), 1);
  for (float x : {1.0f, 5.0f, 9.0f}) {
    EXPECT_NEAR(w->floorHeight(x, 0.0f), 0.0f, 1e-4f);
    EXPECT_NEAR(w->floorHeight(x, 0.5f, 2.0f), 0.0f, 1e-4f);
  }
  EXPECT_TRUE(w->isNavigable(5.0f, 0.0f, 0.5f));
  EXPECT_FALSE(w->isNavigable(5.0f, 0.7f, 0.5f));
  EXPECT_TRUE(std::isnan(w->floorHeight(5.0f, 3.0f)));
  // Mine: the floor follows the field's floor function within a cell.
  const WorldSpec spec = test::smallMineSpec();
  const auto m = World::build(spec, 5);
  const WorldField f = test::fieldOf(spec, 5);
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector2d c = mineIntersection(spec.mine, 1, j) + Eigen::Vector2d(1.3, -0.7);
    EXPECT_NEAR(m->floorHeight(static_cast<float>(c.x()), static_cast<float>(c.y())), f.floorHeight(c.x(), c.y()), 0.06);
    EXPECT_TRUE(m->isNavigable(static_cast<float>(c.x()), static_cast<float>(c.y()), 0.6f));
  }
  // Inside a pillar there is no floor.
  const Eigen::Vector2d pillar = 0.5 * (mineIntersection(spec.mine, 0, 0) + mineIntersection(spec.mine, 1, 1));
  EXPECT_FALSE(m->isNavigable(static_cast<float>(pillar.x()), static_cast<float>(pillar.y()), 0.5f));
}

TEST(WorldGeometry, TopViewSvgIsWellFormed) {
  const auto w = World::build(test::smallTilesSpec(), 1);
  const std::vector<Eigen::Vector2d> route = {{0, 0}, {12, 0}, {12, -24}, {36, -24}};
  const std::string svg = w->topViewSvg(route);
  ASSERT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("<polyline id=\"route\""), std::string::npos);
  EXPECT_NE(svg.find(" m</text>"), std::string::npos);  // scale bar label
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  // Balanced: one <svg>, each element closed.
  std::size_t opens = 0, closes = 0;
  for (std::size_t p = svg.find('<'); p != std::string::npos; p = svg.find('<', p + 1)) (svg[p + 1] == '/' ? closes : opens)++;
  std::size_t self_closed = 0;
  for (std::size_t p = svg.find("/>"); p != std::string::npos; p = svg.find("/>", p + 1)) ++self_closed;
  EXPECT_EQ(opens, closes + self_closed);
  // The wall outline has many segments (sliced mesh).
  EXPECT_GT(std::count(svg.begin(), svg.end(), 'M'), 500);
  std::ofstream(std::string(LION_BINARY_DIR) + "/test_world_tiles.svg") << svg;
}

TEST(WorldGeometry, PropsAreClosedAndOrientedOutwards) {
  TriangleMesh m;
  appendPrism(m, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0), 0.1, 10, Material::kMetal);
  appendBox(m, Eigen::Vector3d(0, 3, 0), Eigen::Vector3d(0.5, 0.2, 0.3), 0.4, Material::kWood);
  // Divergence theorem: signed volume from the winding equals the true volume.
  double vol = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[static_cast<std::size_t>(t[0])].cast<double>();
    const Eigen::Vector3d b = m.vertices[static_cast<std::size_t>(t[1])].cast<double>();
    const Eigen::Vector3d c = m.vertices[static_cast<std::size_t>(t[2])].cast<double>();
    vol += a.dot(b.cross(c)) / 6.0;
  }
  const double prism = 0.5 * 10 * 0.1 * 0.1 * std::sin(2 * 3.14159265358979 / 10) * 2.0;
  EXPECT_NEAR(vol, prism + 1.0 * 0.4 * 0.6, 1e-5);
}

}  // namespace
}  // namespace lion::sim
