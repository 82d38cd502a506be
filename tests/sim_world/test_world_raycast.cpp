// Ray casting against oracles: hits lie on the reported triangle, agree with a brute-force
// intersection over all triangles, and no ray leaves a closed world.
#include <gtest/gtest.h>

#include <limits>
#include <thread>

#include "world_test_helpers.h"

namespace lion::sim {
namespace {

// Moller-Trumbore in double over every triangle: nearest hit distance or +inf.
double bruteForce(const TriangleMesh& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[static_cast<std::size_t>(t[0])].cast<double>();
    const Eigen::Vector3d e1 = m.vertices[static_cast<std::size_t>(t[1])].cast<double>() - a;
    const Eigen::Vector3d e2 = m.vertices[static_cast<std::size_t>(t[2])].cast<double>() - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double tt = e2.dot(q) / det;
    if (tt > 0.0 && tt <= max_range && tt < best) best = tt;
  }
  return best;
}

double distanceToPlane(const TriangleMesh& m, std::uint32_t tri, const Eigen::Vector3d& p) {
  const Eigen::Vector3i& t = m.triangles[tri];
  const Eigen::Vector3d a = m.vertices[static_cast<std::size_t>(t[0])].cast<double>();
  const Eigen::Vector3d n = (m.vertices[static_cast<std::size_t>(t[1])].cast<double>() - a)
                                .cross(m.vertices[static_cast<std::size_t>(t[2])].cast<double>() - a)
                                .normalized();
  return std::abs(n.dot(p - a));
}

TEST(WorldRaycast, HitsLieOnTheReportedTriangleAndMatchBruteForce) {
  const WorldSpec spec = test::smallOfficeSpec();
  const auto world = World::build(spec, 3);
  const WorldField field = test::fieldOf(spec, 3);
  const auto origins = test::interiorPoints(field, 40, 0.2, 11);
  ASSERT_EQ(origins.size(), 40u);
  Rng rng(5);
  const TriangleMesh& m = world->mesh();
  int hits = 0;
  for (const auto& o : origins) {
    for (int k = 0; k < 10; ++k) {
      Ray ray;
      ray.origin_W = o;
      ray.dir_W = test::randomUnit(rng);
      ray.max_range = 30.0f;
      const RayHit h = world->castRay(ray);
      const double bf = bruteForce(m, o.cast<double>(), ray.dir_W.cast<double>(), ray.max_range);
      ASSERT_EQ(h.hit, std::isfinite(bf)) << "embree and brute force disagree on hitting";
      if (!h.hit) continue;
      ++hits;
      EXPECT_NEAR(h.range, bf, 1e-4);
      const Eigen::Vector3d p = (o + h.range * ray.dir_W).cast<double>();
      ASSERT_LT(h.triangle, m.triangles.size());
      EXPECT_LT(distanceToPlane(m, h.triangle, p), 1e-4);
      EXPECT_NEAR(h.normal_W.norm(), 1.0f, 1e-5f);
      EXPECT_LE(h.normal_W.dot(ray.dir_W), 0.0f) << "normal must face the ray";
      EXPECT_EQ(h.material, m.materials[h.triangle]);
    }
  }
  EXPECT_GT(hits, 300);
}

TEST(WorldRaycast, ConcurrentCastRaysEqualSerial) {
  const auto world = World::build(test::smallMineSpec(), 1);
  const WorldField field = test::fieldOf(test::smallMineSpec(), 1);
  const auto origins = test::interiorPoints(field, 50, 0.3, 2);
  Rng rng(9);
  std::vector<Ray> rays;
  for (const auto& o : origins)
    for (int k = 0; k < 200; ++k) {
      Ray r;
      r.origin_W = o;
      r.dir_W = test::randomUnit(rng);
      rays.push_back(r);
    }
  std::vector<RayHit> serial;
  world->castRays(rays, serial);
  std::vector<RayHit> a, b;
  std::thread ta([&] { world->castRays(rays, a); });
  std::thread tb([&] { world->castRays(rays, b); });
  ta.join();
  tb.join();
  ASSERT_EQ(serial.size(), rays.size());
  ASSERT_EQ(a.size(), rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(serial[i].hit, a[i].hit);
    ASSERT_EQ(serial[i].hit, b[i].hit);
    EXPECT_EQ(serial[i].range, a[i].range);
    EXPECT_EQ(serial[i].range, b[i].range);
    EXPECT_EQ(serial[i].triangle, a[i].triangle);
    // Packets (castRays) and single rays (castRay) agree.
    const RayHit one = world->castRay(rays[i]);
    ASSERT_EQ(one.hit, serial[i].hit);
    if (one.hit) {
      EXPECT_NEAR(one.range, serial[i].range, 1e-5f * std::max(1.0f, one.range));
      EXPECT_NEAR(one.normal_W.dot(serial[i].normal_W), 1.0f, 1e-5f);
    }
  }
}

// No ray escapes: every ray from an interior point hits, inside the world bounds.
void expectClosed(const WorldSpec& spec, std::uint64_t seed, const std::vector<Eigen::Vector3f>& extra_origins) {
  const auto world = World::build(spec, seed);
  const WorldField field = test::fieldOf(spec, seed);
  auto origins = test::interiorPoints(field, 250, 0.15, seed + 100);
  ASSERT_EQ(origins.size(), 250u);
  for (const auto& p : extra_origins) {
    ASSERT_LT(field.eval(p.x(), p.y(), p.z()), -0.1) << "joint probe point not in free space: " << p.transpose();
    origins.push_back(p);
  }
  const Eigen::Vector3f lo = world->boundsMin() - Eigen::Vector3f::Constant(1e-3f);
  const Eigen::Vector3f hi = world->boundsMax() + Eigen::Vector3f::Constant(1e-3f);
  Rng rng(seed + 7);
  std::vector<Ray> rays;
  const std::size_t per_origin = 50000 / origins.size() + 1;
  for (const auto& o : origins)
    for (std::size_t k = 0; k < per_origin; ++k) {
      Ray r;
      r.origin_W = o;
      r.dir_W = test::randomUnit(rng);
      r.max_range = 1e5f;
      rays.push_back(r);
    }
  std::vector<RayHit> hits;
  world->castRays(rays, hits);
  std::size_t escaped = 0, outside = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!hits[i].hit) {
      ++escaped;
      continue;
    }
    const Eigen::Vector3f p = rays[i].origin_W + hits[i].range * rays[i].dir_W;
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) ++outside;
  }
  EXPECT_GE(rays.size(), 50000u);
  EXPECT_EQ(escaped, 0u) << spec.kind;
  EXPECT_EQ(outside, 0u) << spec.kind;
}

