#include "staralgo/mapping/map_analyzer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>

#include "staralgo/core/clock.h"
#include "staralgo/core/error.h"

namespace staralgo::mapping {

void AnalyzerParams::validate() const {
  if (min_region_cells < 1) throw InvalidArgument("AnalyzerParams.min_region_cells must be >= 1");
  if (min_island_cells < 0) throw InvalidArgument("AnalyzerParams.min_island_cells must be >= 0");
  if (max_speck_cells < 0) throw InvalidArgument("AnalyzerParams.max_speck_cells must be >= 0");
  if (!(merge_altitude_ratio > 0.0f && merge_altitude_ratio <= 1.0f))
    throw InvalidArgument("AnalyzerParams.merge_altitude_ratio must be in (0, 1]");
  if (!(max_choke_width_px >= 0.0f)) throw InvalidArgument("AnalyzerParams.max_choke_width_px must be >= 0 (0: off)");
  if (choke_merge_cells < 0 || choke_merge_cells > 64) throw InvalidArgument("AnalyzerParams.choke_merge_cells must be in 0..64");
  if (!(min_choke_width_px >= 0.0f)) throw InvalidArgument("AnalyzerParams.min_choke_width_px must be >= 0");
}

namespace {

constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};

// Labels 4-connected components of cells equal to `value`; returns sizes and fills comp ids.
int components(const std::vector<std::uint8_t>& grid, int w, int h, std::uint8_t value, std::vector<int>& comp,
               std::vector<int>& sizes, std::vector<bool>& touches_border) {
  comp.assign(grid.size(), -1);
  sizes.clear();
  touches_border.clear();
  std::vector<int> stack;
  for (int start = 0; start < w * h; ++start) {
    if (grid[start] != value || comp[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    touches_border.push_back(false);
    stack.push_back(start);
    comp[start] = id;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++sizes[id];
      const int x = c % w, y = c / w;
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) touches_border[id] = true;
      for (int k = 0; k < 4; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const int n = ny * w + nx;
        if (grid[n] == value && comp[n] < 0) {
          comp[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  return static_cast<int>(sizes.size());
}

struct Area {
  int parent;
  int size;
  int peak_alt;
  int peak_cell;
  int level;
  int bases;  // base seeds inside: two areas with bases never merge
};

// Resource clusters (minerals and geysers within 10 build tiles of each other, single linkage)
// and start locations, in px. A start location absorbs the cluster next to it.
std::vector<model::Base> find_bases(const WalkGrid& grid) {
  std::vector<const Neutral*> res;
  for (const auto& nt : grid.neutrals)
    if (nt.is_mineral() || nt.is_geyser()) res.push_back(&nt);
  std::vector<int> cl(res.size(), -1);
  int ncl = 0;
  for (std::size_t i = 0; i < res.size(); ++i) {
    if (cl[i] >= 0) continue;
    std::vector<std::size_t> st{i};
    cl[i] = ncl;
    while (!st.empty()) {
      const std::size_t a = st.back();
      st.pop_back();
      for (std::size_t j = 0; j < res.size(); ++j)
        if (cl[j] < 0 && std::abs(res[a]->tile_x - res[j]->tile_x) <= 10 && std::abs(res[a]->tile_y - res[j]->tile_y) <= 10) {
          cl[j] = ncl;
          st.push_back(j);
        }
    }
    ++ncl;
  }
  std::vector<Position> centre(ncl);
  std::vector<int> members(ncl, 0);
  for (std::size_t i = 0; i < res.size(); ++i) {
    centre[cl[i]].x += (res[i]->tile_x + res[i]->tile_w / 2.0f) * kBuildTilePx;
    centre[cl[i]].y += (res[i]->tile_y + res[i]->tile_h / 2.0f) * kBuildTilePx;
    ++members[cl[i]];
  }
  for (int k = 0; k < ncl; ++k) centre[k] = {centre[k].x / members[k], centre[k].y / members[k]};
  std::vector<bool> used(ncl, false);
  std::vector<model::Base> out;
  for (const Position& st : grid.starts) {
    for (int k = 0; k < ncl; ++k)
      if (std::hypot(centre[k].x - st.x, centre[k].y - st.y) < 12 * kBuildTilePx) used[k] = true;
    out.push_back({st, true});
  }
  for (int k = 0; k < ncl; ++k)
    if (!used[k] && members[k] >= 3) out.push_back({centre[k], false});
  return out;
}

// The walkable cell a base's area grows from: near the base, in the open (altitude >= 3 cells),
// nearest first; -1 when nothing walkable is within 24 cells.
int base_seed(const std::vector<std::uint8_t>& walk, const std::vector<std::uint16_t>& alt, int w, int h, Position p) {
  const int cx = static_cast<int>(p.x) / kWalkCellPx, cy = static_cast<int>(p.y) / kWalkCellPx;
  int fallback = -1;
  for (int r = 0; r <= 24; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= w || y >= h || !walk[y * w + x]) continue;
        if (alt[y * w + x] >= 30) return y * w + x;
        if (fallback < 0) fallback = y * w + x;
      }
  return fallback;
}

int find(std::vector<Area>& a, int x) {
  while (a[x].parent != x) {
    a[x].parent = a[a[x].parent].parent;
    x = a[x].parent;
  }
  return x;
}

// A connected run (cells within 2 of each other) of border cells between areas a < b.
struct BorderRun {
  int a, b;
  std::vector<int> cells;
};

template <class Label>
std::vector<BorderRun> border_runs(const std::vector<Label>& label, int w, int h) {
  std::map<std::pair<int, int>, std::vector<int>> border_cells;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int c = y * w + x, a = label[c];
      if (a < 0) continue;
      for (int k = 0; k < 4; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const int bb = label[ny * w + nx];
        if (bb >= 0 && bb != a) {
          border_cells[{std::min(a, bb), std::max(a, bb)}].push_back(c);
          break;
        }
      }
    }
  std::vector<BorderRun> runs;
  for (auto& entry : border_cells) {  // no structured binding: clang 14 cannot capture one in a lambda
    const std::pair<int, int>& pair = entry.first;
    std::vector<int>& list = entry.second;
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    std::vector<int> cluster(list.size(), -1);
    auto index_of_cell = [&](int c) {
      auto it = std::lower_bound(list.begin(), list.end(), c);
      return (it != list.end() && *it == c) ? static_cast<int>(it - list.begin()) : -1;
    };
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (cluster[i] >= 0) continue;
      BorderRun run{pair.first, pair.second, {}};
      std::deque<int> q{static_cast<int>(i)};
      cluster[i] = 1;
      while (!q.empty()) {
        const int k = q.front();
        q.pop_front();
        const int c = list[k];
        run.cells.push_back(c);
        const int x = c % w, y = c / w;
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            if (!dx && !dy) continue;
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const int j = index_of_cell(ny * w + nx);
            if (j >= 0 && cluster[j] < 0) {
              cluster[j] = 1;
              q.push_back(j);
            }
          }
      }
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

int run_centre(const BorderRun& run, const std::vector<std::uint16_t>& alt) {
  int centre = run.cells.front();
  for (int c : run.cells)
    if (alt[c] > alt[centre] || (alt[c] == alt[centre] && c < centre)) centre = c;
  return centre;
}

// One passage per real opening: runs of border cells between the same two regions that lie
// within `merge_cells` of each other are one passage (finer regions leave thin slivers beside
// the main run), and a run narrower than `min_width_px` is dropped when the same two regions
// have a wider passage (a diagonal touch, not a way through).
std::vector<BorderRun> passages(std::vector<BorderRun> runs, const std::vector<std::uint16_t>& alt, int w, int merge_cells,
                                float min_width_px) {
  auto width_of = [&](const BorderRun& r) { return 2.0f * alt[run_centre(r, alt)] / 10.0f * kWalkCellPx; };
  auto close = [&](const BorderRun& x, const BorderRun& y) {
    for (int c : x.cells)
      for (int d : y.cells)
        if (std::abs(c % w - d % w) <= merge_cells && std::abs(c / w - d / w) <= merge_cells) return true;
    return false;
  };
  std::vector<BorderRun> out;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j < runs.size() && runs[j].a == runs[i].a && runs[j].b == runs[i].b) ++j;  // one pair (runs come grouped)
    std::vector<BorderRun> pair(std::make_move_iterator(runs.begin() + static_cast<std::ptrdiff_t>(i)),
                                std::make_move_iterator(runs.begin() + static_cast<std::ptrdiff_t>(j)));
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t x = 0; x < pair.size() && !merged; ++x)
        for (std::size_t y = x + 1; y < pair.size() && !merged; ++y)
          if (close(pair[x], pair[y])) {
            pair[x].cells.insert(pair[x].cells.end(), pair[y].cells.begin(), pair[y].cells.end());
            pair.erase(pair.begin() + static_cast<std::ptrdiff_t>(y));
            merged = true;
          }
    }
    float widest = 0;
    for (const BorderRun& r : pair) widest = std::max(widest, width_of(r));
    for (BorderRun& r : pair)
      if (width_of(r) >= min_width_px || width_of(r) >= widest) out.push_back(std::move(r));
    i = j;
  }
  return out;
}

}  // namespace

