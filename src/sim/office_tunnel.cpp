// World kind office-tunnel: an office (the `office:` section) whose far end opens into a
// rough tile tunnel (the `tiles:` section), e.g. a building walked through into a tunnel.
#include <cmath>

#include "lion/sim/office.h"
#include "lion/sim/tiles.h"

namespace lion::sim {
namespace {
constexpr double kHalfPi = 1.5707963267948966;
constexpr double kTwoPi = 4.0 * kHalfPi;
constexpr double kOpeningReach = 3.5;  // [m] office side openings reach this far beyond the corridor wall
}  // namespace

OfficePath officePath(const OfficeSpec& spec) {
  const auto segs = parseOfficeSegments(spec.segments);
  OfficePath out;
  const double cw = spec.corridor_width;
  Eigen::Vector2d p(spec.origin[0], spec.origin[1]);
  double heading = spec.heading;
  for (const OfficeSegment& s : segs) {
    const Eigen::Vector2d u(std::cos(heading), std::sin(heading));
    switch (s.kind) {
      case OfficeSegment::Kind::kFeatures:
      case OfficeSegment::Kind::kPlain:
        out.pieces.push_back(Shape2::segment(p, p + s.length * u, cw + 2.0 * kOpeningReach));
        p += s.length * u;
        break;
      case OfficeSegment::Kind::kRoom:
        out.pieces.push_back(Shape2::segment(p, p + s.length * u, spec.room_width));
        p += s.length * u;
        break;
      case OfficeSegment::Kind::kLeft:
      case OfficeSegment::Kind::kRight: {
        const Eigen::Vector2d c = p + 0.5 * cw * u;
        out.pieces.push_back(Shape2::box(c, Eigen::Vector2d::Constant(0.5 * cw + kOpeningReach), heading));
        heading += s.kind == OfficeSegment::Kind::kLeft ? kHalfPi : -kHalfPi;
        p = c + 0.5 * cw * Eigen::Vector2d(std::cos(heading), std::sin(heading));
        break;
      }
    }
  }
  out.end = p;
  out.heading = heading;
  return out;
}

std::string officeTunnelProblem(const OfficeSpec& office, const TilesSpec& tiles) {
  const OfficePath path = officePath(office);
  const double h = std::remainder(path.heading, kTwoPi);
  if (std::abs(h) > 1e-6) return "office-tunnel: the office path must end heading along +x (its corners must cancel)";
  const auto grid = parseTileRows(tiles.rows);
  if (grid.empty() || grid.front().empty() || !(grid.front().front().openings() & 0b0100u)) {
    return "office-tunnel: the first tile of the first row must open to the west (S0, X0, R0, T0, T1, T3, B1, B2 or D2)";
  }
  return "";
}

Layout buildOfficeTunnelLayout(const OfficeSpec& office, const TilesSpec& tiles_in, std::uint64_t seed) {
  const OfficePath path = officePath(office);
  Layout layout = buildOfficeLayout(office, seed);
  layout.corridors.clear();  // tunnel props belong to the tunnel only
  // The first tile of the first row starts (its west edge) at the office's end, on its axis.
  TilesSpec tiles = tiles_in;
  tiles.origin = {path.end.x() + 0.5 * tiles.tile_size, path.end.y()};
  const Layout tunnel = buildTilesLayout(tiles);
  // A short connector through the portal: the office corridor reaching 1 m into the tunnel
  // (two volumes that only touch would leave a membrane at their common face).
  layout.free.push_back({Shape2::segment(path.end - Eigen::Vector2d(1.0, 0.0), path.end + Eigen::Vector2d(1.0, 0.0),
                                         office.corridor_width),
                         office.height, 0.0});
  layout.free.insert(layout.free.end(), tunnel.free.begin(), tunnel.free.end());
  layout.solid.insert(layout.solid.end(), tunnel.solid.begin(), tunnel.solid.end());
  layout.corridors.insert(layout.corridors.end(), tunnel.corridors.begin(), tunnel.corridors.end());
  layout.boxes.insert(layout.boxes.end(), tunnel.boxes.begin(), tunnel.boxes.end());
  // Rock in the tunnel, smooth office construction (no wall noise, flat floor) in the office.
  layout.rough = true;
  layout.wall_material = Material::kRock;
  layout.ceiling_material = Material::kRock;
  layout.smooth = path.pieces;
  layout.smooth_wall_material = Material::kWall;
  layout.smooth_ceiling_material = Material::kConcrete;
  return layout;
}

}  // namespace lion::sim
