// WalkGrid: a map's walkability at walk-tile resolution (8 x 8 px cells), with the sidecar data
// of the competition maps: start locations, neutral units (resources and obstacles), ground
// heights. Readers for the Moving AI octile format and the BWAPI dump sidecars
// (docs/formats.md). Every reader throws ParseError naming the file, line and what is wrong.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "staralgo/core/types.h"

namespace staralgo::mapping {

inline constexpr int kWalkCellPx = 8;
inline constexpr int kBuildTilePx = 32;
/// Largest grid side accepted (walk cells). Brood War maps are at most 1024; 2048 leaves room
/// for other games' grids and keeps an analysis near a second and under 100 MB (docs/formats.md,
/// bounds; the reliability issue measured up to 20 s and 420 MB for a 4096-cell side).
inline constexpr int kMaxGridSide = 2048;

/// A neutral unit of a BWAPI dump: mineral field (176-178), geyser (188) or other.
struct Neutral {
  int type_id = 0;
  int resources = 0;
  int tile_x = 0, tile_y = 0, tile_w = 0, tile_h = 0;
  bool is_mineral() const noexcept { return type_id >= 176 && type_id <= 178; }
  bool is_geyser() const noexcept { return type_id == 188; }
};

struct WalkGrid {
  std::string name;
  int width = 0, height = 0;            ///< in walk cells
  std::vector<std::uint8_t> walkable;   ///< row-major, 1 = walkable
  std::vector<Position> starts;         ///< start locations, px (town-hall centre)
  std::vector<Neutral> neutrals;
  int height_tiles_w = 0, height_tiles_h = 0;
  std::vector<std::uint8_t> ground_height;  ///< per build tile (0 low .. 5), empty when unknown

  bool inside(int x, int y) const noexcept { return x >= 0 && y >= 0 && x < width && y < height; }
  bool is_walkable(int x, int y) const noexcept { return inside(x, y) && walkable[static_cast<std::size_t>(y) * width + x]; }
  /// Ground height level of a walk cell (odd doodad levels rounded down), 0 when unknown.
  int height_level(int x, int y) const noexcept;
  /// Marks mineral fields, geysers and neutral buildings as blocked.
  void block_neutrals();
};

/// Reads an octile `.map` file (`.`, `G`, `S` passable; `@`, `O`, `T`, `W` blocked).
WalkGrid read_octile_map(const std::string& path);
/// Same, from text; `source` names it in errors.
WalkGrid parse_octile_map(const std::string& text, const std::string& source);
/// Reads the sidecars `<stem>.starts.txt`, `.neutrals.txt`, `.height.txt` next to a `.map` file
/// when they exist (a missing sidecar is not an error; a malformed one is).
void read_sidecars(WalkGrid& grid, const std::string& map_path);
void parse_starts(WalkGrid& grid, const std::string& text, const std::string& source);
void parse_neutrals(WalkGrid& grid, const std::string& text, const std::string& source);
void parse_heights(WalkGrid& grid, const std::string& text, const std::string& source);

/// Reads a map and its sidecars and blocks neutrals: what `staralgo map analyze` does.
WalkGrid load_map(const std::string& path);

}  // namespace staralgo::mapping
