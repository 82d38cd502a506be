#pragma once
// Synthetic structured scenes for the lidar tests: points sampled uniformly (area
// weighted) on axis-aligned rectangles, with a fixed seed.
#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "lion/core/se3.h"
#include "lion/core/types.h"

namespace lion::test {

/// An axis-aligned rectangle: fixed coordinate `axis` = `value`, spanning [lo, hi] in the
/// other two axes.
struct Rect {
  int axis;
  double value;
  Vec3 lo, hi;
  double area() const {
    const Vec3 d = hi - lo;
    return axis == 0 ? d.y() * d.z() : axis == 1 ? d.x() * d.z() : d.x() * d.y();
  }
};

/// The six faces of an axis-aligned box [lo, hi].
inline std::vector<Rect> boxFaces(const Vec3& lo, const Vec3& hi) {
  std::vector<Rect> r;
  for (int a = 0; a < 3; ++a) {
    r.push_back({a, lo[a], lo, hi});
    r.push_back({a, hi[a], lo, hi});
  }
  return r;
}

/// Samples n points on the rectangles (area weighted), plus isotropic noise sigma [m].
inline std::vector<Vec3> samplePoints(const std::vector<Rect>& rects, std::size_t n, unsigned seed,
                                      double sigma = 0.0) {
  std::mt19937 rng(seed);
  std::vector<double> areas;
  for (const auto& r : rects) areas.push_back(r.area());
  std::discrete_distribution<std::size_t> pick(areas.begin(), areas.end());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Rect& r = rects[pick(rng)];
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = a == r.axis ? r.value : r.lo[a] + u(rng) * (r.hi[a] - r.lo[a]);
    if (sigma > 0.0) p += sigma * Vec3(g(rng), g(rng), g(rng));
    pts.push_back(p);
  }
  return pts;
}

/// A 12 x 8 x 3 m room with a pillar and a low box inside; the frame origin is 1 m above
/// the floor near the middle (like a sensor).
inline std::vector<Rect> structuredRoom() {
  std::vector<Rect> r = boxFaces(Vec3(-6, -4, -1), Vec3(6, 4, 2));
  for (const auto& f : boxFaces(Vec3(1.0, 1.0, -1.0), Vec3(2.0, 1.5, 2.0))) r.push_back(f);
  for (const auto& f : boxFaces(Vec3(-3.0, -2.5, -1.0), Vec3(-2.0, -1.0, 0.0))) r.push_back(f);
  return r;
}

inline std::vector<Vec3> transformPoints(const Pose& T, const std::vector<Vec3>& pts) {
  std::vector<Vec3> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(T * p);
  return out;
}

/// A lidar scan of n points of the structured room seen from T_W_L, stamped `stamp`, without
/// per-point times.
inline LidarScan roomScan(const Pose& T_W_L, double stamp, std::size_t n, unsigned seed) {
  LidarScan scan;
  scan.stamp = stamp;
  scan.time_source = PointTimeSource::kNone;
  for (const Vec3& p : transformPoints(T_W_L.inverse(), samplePoints(structuredRoom(), n, seed))) {
    LidarPoint lp;
    lp.p_L = p.cast<float>();
    scan.points.push_back(lp);
  }
  return scan;
}

/// Rotation error [deg] and translation error [m] between two poses.
inline double rotationErrorDeg(const Pose& a, const Pose& b) {
  return rotationAngleBetween(a.linear(), b.linear()) * 180.0 / M_PI;
}
inline double translationError(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }

}  // namespace lion::test
