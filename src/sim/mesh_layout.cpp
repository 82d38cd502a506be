#include "lion/sim/mesh_layout.h"

#include <algorithm>
#include <cmath>

namespace lion::sim {
Shape2 Shape2::box(const Eigen::Vector2d& c, const Eigen::Vector2d& half, double angle) {
  Shape2 s;
  s.kind = Kind::kBox;
  s.center = c;
  s.half = half;
  s.angle = angle;
  return s;
}

Shape2 Shape2::segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width, double extend) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  return box(0.5 * (a + b), Eigen::Vector2d(0.5 * len + extend, 0.5 * width), std::atan2(d.y(), d.x()));
}

Shape2 Shape2::arc(const Eigen::Vector2d& c, double r_inner, double r_outer, double a0, double sweep) {
  Shape2 s;
  s.kind = Kind::kArc;
  s.center = c;
  s.r_inner = r_inner;
  s.r_outer = r_outer;
  s.a0 = a0;
  s.sweep = sweep;
  return s;
}

double Shape2::signedDistance(const Eigen::Vector2d& p) const {
  if (kind == Kind::kBox) {
    const double c = std::cos(angle), s = std::sin(angle);
    const Eigen::Vector2d d = p - center;
    const Eigen::Vector2d q(std::abs(c * d.x() + s * d.y()) - half.x(), std::abs(-s * d.x() + c * d.y()) - half.y());
    const Eigen::Vector2d qp = q.cwiseMax(0.0);
    return qp.norm() + std::min(std::max(q.x(), q.y()), 0.0);
  }
  // Ring sector (sweep <= pi): annulus intersected with the wedge between the two rays
  // a0 and a0 + sweep (two half-planes through the centre).
  const Eigen::Vector2d d = p - center;
  const double mid = 0.5 * (r_inner + r_outer), half_w = 0.5 * (r_outer - r_inner);
  const double d_ring = std::abs(d.norm() - mid) - half_w;
  const Eigen::Vector2d u0(std::cos(a0), std::sin(a0)), u1(std::cos(a0 + sweep), std::sin(a0 + sweep));
  const double left_of_u0 = u0.x() * d.y() - u0.y() * d.x();
  const double right_of_u1 = d.x() * u1.y() - d.y() * u1.x();
  return std::max(d_ring, std::max(-left_of_u0, -right_of_u1));
}

void Shape2::bounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
  if (kind == Kind::kBox) {
    const double c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
    const Eigen::Vector2d e(c * half.x() + s * half.y(), s * half.x() + c * half.y());
    lo = center - e;
    hi = center + e;
    return;
  }
  lo = center - Eigen::Vector2d::Constant(r_outer);
  hi = center + Eigen::Vector2d::Constant(r_outer);
}

}  // namespace lion::sim
