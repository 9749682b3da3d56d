#include "staralgo/mapping/walk_grid.h"
#include "staralgo/core/file_io.h"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "staralgo/core/checked.h"
#include "staralgo/core/error.h"

namespace staralgo::mapping {

namespace {


std::vector<std::string_view> lines_of(const std::string& text) {
  std::vector<std::string_view> out;
  std::string_view all(text);
  while (!all.empty()) {
    const auto nl = all.find('\n');
    std::string_view l = all.substr(0, nl);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    out.push_back(l);
    if (nl == std::string_view::npos) break;
    all.remove_prefix(nl + 1);
  }
  return out;
}

std::vector<int> ints_of(std::string_view line, const std::string& where) {
  std::vector<int> out;
  std::size_t i = 0;
  auto sep = [](char c) { return c == ' ' || c == '\t' || c == ','; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    if (i >= line.size()) break;
    long long v = 0;
    auto [p, ec] = std::from_chars(line.data() + i, line.data() + line.size(), v);
    if (ec == std::errc::result_out_of_range) throw ParseError(fmt::format("{}: '{}' is out of range", where, line.substr(i, 24)));
    if (ec != std::errc()) throw ParseError(fmt::format("{}: '{}' is not an integer", where, line.substr(i, 12)));
    i = static_cast<std::size_t>(p - line.data());
    if (i < line.size() && !sep(line[i])) throw ParseError(fmt::format("{}: unexpected character '{}'", where, line[i]));
    // Sidecar numbers are tiles, unit types and resource amounts: a billion is already absurd.
    out.push_back(static_cast<int>(checked_integer(static_cast<double>(v), -1000000000, 1000000000, where + " value")));
  }
  return out;
}

std::string stem_of(const std::string& map_path) {
  const std::string suffix = ".map";
  return map_path.size() > suffix.size() && map_path.compare(map_path.size() - suffix.size(), suffix.size(), suffix) == 0
             ? map_path.substr(0, map_path.size() - suffix.size())
             : map_path;
}

}  // namespace

int WalkGrid::height_level(int x, int y) const noexcept {
  if (ground_height.empty()) return 0;
  const int tx = x / 4, ty = y / 4;
  if (tx < 0 || ty < 0 || tx >= height_tiles_w || ty >= height_tiles_h) return 0;
  return ground_height[static_cast<std::size_t>(ty) * height_tiles_w + tx] & ~1;
}

void WalkGrid::block_neutrals() {
  for (const Neutral& n : neutrals) {
    // Mineral fields, geysers and neutral buildings block; critters and the like do not.
    const bool blocks = n.is_mineral() || n.is_geyser() || (n.tile_w > 0 && n.tile_h > 0 && n.type_id >= 106);
    if (!blocks) continue;
    for (int y = n.tile_y * 4; y < (n.tile_y + n.tile_h) * 4; ++y)
      for (int x = n.tile_x * 4; x < (n.tile_x + n.tile_w) * 4; ++x)
        if (inside(x, y)) walkable[static_cast<std::size_t>(y) * width + x] = 0;
  }
}

WalkGrid parse_octile_map(const std::string& text, const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw ParseError(fmt::format("{}: empty file", source));
  const auto lines = lines_of(text);
  WalkGrid g;
  g.name = std::filesystem::path(source).stem().string();
  std::size_t li = 0;
  auto header = [&](std::string_view key) -> int {
    if (li >= lines.size()) throw ParseError(fmt::format("{}:{}: missing '{}' header", source, li + 1, key));
    std::string_view l = lines[li];
    if (l.substr(0, key.size()) != key)
      throw ParseError(fmt::format("{}:{}: expected '{}', found '{}'", source, li + 1, key, l.substr(0, 40)));
    std::string_view v = l.substr(key.size());
    while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
    int n = -1;
    auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc() || p != v.data() + v.size() || n < 0)
      throw ParseError(fmt::format("{}:{}: '{}' needs a non-negative integer", source, li + 1, key));
    ++li;
    return n;
  };
  if (lines[0] != "type octile") throw ParseError(fmt::format("{}:1: expected 'type octile', found '{}'", source, lines[0].substr(0, 40)));
  ++li;
  g.height = header("height");
  g.width = header("width");
  if (g.width == 0 || g.height == 0) throw ParseError(fmt::format("{}: empty grid ({}x{})", source, g.width, g.height));
  if (g.width > kMaxGridSide || g.height > kMaxGridSide)
    throw ParseError(fmt::format("{}: grid {}x{} exceeds the limit of {}x{} cells", source, g.width, g.height, kMaxGridSide, kMaxGridSide));
  if (li >= lines.size() || lines[li] != "map") throw ParseError(fmt::format("{}:{}: expected 'map'", source, li + 1));
  ++li;
  g.walkable.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int y = 0; y < g.height; ++y, ++li) {
    if (li >= lines.size()) throw ParseError(fmt::format("{}: {} rows, the header says {}", source, y, g.height));
    std::string_view row = lines[li];
    if (static_cast<int>(row.size()) != g.width)
      throw ParseError(fmt::format("{}:{}: row {} has {} cells, the header says {}", source, li + 1, y, row.size(), g.width));
    for (int x = 0; x < g.width; ++x) {
      const char c = row[x];
      if (c == '.' || c == 'G' || c == 'S') g.walkable[static_cast<std::size_t>(y) * g.width + x] = 1;
      else if (c != '@' && c != 'O' && c != 'T' && c != 'W')
        throw ParseError(fmt::format("{}:{}: column {}: unknown terrain '{}'", source, li + 1, x + 1, c));
    }
  }
  for (; li < lines.size(); ++li)
    if (!lines[li].empty()) throw ParseError(fmt::format("{}:{}: more rows than the header's {}", source, li + 1, g.height));
  return g;
}