RegionId MapAnalysis::region_at(Position px) const noexcept {
  const int cx = static_cast<int>(px.x) / kWalkCellPx, cy = static_cast<int>(px.y) / kWalkCellPx;
  for (int r = 0; r <= 32; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        const int v = cell_region[static_cast<std::size_t>(y) * width + x];
        if (v >= 0) return static_cast<RegionId>(v);
      }
  return kNoRegion;
}

namespace {

// ---- the steps of analyze(), numbered as in the header --------------------------------------

// 1. Blocked specks become walkable; walkable islands are dropped. Throws when nothing is left.
std::vector<std::uint8_t> clean_grid(const WalkGrid& grid, const AnalyzerParams& params) {
  const int w = grid.width, h = grid.height, n = w * h;
  std::vector<std::uint8_t> walk(grid.walkable);
  std::vector<int> comp, sizes;
  std::vector<bool> border;
  components(walk, w, h, 0, comp, sizes, border);
  for (int c = 0; c < n; ++c)
    if (walk[c] == 0 && !border[comp[c]] && sizes[comp[c]] < params.max_speck_cells) walk[c] = 1;
  components(walk, w, h, 1, comp, sizes, border);
  for (int c = 0; c < n; ++c)
    if (walk[c] == 1 && sizes[comp[c]] < params.min_island_cells) walk[c] = 0;
  if (std::count(walk.begin(), walk.end(), 1) == 0)
    throw InvalidArgument(fmt::format("map '{}': no walkable area (all {} cells blocked or in islands under {} cells)", grid.name, n,
                                      params.min_island_cells));
  return walk;
}

// 2. Altitude: two-pass chamfer 10/14; outside the map counts as blocked.
std::vector<std::uint16_t> altitude(const std::vector<std::uint8_t>& walk, int w, int h, int& max_alt) {
  const int n = w * h;
  std::vector<std::uint16_t> alt(n, 0);
  constexpr int kInf = 60000;
  std::vector<int> d(n);
  for (int c = 0; c < n; ++c) d[c] = walk[c] ? kInf : 0;
  auto at = [&](int x, int y) { return (x < 0 || y < 0 || x >= w || y >= h) ? 0 : d[y * w + x]; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int& v = d[y * w + x];
      if (!v) continue;
      v = std::min({v, at(x - 1, y) + 10, at(x, y - 1) + 10, at(x - 1, y - 1) + 14, at(x + 1, y - 1) + 14});
    }
  for (int y = h - 1; y >= 0; --y)
    for (int x = w - 1; x >= 0; --x) {
      int& v = d[y * w + x];
      if (!v) continue;
      v = std::min({v, at(x + 1, y) + 10, at(x, y + 1) + 10, at(x + 1, y + 1) + 14, at(x - 1, y + 1) + 14});
    }
  max_alt = 0;
  for (int c = 0; c < n; ++c) {
    alt[c] = static_cast<std::uint16_t>(std::min(d[c], 65535));
    max_alt = std::max(max_alt, d[c]);
  }
  return alt;
}

// The cells' labels while areas form and merge, with the bases each label holds.
struct Labels {
  int w = 0, h = 0;
  std::vector<int> label;            // area of each cell, -1 when none
  std::map<int, int> base_count;     // bases per label, kept current through merges

