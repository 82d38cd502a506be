#include "lion/sim/office.h"

#include <cmath>
#include <sstream>

#include "lion/config/field.h"
#include "lion/sim/random.h"

namespace lion::sim {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kDoorWidth = 0.9, kDoorDepth = 0.15, kDoorHeight = 2.1;  // [m]
constexpr double kRecessWidth = 1.5, kRecessDepth = 0.5;                 // [m]
constexpr double kOpeningWidth = 1.6, kOpeningDepth = 3.0;               // [m]
constexpr double kOverlap = 0.05;  // [m] free volumes reach this far into their neighbours

Eigen::Vector2d dirOf(double heading) { return {std::cos(heading), std::sin(heading)}; }

struct Builder {
  const OfficeSpec& spec;
  Rng rng;
  Layout layout;

  // A feature on wall side `side` (+1 left, -1 right of the direction u) at centre `p` of
  // the wall line; `n` is the outward wall normal.
  void addFeature(const Eigen::Vector2d& p, const Eigen::Vector2d& u, const Eigen::Vector2d& n) {
    const double total = spec.door_weight + spec.recess_weight + spec.opening_weight + spec.furniture_weight;
    double pick = rng.uniform(0.0, total);
    const double yaw = std::atan2(u.y(), u.x());
    auto cut = [&](double width, double depth, double z_top) {
      const Eigen::Vector2d c = p + 0.5 * (depth - kOverlap) * n;
      layout.free.push_back({Shape2::box(c, Eigen::Vector2d(0.5 * width, 0.5 * (depth + kOverlap)), yaw), z_top, 0.0});
    };
    if ((pick -= spec.door_weight) < 0.0) {
      cut(kDoorWidth, kDoorDepth, kDoorHeight);
    } else if ((pick -= spec.recess_weight) < 0.0) {
      cut(kRecessWidth, kRecessDepth, spec.height);
    } else if ((pick -= spec.opening_weight) < 0.0) {
      cut(kOpeningWidth, kOpeningDepth, spec.height);
    } else {
      PropBox b;
      b.size = Eigen::Vector3d(rng.uniform(0.6, 1.6), rng.uniform(0.35, 0.6), rng.uniform(0.7, 1.9));
      b.center = p - (0.5 * b.size.y() + 0.02) * n;
      b.yaw = yaw;
      b.material = rng.bernoulli(0.5) ? Material::kWood : Material::kMetal;
      layout.boxes.push_back(b);
    }
  }

  // Features along both walls of a straight piece from a, direction u, length len, width wd.
  void addFeatures(const Eigen::Vector2d& a, const Eigen::Vector2d& u, double len, double wd) {
    const Eigen::Vector2d left(-u.y(), u.x());
    for (int side : {1, -1}) {
      const Eigen::Vector2d n = side * left;
      double t = 0.9 + rng.uniform(0.0, spec.feature_spacing);  // features stay inside their segment
      while (t < len - 0.9) {
        addFeature(a + t * u + 0.5 * wd * n, u, n);
        t += spec.feature_spacing * rng.uniform(0.6, 1.4);
      }
    }
  }
};

}  // namespace

std::vector<OfficeSegment> parseOfficeSegments(const std::vector<std::string>& segments) {
  std::vector<OfficeSegment> out;
  for (const auto& s : segments) {
    std::istringstream in(s);
    std::string kind;
    in >> kind;
    OfficeSegment seg;
    if (kind == "left" || kind == "right") {
      seg.kind = kind == "left" ? OfficeSegment::Kind::kLeft : OfficeSegment::Kind::kRight;
    } else if (kind == "features" || kind == "plain" || kind == "room") {
      seg.kind = kind == "features" ? OfficeSegment::Kind::kFeatures
                 : kind == "plain"  ? OfficeSegment::Kind::kPlain
                                    : OfficeSegment::Kind::kRoom;
      if (!(in >> seg.length) || !(seg.length > 0.0) || !std::isfinite(seg.length) || seg.length > 10000.0) {
        throw ConfigError("office.segments", "'" + s + "': expected '" + kind + " <length in m, > 0>'");
      }
    } else {
      throw ConfigError("office.segments", "'" + s + "': expected features L | plain L | room L | left | right");
    }
    std::string rest;
    if (in >> rest) throw ConfigError("office.segments", "'" + s + "': unexpected '" + rest + "'");
    out.push_back(seg);
  }
  return out;
}

