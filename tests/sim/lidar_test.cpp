// Lidar oracles: returned points lie on the mesh, motion distortion, timing and phase.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lion/sim/lidar_model.h"
#include "lion/sim/simulator.h"
#include "test_meshes.h"

namespace lion::sim {
namespace {

/// Distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

double meshDistance(const TriangleMesh& m, const Vec3& p) {
  double best = 1e30;
  for (const auto& t : m.triangles) {
    best = std::min(best, pointTriangleDistance(p, m.vertices[t[0]].cast<double>(), m.vertices[t[1]].cast<double>(),
                                                m.vertices[t[2]].cast<double>()));
  }
  return best;
}

const Pose kT_B_L = makePose(expSO3(Vec3(0.02, -0.01, 0.05)), Vec3(0.1, 0.05, 0.3));

/// Spinning in place at 1.5 rad/s while driving forward at 1 m/s in the box room.
Pose fastMotion(double t) {
  const double a = 1.5 * (t - 100.0);
  return makePose(expSO3(Vec3(0.0, 0.0, a)), Vec3(-2.0 + 1.0 * (t - 100.0), -3.0, 0.35));
}
Pose staticPose(double) { return makePose(Mat3::Identity(), Vec3(-2.0, -3.0, 0.35)); }

TEST(LidarModel, NoiselessPointsLieOnTheMeshAtTheirFiringTime) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  c.noiseless = true;
  LidarModel lidar(c, kT_B_L, 1, 100.0);
  for (int sweep = 0; sweep < 2; ++sweep) {
    const LidarScan scan = lidar.nextSweep(*world, fastMotion);
    ASSERT_GT(scan.points.size(), 20000u);
    double max_d = 0.0;
    for (std::size_t i = 0; i < scan.points.size(); i += 7) {
      const LidarPoint& p = scan.points[i];
      const Vec3 p_M = fastMotion(scan.stamp + p.dt) * kT_B_L * p.p_L.cast<double>();
      max_d = std::max(max_d, meshDistance(world->mesh(), p_M));
    }
    EXPECT_LT(max_d, 1e-3);
  }
}

TEST(LidarModel, NoisyPointsLieOnTheMeshWithinTheRangeNoise) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  LidarModel lidar(c, kT_B_L, 2, 100.0);
  const LidarScan scan = lidar.nextSweep(*world, fastMotion);
  double sq = 0.0;
  int n = 0, outliers = 0;
  for (std::size_t i = 0; i < scan.points.size(); i += 11) {
    const LidarPoint& p = scan.points[i];
    const double d = meshDistance(world->mesh(), fastMotion(scan.stamp + p.dt) * kT_B_L * p.p_L.cast<double>());
    sq += d * d;
    ++n;
    outliers += d > 5.0 * c.range_noise;
  }
  const double rms = std::sqrt(sq / n);
  EXPECT_GT(rms, 0.5 * c.range_noise);   // the noise is there...
  EXPECT_LT(rms, 1.2 * c.range_noise);   // ...and not more (distance to the plane <= range error)
  EXPECT_LT(outliers, n / 100);
}

TEST(LidarModel, MotionDistortsTheSweep) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  c.noiseless = true;
  LidarModel moving(c, kT_B_L, 3, 100.0), still(c, kT_B_L, 3, 100.0);
  const LidarScan a = moving.nextSweep(*world, fastMotion);
  const LidarScan b = still.nextSweep(*world, staticPose);
  ASSERT_DOUBLE_EQ(a.stamp, b.stamp);
  // Taking every point at the stamp's pose (no deskew) puts the late points far off the mesh.
  double max_off = 0.0;
  for (std::size_t i = 0; i < a.points.size(); i += 13) {
    const Vec3 p_M = fastMotion(a.stamp) * kT_B_L * a.points[i].p_L.cast<double>();
    max_off = std::max(max_off, meshDistance(world->mesh(), p_M));
  }
  EXPECT_GT(max_off, 0.5);
  // And the points differ from those of the static sweep at the same stamp and start pose.
  EXPECT_NE(a.points.size(), 0u);
  double diff = 0.0;
  const std::size_t n = std::min(a.points.size(), b.points.size());
  for (std::size_t i = n / 2; i < n; i += 97) diff = std::max(diff, double((a.points[i].p_L - b.points[i].p_L).norm()));
  EXPECT_GT(diff, 0.5);
}

