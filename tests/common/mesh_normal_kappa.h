#pragma once
// Estimator-independent observability of a world: kappa of A_tt = sum n n^T over the mesh
// normals one VLP-16-like sweep (16 rings -15..+15 deg, 0.4 deg azimuth) sees from 0.7 m
// above the floor at (x, y). Shared by the world and scenario tests.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "lion/sim/world.h"

namespace lion::test {

inline double meshNormalKappa(const sim::World& w, float x, float y) {
  const float z = w.floorHeight(x, y, 0.5f) + 0.7f;
  std::vector<sim::Ray> rays;
  for (int az = 0; az < 900; ++az) {
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0, a = az * 0.4 * M_PI / 180.0;
      sim::Ray r;
      r.origin_W = Eigen::Vector3f(x, y, z);
      r.dir_W = Eigen::Vector3d(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el)).cast<float>();
      rays.push_back(r);
    }
  }
  std::vector<sim::RayHit> hits;
  w.castRays(rays, hits);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (const auto& h : hits) {
    if (h.hit && h.range > 0.5f) A += h.normal_W.cast<double>() * h.normal_W.cast<double>().transpose();
  }
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A).eigenvalues();
  return ev(2) / ev(0);
}

}  // namespace lion::test