Layout buildOfficeLayout(const OfficeSpec& spec, std::uint64_t seed) {
  const auto segs = parseOfficeSegments(spec.segments);
  Builder b{spec, Rng(seed), {}};
  b.layout.rough = false;
  b.layout.wall_material = Material::kWall;
  b.layout.ceiling_material = Material::kConcrete;
  const double cw = spec.corridor_width;
  Eigen::Vector2d p(spec.origin[0], spec.origin[1]);
  double heading = spec.heading;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const OfficeSegment& s = segs[i];
    const Eigen::Vector2d u = dirOf(heading);
    // Pieces reach into the previous/next piece, but not beyond the two closed ends.
    const double back = i == 0 ? 0.0 : 0.5 * cw;
    const double fwd = i + 1 == segs.size() ? 0.0 : 0.5 * cw;
    switch (s.kind) {
      case OfficeSegment::Kind::kFeatures:
      case OfficeSegment::Kind::kPlain: {
        const Eigen::Vector2d a = p - back * u, e = p + (s.length + fwd) * u;
        b.layout.free.push_back({Shape2::segment(a, e, cw), spec.height, 0.0});
        if (s.kind == OfficeSegment::Kind::kFeatures) {
          b.addFeatures(p, u, s.length, cw);
          b.layout.corridors.push_back({p, p + s.length * u, cw, spec.height, 0.5});
        }
        p += s.length * u;
        break;
      }
      case OfficeSegment::Kind::kRoom: {
        const Eigen::Vector2d c = p + 0.5 * s.length * u;
        b.layout.free.push_back({Shape2::box(c, Eigen::Vector2d(0.5 * s.length, 0.5 * spec.room_width), heading),
                                 spec.room_height, 0.0});
        if (spec.furniture_weight > 0.0) {
          // A few pieces of furniture against the long walls of the room.
          const Eigen::Vector2d left(-u.y(), u.x());
          for (int side : {1, -1}) {
            for (double t = 1.0; t < s.length - 1.0; t += 2.5 * b.rng.uniform(0.7, 1.3)) {
              PropBox box;
              box.size = Eigen::Vector3d(b.rng.uniform(0.8, 1.6), b.rng.uniform(0.4, 0.8), b.rng.uniform(0.7, 1.8));
              box.center = p + t * u + side * (0.5 * spec.room_width - 0.5 * box.size.y() - 0.02) * left;
              box.yaw = heading;
              box.material = b.rng.bernoulli(0.5) ? Material::kWood : Material::kMetal;
              b.layout.boxes.push_back(box);
            }
          }
        }
        // Keep the path through the room connected to the corridors on either side.
        b.layout.free.push_back({Shape2::segment(p - back * u, p + (s.length + fwd) * u, cw), spec.height, 0.0});
        p += s.length * u;
        break;
      }
      case OfficeSegment::Kind::kLeft:
      case OfficeSegment::Kind::kRight: {
        const Eigen::Vector2d c = p + 0.5 * cw * u;
        b.layout.free.push_back({Shape2::box(c, Eigen::Vector2d::Constant(0.5 * cw), heading), spec.height, 0.0});
        heading += s.kind == OfficeSegment::Kind::kLeft ? kHalfPi : -kHalfPi;
        p = c + 0.5 * cw * dirOf(heading);
        break;
      }
    }
  }
  return b.layout;
}

}  // namespace lion::sim
