// `staralgo plan --scenario S.json [--map FILE] --algo SPEC --budget-ms N [--iterations N]
//  [--threads T] [--parallel root|tree] [--seed S] [--side 0|1] [--svg FILE] [--json]`: one planning call
// through the public Planner API, printed as one order per squad plus the search statistics.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_output.h"
#include "map_source.h"
#include "staralgo/planner/algorithm_spec.h"
#include "staralgo/core/error.h"
#include "staralgo/core/file_io.h"
#include "staralgo/model/unit_catalog.h"
#include "staralgo/planner/pictures.h"
#include "staralgo/planner/planner.h"

namespace staralgo::cli {

namespace {

struct PlanOptions {
  std::string map, scenario, algo = "mctscd", parallel, svg;
  double budget_ms = 10;
  std::uint64_t iterations = 0;
  int threads = 0;
  long long seed = -1;
  int side = 0;
  bool json = false;
  bool cold = false;
};

std::string squad_text(const planner::SquadObservation& q) {
  const auto& cat = model::UnitCatalog::standard();
  std::string s;
  for (const auto& u : q.units) {
    const std::string name = u.type_id >= 0 && cat.contains(u.type_id) ? cat.type(static_cast<UnitTypeId>(u.type_id)).name : u.type;
    s += fmt::format("{}{} {}", s.empty() ? "" : ", ", u.count, name);
  }
  return s;
}

int run_plan(const PlanOptions& o) {
  const MapSource map = load_map_source(pick_map(o.map, o.scenario));
  const planner::Scenario sc = planner::load_scenario(o.scenario, map.graph);
  planner::PlannerConfig cfg;
  cfg.algorithm = o.algo;
  // --parallel is a shorthand for the spec key (an algorithm without it is told so).
  if (!o.parallel.empty()) cfg.algorithm += (cfg.algorithm.find(':') == std::string::npos ? ":" : ",") + ("parallel=" + o.parallel);
  if (o.threads > 0) cfg.threads = o.threads;
  if (o.seed >= 0) cfg.seed = static_cast<std::uint64_t>(o.seed);
  if (!(o.budget_ms > 0) && o.iterations == 0) throw InvalidArgument("--budget-ms must be > 0 (or give --iterations)");
  planner::Planner p(map.graph, cfg);
  if (map.locate) p.set_region_locator(map.locate);
  const planner::Snapshot snap = sc.snapshot(o.side);
  // As a bot's onStart would: the timed call then searches for its whole budget.
  if (!o.cold) p.prepare(snap);
  SearchBudget budget = o.budget_ms > 0 ? SearchBudget::millis(o.budget_ms) : SearchBudget{};
  budget.iterations = o.iterations;
  const planner::Plan plan = p.plan(snap, budget);
  const auto& st = plan.stats;
  if (!o.svg.empty()) write_text_file(o.svg, planner::render_plan_svg(map.graph, snap, plan));

  if (o.json) {
    nlohmann::ordered_json j = json_header("staralgo-plan");
    j["algorithm"] = plan.algorithm;
    j["map"] = map.graph.map_name();
    j["scenario"] = sc.name;
    j["side"] = o.side;
    j["budget_ms"] = o.budget_ms;
    auto& arr = j["plan"] = nlohmann::ordered_json::array();
    for (const auto& so : plan.orders)
      arr.push_back({{"squad", so.squad},
                     {"order", model::to_string(so.order)},
                     {"region", so.region == kNoRegion ? -1 : so.region},
                     {"target_region", so.target_region == kNoRegion ? -1 : so.target_region},
                     {"target_position", {so.target_position.x, so.target_position.y}},
                     {"via", {so.via.x, so.via.y}},
                     {"expected_arrival", so.expected_arrival},
                     {"script", so.script}});
    auto& opts = j["options"] = nlohmann::ordered_json::array();
    for (const auto& po : plan.options)
      opts.push_back({{"script", po.script}, {"goal", po.goal == kNoRegion ? -1 : po.goal}, {"fight", po.fight},
                      {"visits", po.visits}, {"mean", po.mean}, {"chosen", po.chosen}});
    j["value"] = plan.value;
    j["groups"] = plan.groups;
    j["ignored_units"] = plan.ignored_units;
    j["stats"] = {{"iterations", st.iterations}, {"playouts", st.playouts}, {"nodes", st.nodes},
                  {"max_depth", st.max_depth},   {"depth", st.max_depth},     {"horizon_frames", st.horizon_frames}, {"tt_hits", st.tt_hits},
                  {"reused_nodes", st.reused_nodes}, {"arena_bytes", st.arena_bytes}, {"elapsed_us", st.elapsed_us},
                  {"threads", st.workers},       {"worker_iterations", st.worker_iterations},
                  {"memory_capped", st.memory_capped}};
    fmt::print("{}\n", j.dump());
    return 0;
  }
  fmt::print("{} on {} ({} regions), scenario '{}', side {}: {}, budget {} ms{}\n", plan.algorithm, map.graph.map_name(),
             map.graph.size(), sc.name, o.side, sc.sides[o.side].name.empty() ? "own" : sc.sides[o.side].name, o.budget_ms,
             o.iterations ? fmt::format(", at most {} iterations", o.iterations) : "");
  for (const auto& po : plan.options)
    fmt::print("  option {:<10} goal {:>3} {:<7} visits {:>6}  mean {:+.3f}{}\n", po.script, po.goal == kNoRegion ? -1 : po.goal,
               po.fight ? "fight" : "retreat", po.visits, po.mean, po.chosen ? "  <- chosen" : "");
  for (std::size_t i = 0; i < plan.orders.size(); ++i) {
    const auto& so = plan.orders[i];
    std::string what;
    switch (so.order) {
      case model::Order::kMove:
      case model::Order::kRetreat:
        what = fmt::format("{} region {} -> {} via ({:.0f}, {:.0f}), arrives at frame {}", model::to_string(so.order), so.region,
                           so.target_region, so.via.x, so.via.y, so.expected_arrival);
        break;
      case model::Order::kAttack:
        what = fmt::format("attack in region {} (fight decided by frame {})", so.region, so.expected_arrival);
        break;
      default:
        what = so.region == kNoRegion ? std::string("hold (no units)") : fmt::format("hold region {}", so.region);
    }
    fmt::print("  squad {:>3} [{}]: {}\n", so.squad, squad_text(sc.sides[o.side].squads[i]), what);
  }
  fmt::print("value {:+.3f} for side {}; {} groups in the abstract state\n", plan.value, o.side, plan.groups);
  fmt::print("stats: {} iterations, {} playouts, {} nodes, depth {}{}, {} tt hits, {} reused nodes, {} threads, {} us\n",
             st.iterations, st.playouts, st.nodes, st.max_depth,
             st.horizon_frames > 0 ? fmt::format(", horizon {} frames", st.horizon_frames) : std::string(), st.tt_hits,
             st.reused_nodes, st.workers, st.elapsed_us);
  return 0;
}

}  // namespace

Command register_plan(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  auto* sub = app.add_subcommand("plan", "Plan one frame for a scenario through the Planner API");
  sub->add_option("--scenario", o->scenario, "Scenario JSON (docs/formats.md)")->required();
  sub->add_option("--map", o->map, "Map: .map grid (analysed) or region-graph .json; default: the scenario's map");
  sub->add_option("--algo", o->algo, "Algorithm spec name[:key=value,...] ('staralgo algorithms' lists every algorithm and key)");
  sub->add_option("--budget-ms", o->budget_ms, "Wall-clock budget in ms (0: none, then --iterations is required)")
      ->check(CLI::Range(0.0, 60000.0));
  sub->add_option("--iterations", o->iterations, "Iteration (MCTSCD) or node (Negamax) cap; deterministic with --seed")
      ->check(CLI::Range(0.0, 1e9));
  sub->add_option("--threads", o->threads, "Search workers (1..16)")->check(CLI::Range(1, 16));
  sub->add_option("--parallel", o->parallel, "MCTSCD parallel mode: root or tree");
  sub->add_option("--seed", o->seed, "Random seed");
  sub->add_option("--side", o->side, "Which scenario side plans (0 or 1)")->check(CLI::Range(0, 1));
  sub->add_option("--svg", o->svg, "Also draw the plan on the region map into this SVG file");
  sub->add_flag("--json", o->json, "Print JSON");
  sub->add_flag("--cold", o->cold,
                "Skip Planner::prepare (as a bot that never calls it): the timed call builds the model and warms the search itself");
  return {sub, [o] { return run_plan(*o); }};
}

}  // namespace staralgo::cli