  void relabel(const std::map<int, int>& into) {
    for (int& l : label)
      if (l >= 0 && into.count(l)) l = into.at(l);
    for (const auto& [from, to] : into) {
      base_count[to] += base_count[from];
      base_count.erase(from);
    }
  }
  bool has_base(int l) const {
    auto it = base_count.find(l);
    return it != base_count.end() && it->second > 0;
  }
};

// 3. Watershed: cells in decreasing altitude (counting sort; ties by index) flood the areas grown
// from altitude maxima and from every base's seed (marker-controlled flooding, so expansions get
// regions of their own even on open maps). `seed_of_base` receives each base's seed cell.
Labels watershed(const WalkGrid& grid, const AnalyzerParams& params, const std::vector<std::uint8_t>& walk,
                 const std::vector<std::uint16_t>& alt, int max_alt, const std::vector<model::Base>& base_list,
                 std::vector<int>& seed_of_base) {
  const int w = grid.width, h = grid.height, n = w * h;
  const auto levels = static_cast<std::size_t>(max_alt) + 2;
  std::vector<int> bucket(levels, 0);
  std::size_t walkable = 0;
  for (int c = 0; c < n; ++c)
    if (walk[c]) ++bucket[alt[c]], ++walkable;
  std::vector<int> start(levels, 0);
  for (int a = max_alt - 1; a >= 0; --a) start[a] = start[a + 1] + bucket[a + 1];
  std::vector<int> order(walkable);
  for (int c = 0; c < n; ++c)
    if (walk[c]) order[start[alt[c]]++] = c;
  Labels out;
  out.w = w;
  out.h = h;
  out.label.assign(n, -1);
  std::vector<int>& label = out.label;
  std::vector<Area> areas;
  auto level_of = [&](int c) { return params.split_on_height ? grid.height_level(c % w, c / w) : 0; };
  seed_of_base.assign(base_list.size(), -1);
  for (std::size_t i = 0; i < base_list.size(); ++i) {
    const int seed = base_seed(walk, alt, w, h, base_list[i].position);
    seed_of_base[i] = seed;
    if (seed < 0) continue;
    if (label[seed] >= 0) {
      ++areas[label[seed]].bases;
      continue;
    }
    label[seed] = static_cast<int>(areas.size());
    areas.push_back(Area{static_cast<int>(areas.size()), 1, alt[seed], seed, level_of(seed), 1});
  }
  for (int c : order) {
    if (label[c] >= 0) continue;  // a base seed
    const int x = c % w, y = c / w;
    int roots[4], nr = 0;
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int l = label[ny * w + nx];
      if (l < 0) continue;
      const int r = find(areas, l);
      if (std::find(roots, roots + nr, r) == roots + nr) roots[nr++] = r;
    }
    if (nr == 0) {
      areas.push_back(Area{static_cast<int>(areas.size()), 0, alt[c], c, level_of(c), 0});
      label[c] = static_cast<int>(areas.size()) - 1;
      ++areas.back().size;
      continue;
    }
    for (int i = 1; i < nr; ++i)  // largest first, ties by id (n <= 4)
      for (int j = i; j > 0 && (areas[roots[j]].size > areas[roots[j - 1]].size ||
                                (areas[roots[j]].size == areas[roots[j - 1]].size && roots[j] < roots[j - 1])); --j)
        std::swap(roots[j], roots[j - 1]);
    int big = roots[0];
    for (int k = 1; k < nr; ++k) {
      const int other = find(areas, roots[k]);
      big = find(areas, big);
      if (other == big) continue;
      const Area& A = areas[big];
      const Area& B = areas[other];
      const Area& small = A.size < B.size ? A : B;
      const int lower_peak = std::min(A.peak_alt, B.peak_alt);
      const bool merge = (A.bases == 0 || B.bases == 0) &&
                         (small.size < params.min_region_cells || small.peak_alt < params.min_peak_altitude ||
                          (alt[c] >= params.merge_altitude_ratio * lower_peak && A.level == B.level));
      if (merge) {
        Area& keep = areas[big];
        Area& gone = areas[other];
        gone.parent = big;
        keep.size += gone.size;
        keep.bases += gone.bases;
        if (gone.peak_alt > keep.peak_alt || (gone.peak_alt == keep.peak_alt && gone.peak_cell < keep.peak_cell)) {
          keep.peak_alt = gone.peak_alt;
          keep.peak_cell = gone.peak_cell;
          keep.level = gone.level;
        }
      }
    }
    big = find(areas, big);
    label[c] = big;
    ++areas[big].size;
  }
  for (int c = 0; c < n; ++c)
    if (label[c] >= 0) label[c] = find(areas, label[c]);