TEST(WorldRaycast, NoRayEscapesTiles) {
  // Probe points on every tile joint (tile edges at x = 6, 18, 30 and y = -6, -18).
  std::vector<Eigen::Vector3f> joints = {{6.0f, 0.0f, 1.2f},  {18.0f, 0.0f, 1.2f},   {30.0f, 0.0f, 1.2f}, {12.0f, -6.0f, 1.2f},
                                         {12.0f, -18.0f, 1.2f}, {36.0f, -6.0f, 1.2f}, {36.0f, -18.0f, 1.2f}, {18.0f, -24.0f, 1.2f},
                                         {30.0f, -24.0f, 1.2f}, {6.0f, 0.0f, 2.6f},   {18.0f, -24.0f, 0.3f}};
  expectClosed(test::smallTilesSpec(), 21, joints);
}

TEST(WorldRaycast, NoRayEscapesMine) {
  const WorldSpec spec = test::smallMineSpec();
  std::vector<Eigen::Vector3f> joints;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector2d c = mineIntersection(spec.mine, i, j);
      joints.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()), 1.1f);
    }
  expectClosed(spec, 22, joints);
}

TEST(WorldRaycast, NoRayEscapesOffice) {
  // Segment joints along the path: plain starts at x = 8, the corner at x = 14..16.
  expectClosed(test::smallOfficeSpec(), 23, {{8.0f, 0.0f, 1.3f}, {14.0f, 0.0f, 1.3f}, {15.0f, 1.0f, 1.3f}});
}

TEST(WorldRaycast, NoRayEscapesOfficeTunnel) {
  // The portal between the office (ends at x = 16) and the tunnel, and the tunnel's joint.
  const WorldSpec spec = test::specFromYaml(
      "kind: office-tunnel\noffice: {segments: [\"room 6\", \"features 10\"]}\n"
      "tiles: {rows: [\"S0 D2\"], tile_size: 12, tunnel_width: 4, tunnel_height: 3}\nprops: {timber_spacing: 4}\n");
  expectClosed(spec, 24, {{15.5f, 0.0f, 1.3f}, {16.0f, 0.0f, 1.3f}, {16.5f, 0.0f, 2.0f}, {28.0f, 0.0f, 1.3f}});
}

}  // namespace
}  // namespace lion::sim