WalkGrid read_octile_map(const std::string& path) { return parse_octile_map(read_text_file(path), path); }

void parse_starts(WalkGrid& grid, const std::string& text, const std::string& source) {
  const auto lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t") == std::string_view::npos) continue;
    const auto v = ints_of(lines[i], fmt::format("{}:{}", source, i + 1));
    if (v.size() != 2) throw ParseError(fmt::format("{}:{}: expected 'tileX tileY'", source, i + 1));
    // In 64-bit: a tile of 2^30 must not wrap round into the map.
    if (v[0] < 0 || v[1] < 0 || 4LL * v[0] >= grid.width || 4LL * v[1] >= grid.height)
      throw ParseError(fmt::format("{}:{}: start tile ({}, {}) is outside the map", source, i + 1, v[0], v[1]));
    // BWAPI gives the top-left tile of the 4x3-tile town hall.
    grid.starts.push_back({(v[0] + 2.0f) * kBuildTilePx, (v[1] + 1.5f) * kBuildTilePx});
  }
}

void parse_neutrals(WalkGrid& grid, const std::string& text, const std::string& source) {
  const auto lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t") == std::string_view::npos) continue;
    const auto v = ints_of(lines[i], fmt::format("{}:{}", source, i + 1));
    if (v.size() != 6)
      throw ParseError(fmt::format("{}:{}: expected 'type resources tileX tileY tileW tileH', found {} numbers", source, i + 1, v.size()));
    if (v[4] < 0 || v[5] < 0 || v[4] > 64 || v[5] > 64)
      throw ParseError(fmt::format("{}:{}: footprint {}x{} tiles is not plausible", source, i + 1, v[4], v[5]));
    // The footprint's top-left tile must lie on the map (block_neutrals walks its cells).
    if (v[2] < 0 || v[3] < 0 || 4LL * v[2] >= grid.width || 4LL * v[3] >= grid.height)
      throw ParseError(fmt::format("{}:{}: neutral at tile ({}, {}) is outside the map", source, i + 1, v[2], v[3]));
    grid.neutrals.push_back(Neutral{v[0], v[1], v[2], v[3], v[4], v[5]});
  }
}

void parse_heights(WalkGrid& grid, const std::string& text, const std::string& source) {
  const auto lines = lines_of(text);
  std::vector<std::uint8_t> h;
  int w = -1, rows = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t") == std::string_view::npos) continue;
    const auto v = ints_of(lines[i], fmt::format("{}:{}", source, i + 1));
    if (w < 0) w = static_cast<int>(v.size());
    if (static_cast<int>(v.size()) != w) throw ParseError(fmt::format("{}:{}: {} values, the first row has {}", source, i + 1, v.size(), w));
    for (int x : v) {
      if (x < 0 || x > 5) throw ParseError(fmt::format("{}:{}: height {} outside 0..5", source, i + 1, x));
      h.push_back(static_cast<std::uint8_t>(x));
    }
    ++rows;
  }
  grid.height_tiles_w = std::max(w, 0);
  grid.height_tiles_h = rows;
  grid.ground_height = std::move(h);
}

void read_sidecars(WalkGrid& grid, const std::string& map_path) {
  const std::string stem = stem_of(map_path);
  namespace fs = std::filesystem;
  if (fs::exists(stem + ".starts.txt")) parse_starts(grid, read_text_file(stem + ".starts.txt"), stem + ".starts.txt");
  if (fs::exists(stem + ".neutrals.txt")) parse_neutrals(grid, read_text_file(stem + ".neutrals.txt"), stem + ".neutrals.txt");
  if (fs::exists(stem + ".height.txt")) parse_heights(grid, read_text_file(stem + ".height.txt"), stem + ".height.txt");
}

WalkGrid load_map(const std::string& path) {
  WalkGrid g = read_octile_map(path);
  read_sidecars(g, path);
  g.block_neutrals();
  return g;
}

}  // namespace staralgo::mapping