  for (int seed : seed_of_base)
    if (seed >= 0 && label[seed] >= 0) ++out.base_count[label[seed]];
  return out;
}

// 4a. Areas still smaller than min_region_cells merge into the neighbour with the longest shared
// border.
void merge_small_areas(Labels& L, const AnalyzerParams& params) {
  const int w = L.w, h = L.h, n = w * h;
  const std::vector<int>& label = L.label;
  for (int pass = 0; pass < 64; ++pass) {
    std::map<int, int> size;
    for (int c = 0; c < n; ++c)
      if (label[c] >= 0) ++size[label[c]];
    std::map<std::pair<int, int>, int> shared;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int a = label[y * w + x];
        if (a < 0) continue;
        if (x + 1 < w && label[y * w + x + 1] >= 0 && label[y * w + x + 1] != a) {
          ++shared[{a, label[y * w + x + 1]}];
          ++shared[{label[y * w + x + 1], a}];
        }
        if (y + 1 < h && label[(y + 1) * w + x] >= 0 && label[(y + 1) * w + x] != a) {
          ++shared[{a, label[(y + 1) * w + x]}];
          ++shared[{label[(y + 1) * w + x], a}];
        }
      }
    std::map<int, int> into;
    for (const auto& [a, s] : size) {
      if (s >= params.min_region_cells) continue;
      int best = -1, best_len = 0;
      for (auto it = shared.lower_bound({a, -1}); it != shared.end() && it->first.first == a; ++it)
        // An area too small to be a region joins its longest-bordering neighbour even when both
        // hold bases (two bases then share a region, as in open map centres).
        if (it->second > best_len && !into.count(it->first.second)) {
          best_len = it->second;
          best = it->first.second;
        }
      if (best >= 0) into[a] = best;
    }
    if (into.empty()) break;
    L.relabel(into);
  }

}

