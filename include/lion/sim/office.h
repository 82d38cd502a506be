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

}  // namespace lion::sim
