#include "lion/sim/tiles.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>

namespace lion::sim {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

Eigen::Vector2d direction(int d) {
  switch (((d % 4) + 4) % 4) {
    case 0: return {1.0, 0.0};
    case 1: return {0.0, 1.0};
    case 2: return {-1.0, 0.0};
    default: return {0.0, -1.0};
  }
}

unsigned baseOpenings(char type) {
  switch (type) {
    case 'S': return 0b0101u;  // E W
    case 'B': return 0b0011u;  // E N
    case 'T': return 0b0111u;  // E N W
    case 'X': return 0b1111u;
    case 'D': return 0b0001u;  // E
    case 'R': return 0b0101u;  // E W
    default: return 0u;
  }
}

}  // namespace

unsigned TileCell::openings() const {
  const unsigned base = baseOpenings(type);
  unsigned out = 0;
  for (int d = 0; d < 4; ++d)
    if (base & (1u << d)) out |= 1u << ((d + rotation) % 4);
  return out;
}

std::vector<std::vector<TileCell>> parseTileRows(const std::vector<std::string>& rows) {
  std::vector<std::vector<TileCell>> grid;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::istringstream in(rows[r]);
    std::string tok;
    std::vector<TileCell> row;
    while (in >> tok) {
      TileCell c;
      if (tok == ".") {
        row.push_back(c);
        continue;
      }
      const bool ok = tok.size() == 2 && std::string("SBTXDR").find(tok[0]) != std::string::npos && tok[1] >= '0' && tok[1] <= '3';
      if (!ok) {
        throw ConfigError("tiles.rows", "row " + std::to_string(r) + ": bad tile token '" + tok +
                                            "' (expected <S|B|T|X|D|R><0-3> or '.')");
      }
      c.type = tok[0];
      c.rotation = tok[1] - '0';
      row.push_back(c);
    }
    grid.push_back(std::move(row));
  }
  return grid;
}

Layout buildTilesLayout(const TilesSpec& spec) {
  const auto grid = parseTileRows(spec.rows);
  const double L = spec.tile_size, w = spec.tunnel_width, h = spec.tunnel_height;
  const double arch = std::min(spec.arch_radius, 0.5 * std::min(w, h));
  const Eigen::Vector2d origin(spec.origin[0], spec.origin[1]);
  auto cellAt = [&](int r, int q) -> TileCell {
    if (r < 0 || q < 0 || r >= static_cast<int>(grid.size()) || q >= static_cast<int>(grid[static_cast<std::size_t>(r)].size())) return {};
    return grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(q)];
  };
  // Neighbour offsets (row, col) of each direction; rows grow southwards.
  const int dr[4] = {0, -1, 0, 1}, dq[4] = {1, 0, -1, 0};

  Layout layout;
  layout.rough = true;
  int unmatched = 0;
  for (int r = 0; r < static_cast<int>(grid.size()); ++r) {
    for (int q = 0; q < static_cast<int>(grid[static_cast<std::size_t>(r)].size()); ++q) {
      const TileCell cell = cellAt(r, q);
      if (cell.type == '.') continue;
      const Eigen::Vector2d c = origin + Eigen::Vector2d(q * L, -r * L);
      const unsigned open = cell.openings();
      bool joined[4];
      for (int d = 0; d < 4; ++d) {
        joined[d] = false;
        if (!(open & (1u << d))) continue;
        const TileCell nb = cellAt(r + dr[d], q + dq[d]);
        joined[d] = (nb.openings() & (1u << ((d + 2) % 4))) != 0;
        if (!joined[d]) ++unmatched;
      }
      // Arms overlap the neighbour by w/2 where it opens back; otherwise rock closes them
      // at the tile edge.
      auto arm = [&](int d, double from) {
        const Eigen::Vector2d u = direction(d);
        const Eigen::Vector2d a = c + from * u;
        const Eigen::Vector2d b = c + (0.5 * L + (joined[d] ? 0.5 * w : 0.0)) * u;
        layout.free.push_back({Shape2::segment(a, b, w), h, arch});
      };
      const bool junction = cell.type == 'T' || cell.type == 'X';
      if (cell.type == 'B') {
        // Quarter ring around the tile corner between the two open sides.
        const int d0 = cell.rotation % 4;  // first open side (E at rotation 0), second is d0 + 1
        const Eigen::Vector2d corner = c + 0.5 * L * (direction(d0) + direction(d0 + 1));
        const double a0 = kHalfPi * (d0 + 2);
        layout.free.push_back({Shape2::arc(corner, 0.5 * (L - w), 0.5 * (L + w), a0, kHalfPi), h, arch});
        for (int d : {d0, (d0 + 1) % 4}) {
          if (!joined[d]) continue;
          const Eigen::Vector2d u = direction(d);
          layout.free.push_back({Shape2::segment(c + (0.5 * L - 0.5 * w) * u, c + (0.5 * L + 0.5 * w) * u, w), h, arch});
        }
        continue;
      }
      if (cell.type == 'D') {
        const int d0 = cell.rotation % 4;
        arm(d0, -0.5 * w);
        layout.corridors.push_back({c, c + 0.5 * L * direction(d0), w, h, 0.5 * w});
        continue;
      }
      if (cell.type == 'R') {
        const int d0 = cell.rotation % 4;
        const Eigen::Vector2d u = direction(d0);
        const double s = spec.room_size;
        layout.free.push_back({Shape2::box(c, Eigen::Vector2d(0.5 * s, 0.5 * s), std::atan2(u.y(), u.x())), spec.room_height,
                               std::min(arch, 0.5 * s)});
        for (int d : {d0, (d0 + 2) % 4}) {
          arm(d, 0.0);
          layout.corridors.push_back({c + 0.5 * s * direction(d), c + 0.5 * L * direction(d), w, h, 0.5});
        }
        layout.corridors.push_back({c - 0.5 * s * u, c + 0.5 * s * u, s, spec.room_height, 0.5 * w + 0.5});
        continue;
      }
      // S, T, X: arms from the centre (straight: one piece edge to edge).
      if (cell.type == 'S') {
        const int d0 = cell.rotation % 4;
        const Eigen::Vector2d u = direction(d0);
        const Eigen::Vector2d a = c - (0.5 * L + (joined[(d0 + 2) % 4] ? 0.5 * w : 0.0)) * u;
        const Eigen::Vector2d b = c + (0.5 * L + (joined[d0] ? 0.5 * w : 0.0)) * u;
        layout.free.push_back({Shape2::segment(a, b, w), h, arch});
        layout.corridors.push_back({c - 0.5 * L * u, c + 0.5 * L * u, w, h, 0.0});
        continue;
      }
      for (int d = 0; d < 4; ++d) {
        if (!(open & (1u << d))) continue;
        arm(d, -0.5 * w);
        layout.corridors.push_back({c, c + 0.5 * L * direction(d), w, h, junction ? w : 0.0});
      }
    }
  }
  if (unmatched > 0) spdlog::info("tiles: {} tile opening(s) lead nowhere and are closed by rock", unmatched);
  return layout;
}

}  // namespace lion::sim