TEST(LidarModel, TimingRingsAndFreeRunningPhase) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  LidarModel lidar(c, kT_B_L, 4, 100.0);
  std::set<long> first_azimuths;
  double prev_stamp = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double expect_stamp = lidar.nextStamp();
    const LidarScan s = lidar.nextSweep(*world, staticPose);
    EXPECT_DOUBLE_EQ(s.stamp, expect_stamp);
    EXPECT_GE(s.stamp, 100.0);
    if (k > 0) {
      EXPECT_NEAR(s.stamp - prev_stamp, 0.1, 0.002);
    }
    prev_stamp = s.stamp;
    std::set<int> rings;
    float last_dt = -1.0f;
    for (const auto& p : s.points) {
      EXPECT_GE(p.dt, last_dt);  // points come in firing order
      last_dt = p.dt;
      EXPECT_LT(p.dt, 0.1f);
      rings.insert(p.ring);
      EXPECT_GE(p.p_L.norm(), c.min_range);
    }
    EXPECT_EQ(rings.size(), 16u);
    // VLP-16: about 1808 columns of 16 lasers, of which the room returns most.
    EXPECT_GT(s.points.size(), 25000u);
    EXPECT_LT(s.points.size(), 16u * 1820u);
    // Azimuth of the first column (in units of 0.001 deg) differs from sweep to sweep.
    const auto& p0 = s.points.front();
    first_azimuths.insert(std::lround(std::atan2(-p0.p_L.y(), p0.p_L.x()) * 180.0 / M_PI * 1000.0));
  }
  EXPECT_GE(first_azimuths.size(), 4u);
}

TEST(LidarModel, Os164Preset) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  c.model = "os1-64";
  LidarModel lidar(c, kT_B_L, 5, 100.0);
  const LidarScan s = lidar.nextSweep(*world, staticPose);
  std::set<int> rings;
  for (const auto& p : s.points) rings.insert(p.ring);
  EXPECT_EQ(rings.size(), 64u);
  EXPECT_GT(s.points.size(), 50000u);
  EXPECT_LE(s.points.size(), 64u * 1030u);
}

TEST(LidarModel, GrazingReturnsDropOutAlongALongCorridor) {
  // A 200 m corridor: the walls far ahead are seen at grazing incidence and drop out.
  TriangleMesh m;
  test::addBox(m, {-100, -1.5, 0}, {100, 1.5, 3}, true, Material::kRock);
  const auto world = World::fromMesh(m);
  LidarModelConfig c;
  LidarModel lidar(c, kT_B_L, 6, 100.0);
  const LidarScan s = lidar.nextSweep(*world, [](double) { return makePose(Mat3::Identity(), Vec3(0, 0, 0.4)); });
  double max_range = 0.0;
  for (const auto& p : s.points) max_range = std::max(max_range, double(p.p_L.norm()));
  EXPECT_LT(max_range, 60.0);
  EXPECT_GT(max_range, 10.0);
}

TEST(LidarModel, RejectsALidarInsideTheBodyBox) {
  LidarModelConfig c;
  EXPECT_THROW(LidarModel(c, Pose::Identity(), 1, 0.0), std::invalid_argument);
  c.mask_body = false;
  EXPECT_NO_THROW(LidarModel(c, Pose::Identity(), 1, 0.0));
}

TEST(LidarModel, Os0PresetsSpan90DegreesUniformly) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (const auto& [model, rings] : {std::pair<const char*, std::size_t>{"os0-64", 64}, {"os0-128", 128}}) {
    const LidarSpec sp = lidarSpec(model, 10.0);
    ASSERT_EQ(sp.elevations.size(), rings) << model;
    EXPECT_NEAR(sp.elevations.front(), -45.0 * kDeg, 1e-12);
    EXPECT_NEAR(sp.elevations.back(), 45.0 * kDeg, 1e-12);
    const double step = 90.0 * kDeg / (rings - 1.0);
    for (std::size_t i = 1; i < rings; ++i) EXPECT_NEAR(sp.elevations[i] - sp.elevations[i - 1], step, 1e-12);
    EXPECT_NEAR(sp.firing_period, 1.0 / 10240.0, 1e-15);
    EXPECT_DOUBLE_EQ(sp.max_range, 50.0);
  }
  EXPECT_NEAR(lidarSpec("os0-64", 10.0, 512).firing_period, 1.0 / 5120.0, 1e-15);
  // A sweep in the box room: 64 rings whose measured elevations span -45..+45 deg, 512 columns.
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  c.model = "os0-64";
  c.columns = 512;
  c.noiseless = true;
  c.mask_body = false;
  const Pose T_B_L = makePose(Mat3::Identity(), Vec3(0.0, 0.0, 0.1));
  LidarModel lidar(c, T_B_L, 3, 100.0);
  const LidarScan s = lidar.nextSweep(*world, [](double) { return makePose(Mat3::Identity(), Vec3(-2.0, -3.0, 1.3)); });
  std::set<int> rings;
  double el_min = 1.0, el_max = -1.0;
  std::set<float> times;
  for (const auto& p : s.points) {
    rings.insert(p.ring);
    const double el = std::atan2(p.p_L.z(), std::hypot(p.p_L.x(), p.p_L.y()));
    el_min = std::min(el_min, el);
    el_max = std::max(el_max, el);
    EXPECT_NEAR(el, lidar.spec().elevations[p.ring], 1e-4);
    times.insert(p.dt);
  }
  EXPECT_EQ(rings.size(), 64u);
  EXPECT_NEAR(el_min, -45.0 * kDeg, 1e-4);
  EXPECT_NEAR(el_max, 45.0 * kDeg, 1e-4);
  EXPECT_NEAR(static_cast<double>(times.size()), 512.0, 2.0);
}

