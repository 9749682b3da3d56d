// `staralgo map analyze FILE.map [--out graph.json] [--svg out.svg] [--json]`.
#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_output.h"
#include "staralgo/core/error.h"
#include "staralgo/core/file_io.h"
#include "staralgo/mapping/map_analyzer.h"

namespace staralgo::cli {

namespace {
struct MapOptions {
  std::string file, out, svg;
  bool json = false;
  mapping::AnalyzerParams params;
};

int run_analyze(const MapOptions& o) {
  const mapping::WalkGrid grid = mapping::load_map(o.file);
  const mapping::MapAnalysis a = mapping::analyze(grid, o.params);
  const model::RegionGraph& g = a.graph;
  if (!o.out.empty()) g.save(o.out);
  if (!o.svg.empty()) write_text_file(o.svg, mapping::render_svg(grid, a));
  int starts = 0, bases = 0;
  for (const auto& r : g.regions())
    for (const auto& b : r.bases) (b.is_start ? starts : bases)++;
  if (o.json) {
    nlohmann::ordered_json j = json_header("staralgo-map");
    j["map"] = grid.name;
    j["width"] = grid.width;
    j["height"] = grid.height;
    auto& rs = j["regions"] = nlohmann::ordered_json::array();
    for (const auto& r : g.regions())
      rs.push_back({{"id", r.id}, {"center", {r.center.x, r.center.y}}, {"component", r.component}, {"size_px2", r.size_px2},
                    {"bases", r.bases.size()}});
    auto& cs = j["chokepoints"] = nlohmann::ordered_json::array();
    for (const auto& c : g.chokepoints())
      cs.push_back({{"id", c.id}, {"regions", {c.a, c.b}}, {"width", c.width_px}, {"center", {c.center.x, c.center.y}}});
    j["components"] = g.components();
    j["start_locations"] = starts;
    j["elapsed_ms"] = a.elapsed_ms;
    fmt::print("{}\n", j.dump());
    return 0;
  }
  fmt::print("{}: {}x{} cells, {} regions, {} chokepoints, {} land components, {} start locations, {} other bases, {:.1f} ms\n",
             grid.name, grid.width, grid.height, g.size(), g.chokepoints().size(), g.components(), starts, bases, a.elapsed_ms);
  return 0;
}
}  // namespace

Command register_map(CLI::App& app) {
  auto o = std::make_shared<MapOptions>();
  auto* sub = app.add_subcommand("map", "Map analysis: region graphs from walkability grids");
  sub->require_subcommand(1);
  auto* an = sub->add_subcommand("analyze", "Decompose a .map grid into regions and chokepoints");
  an->add_option("file", o->file, "Octile .map file (sidecars .starts/.neutrals/.height.txt are read when present)")->required();
  an->add_option("--out", o->out, "Write the region graph JSON here");
  an->add_option("--svg", o->svg, "Write an SVG picture here");
  an->add_flag("--json", o->json, "Print JSON");
  // The decomposition's parameters (mapping/map_analyzer.h), for research; defaults are the
  // ones every bundled map and scenario is analysed with.
  an->add_option("--min-region-cells", o->params.min_region_cells, "Smaller areas merge into a neighbour (walk cells)")
      ->capture_default_str()->check(CLI::Range(1, 1 << 20));
  an->add_option("--min-peak-altitude", o->params.min_peak_altitude, "Floods with a lower peak always merge (chamfer units, 10 per cell)")
      ->capture_default_str()->check(CLI::Range(0, 60000));
  an->add_option("--merge-ratio", o->params.merge_altitude_ratio, "Floods meeting at >= ratio x the lower peak merge")
      ->capture_default_str()->check(CLI::Range(0.01, 1.0));
  an->add_option("--max-choke-px", o->params.max_choke_width_px, "Regions joined by a wider passage merge (0: never)")
      ->capture_default_str()->check(CLI::Range(0.0, 100000.0));
  an->add_option("--choke-merge-cells", o->params.choke_merge_cells, "Border runs of one region pair this close are one passage")
      ->capture_default_str()->check(CLI::Range(0, 64));
  an->add_option("--min-choke-px", o->params.min_choke_width_px, "Narrower runs are no passage beside a wider one")
      ->capture_default_str()->check(CLI::Range(0.0, 1000.0));
  return {sub, [o] { return run_analyze(*o); }};
}

}  // namespace staralgo::cli
