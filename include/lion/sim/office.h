#pragma once
/// Layout of an office: corridors along a path of segments, features placed by a seeded RNG.
#include <cstdint>

#include "lion/sim/mesh_layout.h"
#include "lion/sim/world_spec.h"

namespace lion::sim {

/// One parsed office segment token.
struct OfficeSegment {
  enum class Kind { kFeatures, kPlain, kRoom, kLeft, kRight };
  Kind kind = Kind::kPlain;
  double length = 0.0;  ///< [m] (0 for corners)
};

/// Parses OfficeSpec::segments; throws ConfigError (key office.segments) on a bad token.
std::vector<OfficeSegment> parseOfficeSegments(const std::vector<std::string>& segments);

Layout buildOfficeLayout(const OfficeSpec& spec, std::uint64_t seed);

/// The office's path: where it ends (its closed far end), the heading there, and one 2-D
/// region per segment covering the segment with its rooms, recesses and side openings.
struct OfficePath {
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  double heading = 0.0;                ///< [rad]
  std::vector<Shape2> pieces;
};
OfficePath officePath(const OfficeSpec& spec);

/// World kind office-tunnel (office_tunnel.cpp): the office, then the tile tunnel whose first
/// tile of the first row starts (its west edge) at the office's end, centred on its axis
/// (tiles.origin is ignored); rock noise and floor unevenness fade out towards the office.
Layout buildOfficeTunnelLayout(const OfficeSpec& office, const TilesSpec& tiles, std::uint64_t seed);
/// "" when the two fit together (the office ends heading +x, the first tile opens west).
std::string officeTunnelProblem(const OfficeSpec& office, const TilesSpec& tiles);

}  // namespace lion::sim