TEST(LidarModel, Hdl64PresetHasTheHdl64eElevations) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const LidarSpec sp = lidarSpec("hdl64", 10.0);
  ASSERT_EQ(sp.elevations.size(), 64u);
  EXPECT_NEAR(sp.elevations.front(), -24.8 * kDeg, 1e-12);
  EXPECT_NEAR(sp.elevations.back(), 2.0 * kDeg, 1e-12);
  EXPECT_NEAR(sp.elevations[32] - sp.elevations[31], (8.83 - 8.0 - 1.0 / 3.0) * kDeg, 1e-9);  // the gap between the blocks
  for (std::size_t i = 33; i < 64; ++i) EXPECT_NEAR(sp.elevations[i] - sp.elevations[i - 1], kDeg / 3.0, 1e-12);
  for (std::size_t i = 1; i < 32; ++i) EXPECT_NEAR(sp.elevations[i] - sp.elevations[i - 1], (24.8 - 8.83) / 31.0 * kDeg, 1e-12);
  EXPECT_NEAR(1.0 / (10.0 * sp.firing_period), 2083.3, 0.1);  // columns per revolution at 10 Hz
  EXPECT_DOUBLE_EQ(sp.max_range, 120.0);
  EXPECT_NEAR(lidarSpec("hdl64", 10.0, 1024).firing_period, 1.0 / 10240.0, 1e-15);
}

// Deskewed output: every point, placed with the pose at the scan stamp, lies on the mesh
// (while spinning at 1.5 rad/s and driving 1 m/s); dt is 0 everywhere; the raw sweep of the
// same seed holds the same returns at their firing poses.
TEST(LidarModel, MotionCompensatedPointsLieOnTheMeshAtTheStampPose) {
  const auto world = World::fromMesh(test::boxRoom());
  LidarModelConfig c;
  c.noiseless = true;
  LidarModelConfig cc = c;
  cc.motion_compensated = true;
  LidarModel raw_lidar(c, kT_B_L, 4, 100.0), comp_lidar(cc, kT_B_L, 4, 100.0);
  const LidarScan raw = raw_lidar.nextSweep(*world, fastMotion), comp = comp_lidar.nextSweep(*world, fastMotion);
  ASSERT_EQ(raw.points.size(), comp.points.size());
  ASSERT_GT(comp.points.size(), 20000u);
  EXPECT_EQ(comp.time_source, PointTimeSource::kNone);
  const Pose T_M_L0 = fastMotion(comp.stamp) * kT_B_L;
  double max_d = 0.0, max_raw_at_stamp = 0.0;
  for (std::size_t i = 0; i < comp.points.size(); i += 7) {
    ASSERT_EQ(comp.points[i].dt, 0.0f);
    max_d = std::max(max_d, meshDistance(world->mesh(), T_M_L0 * comp.points[i].p_L.cast<double>()));
    const Vec3 raw_M = fastMotion(raw.stamp + raw.points[i].dt) * kT_B_L * raw.points[i].p_L.cast<double>();
    EXPECT_LT((raw_M - T_M_L0 * comp.points[i].p_L.cast<double>()).norm(), 1e-4);
    max_raw_at_stamp = std::max(max_raw_at_stamp, meshDistance(world->mesh(), T_M_L0 * raw.points[i].p_L.cast<double>()));
  }
  EXPECT_LT(max_d, 1e-3);
  EXPECT_GT(max_raw_at_stamp, 0.5);  // without compensation the stamp pose does not fit
}

}  // namespace
}  // namespace lion::sim