// 4b. Two areas joined by a passage wider than `max_choke_width_px` are one open space.
void merge_open_passages(Labels& L, const AnalyzerParams& params, const std::vector<std::uint16_t>& alt) {
  if (params.max_choke_width_px <= 0) return;  // off (the default)
  for (int pass = 0; pass < 64; ++pass) {
    std::map<int, int> into;
    for (const BorderRun& run : border_runs(L.label, L.w, L.h)) {
      const float width_px = 2.0f * alt[run_centre(run, alt)] / 10.0f * kWalkCellPx;
      if (params.max_choke_width_px > 0 && width_px >= params.max_choke_width_px && !into.count(run.a) && !into.count(run.b) && !(L.has_base(run.a) && L.has_base(run.b)))
        into[run.b] = run.a;
    }
    if (into.empty()) break;
    L.relabel(into);
  }

}

// 4c. Regions are numbered by their peak (centre) cell: x, then y. Fills out.cell_region;
// returns each region's peak cell (x, y) and its cell count.
std::vector<std::pair<std::pair<int, int>, int>> number_regions(const Labels& L, const std::vector<std::uint16_t>& alt,
                                                                 const std::string& map_name, MapAnalysis& out,
                                                                 std::vector<int>& cells) {
  const int w = L.w, n = L.w * L.h;
  const std::vector<int>& label = L.label;
  std::map<int, int> peak_of;  // area -> best cell
  for (int c = 0; c < n; ++c) {
    const int a = label[c];
    if (a < 0) continue;
    auto it = peak_of.find(a);
    if (it == peak_of.end() || alt[c] > alt[it->second] || (alt[c] == alt[it->second] && c < it->second)) peak_of[a] = c;
  }
  std::vector<std::pair<std::pair<int, int>, int>> keyed;
  for (const auto& [a, c] : peak_of) keyed.push_back({{c % w, c / w}, a});
  std::sort(keyed.begin(), keyed.end());
  if (keyed.size() > static_cast<std::size_t>(kMaxRegions))
    throw CapacityError(fmt::format("map '{}': {} regions exceed the limit of {}", map_name, keyed.size(), kMaxRegions));
  std::map<int, int> renum;
  for (std::size_t i = 0; i < keyed.size(); ++i) renum[keyed[i].second] = static_cast<int>(i);
  out.cell_region.assign(n, -1);
  cells.assign(keyed.size(), 0);
  for (int c = 0; c < n; ++c)
    if (label[c] >= 0) {
      out.cell_region[c] = static_cast<std::int16_t>(renum[label[c]]);
      ++cells[out.cell_region[c]];
    }
  return keyed;
}

