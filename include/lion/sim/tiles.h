#pragma once
/// Layout of a tile-grid world (SubT-style tiles) and of a room-and-pillar mine.
#include <vector>

#include "lion/sim/mesh_layout.h"
#include "lion/sim/world_spec.h"

namespace lion::sim {

/// One parsed tile token ("S0", "X0", ".").
struct TileCell {
  char type = '.';   ///< S B T X D R or '.'
  int rotation = 0;  ///< quarter turns CCW
  /// Open sides after rotation, bit d for direction d (0 E, 1 N, 2 W, 3 S).
  unsigned openings() const;
};

/// Parses the rows of a TilesSpec; throws ConfigError (key tiles.rows) on a bad token.
std::vector<std::vector<TileCell>> parseTileRows(const std::vector<std::string>& rows);

Layout buildTilesLayout(const TilesSpec& spec);

}  // namespace lion::sim