// 6. Chokepoints: each connected run of border cells between two regions; its width is twice
// the largest altitude on it, its ends the two border cells farthest apart.
void add_chokepoints(const MapAnalysis& out, const std::vector<std::uint16_t>& alt, const AnalyzerParams& params,
                     model::RegionGraph::Builder& b) {
  const int w = out.width, h = out.height;
  for (const BorderRun& run : passages(border_runs(out.cell_region, w, h), alt, w, params.choke_merge_cells, params.min_choke_width_px)) {
    const int centre = run_centre(run, alt);
    auto far_from = [&](int from) {
      int best = from;
      long long bd = -1;
      for (int c : run.cells) {
        const long long dx = c % w - from % w, dy = c / w - from / w, dd = dx * dx + dy * dy;
        if (dd > bd || (dd == bd && c < best)) {
          bd = dd;
          best = c;
        }
      }
      return best;
    };
    const int e1 = far_from(centre), e2 = far_from(e1);
    auto px = [&](int c) { return Position{(c % w + 0.5f) * kWalkCellPx, (c / w + 0.5f) * kWalkCellPx}; };
    const float width_px = 2.0f * alt[centre] / 10.0f * kWalkCellPx;
    b.add_chokepoint(static_cast<RegionId>(run.a), static_cast<RegionId>(run.b), px(centre), width_px, px(e1), px(e2));
  }
}

}  // namespace

MapAnalysis analyze(const WalkGrid& grid, const AnalyzerParams& params) {
  params.validate();
  const Stopwatch clock;
  const int w = grid.width, h = grid.height, n = w * h;
  if (w <= 0 || h <= 0 || static_cast<std::size_t>(n) != grid.walkable.size())
    throw InvalidArgument(fmt::format("map '{}': grid size {}x{} does not match its {} cells", grid.name, w, h, grid.walkable.size()));
  const std::vector<std::uint8_t> walk = clean_grid(grid, params);                 // 1
  int max_alt = 0;
  std::vector<std::uint16_t> alt = altitude(walk, w, h, max_alt);                  // 2
  const std::vector<model::Base> base_list = find_bases(grid);
  std::vector<int> seed_of_base;
  Labels labels = watershed(grid, params, walk, alt, max_alt, base_list, seed_of_base);  // 3
  merge_small_areas(labels, params);                                                // 4a
  merge_open_passages(labels, params, alt);                                         // 4b
  MapAnalysis out;
  out.width = w;
  out.height = h;
  std::vector<int> cells;
  const auto keyed = number_regions(labels, alt, grid.name, out, cells);            // 4c

  // 5. Bases go to the region their seed cell ended in.
  std::vector<std::vector<model::Base>> bases(keyed.size());
  for (std::size_t i = 0; i < base_list.size(); ++i) {
    const int seed = seed_of_base[i];
    if (seed >= 0 && out.cell_region[seed] >= 0) bases[out.cell_region[seed]].push_back(base_list[i]);
  }
  model::RegionGraph::Builder b;
  b.set_map(grid.name, w * kWalkCellPx, h * kWalkCellPx);
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const auto [cx, cy] = keyed[i].first;
    b.add_region({(cx + 0.5f) * kWalkCellPx, (cy + 0.5f) * kWalkCellPx}, static_cast<float>(cells[i]) * kWalkCellPx * kWalkCellPx,
                 bases[i]);
  }
  add_chokepoints(out, alt, params, b);                                                     // 6
  out.graph = std::move(b).build();
  out.altitude = std::move(alt);
  out.elapsed_ms = clock.elapsed_ms();
  return out;
}

model::RegionGraph load_graph(const std::string& path, const AnalyzerParams& params) {
  const std::string json = ".json";
  if (path.size() >= json.size() && path.compare(path.size() - json.size(), json.size(), json) == 0)
    return model::RegionGraph::load(path);
  return analyze(load_map(path), params).graph;
}

}  // namespace staralgo::mapping
