// `staralgo match --scenario S.json [--scenario ...] [--map FILE] --a SPEC --b SPEC --games N
//  --budget-ms B [--iterations N] [--threads T] [--seed S] [--interval K] [--jobs J]
//  [--world-combat M] [--combat-noise X] [--travel-noise X] [--log games.jsonl] [--json]`
#include <fmt/format.h>

#include <cstdio>
#if defined(_WIN32)
#include <io.h>
#else
#include <unistd.h>
#endif
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_output.h"
#include "map_source.h"
#include "staralgo/planner/algorithm_spec.h"
#include "staralgo/core/clock.h"
#include "staralgo/core/error.h"
#include "staralgo/planner/pictures.h"
#include "staralgo/core/file_io.h"
#include "staralgo/planner/match.h"

namespace staralgo::cli {

namespace {

struct MatchOptions {
  std::vector<std::string> scenarios;
  std::string map, a = "mctscd", b = "attack-nearest", world_combat, log, trace, svg;
  int games = 10, threads = 0, jobs = 1, interval = 24, frame_limit = 0;
  double budget_ms = 5, budget_b_ms = -1, combat_noise = 0, travel_noise = 0;
  planner::SprtParams sprt;
  std::uint64_t iterations = 0;
  long long iterations_b = -1;
  long long seed = 1;
  bool json = false, quiet = false, no_orders = false, no_convoy = false, no_production = false;
};

// The scenarios and their maps (each map loaded once).
struct Loaded {
  planner::MatchPlan plan;
  std::vector<std::unique_ptr<MapSource>> maps;
};

void load_scenarios(const MatchOptions& o, Loaded& out) {
  for (const std::string& path : o.scenarios) {
    const std::string map_path = pick_map(o.scenarios.size() == 1 ? o.map : std::string(), path);
    MapSource* m = nullptr;
    for (auto& have : out.maps)
      if (have->path == map_path) m = have.get();
    if (!m) {
      out.maps.push_back(std::make_unique<MapSource>(load_map_source(map_path)));
      m = out.maps.back().get();
    }
    out.plan.scenarios.push_back(planner::load_scenario(path, m->graph));
    if (o.frame_limit > 0) {
      planner::Scenario& sc = out.plan.scenarios.back();
      if (o.frame_limit <= sc.frame)
        throw InvalidArgument(fmt::format("--frame-limit {} is not after scenario '{}''s start frame {}", o.frame_limit, sc.name, sc.frame));
      sc.frame_limit = o.frame_limit;
    }
    out.plan.graphs.push_back(&m->graph);
  }
  out.plan.games = o.games;
  out.plan.jobs = o.jobs;
}

planner::MatchConfig match_config(const MatchOptions& o) {
  planner::MatchConfig cfg;
  cfg.budget_ms = o.budget_ms;
  cfg.budget_b_ms = o.budget_b_ms;
  cfg.iterations = o.iterations;
  cfg.iterations_b = o.iterations_b;
  cfg.decision_interval = o.interval;
  cfg.combat_noise = o.combat_noise;
  cfg.travel_noise = o.travel_noise;
  cfg.seed = static_cast<std::uint64_t>(o.seed);
  if (!o.world_combat.empty()) cfg.world.combat = model::parse_combat_model(o.world_combat);
  cfg.trace = !o.trace.empty();
  cfg.timeline = !o.svg.empty();
  cfg.observe_orders = !o.no_orders;
  cfg.observe_production = !o.no_production;
  cfg.world.convoy = !o.no_convoy;
  cfg.sprt = o.sprt;
  return cfg;
}

nlohmann::ordered_json latency_json(const planner::LatencySummary& l) {
  return {{"calls", l.calls}, {"p50", l.p50}, {"p99", l.p99}, {"p999", l.p999}, {"max", l.max}, {"over_twice_budget", l.over_twice_budget}};
}

void write_log(const std::string& path, const planner::MatchResult& r) {
  std::ofstream f(path);
  if (!f) throw Error(fmt::format("{}: cannot write the game log", path));
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    const auto& g = r.records[i];
    nlohmann::ordered_json j = {{"game", i},           {"scenario", g.scenario},   {"seed", g.seed},
                                {"a_side", g.a_side},  {"winner", g.winner == 0 ? "A" : g.winner == 1 ? "B" : "draw"},
                                {"frames", g.frames},  {"by_limit", g.by_limit},   {"balance_a", g.balance_a},
                                {"decisions", g.decisions}, {"a_iterations", g.a_iterations}, {"b_iterations", g.b_iterations},
                                {"a_max_us", g.a_max_us}, {"b_max_us", g.b_max_us},
                                {"a_first_us", g.a_first_us}, {"b_first_us", g.b_first_us}, {"production_capped", g.production_capped},
                                {"latency_edges_ms", planner::kLatencyEdgesMs},
                                {"a_latency", g.latency[0]}, {"b_latency", g.latency[1]},
                                {"a_latency_ms", latency_json(g.latency_summary[0])}, {"b_latency_ms", latency_json(g.latency_summary[1])}};
    f << j.dump() << "\n";
  }
}

void write_trace(const std::string& path, const planner::MatchResult& r) {
  std::ofstream f(path);
  if (!f) throw Error(fmt::format("{}: cannot write the trace", path));
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    f << "# game " << i << " (" << r.records[i].scenario << ", A on side " << r.records[i].a_side << ")\n";
    for (const auto& line : r.records[i].trace) f << line << "\n";
  }
}

// DIR/match.svg (the running score) and DIR/game-NNN.svg per game (timeline and last frame).
void write_pictures(const std::string& dir, const MatchOptions& o, const Loaded& loaded, const planner::MatchResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the picture folder ({})", dir, ec.message()));
  write_text_file(dir + "/match.svg", planner::render_match_svg(r, o.a, o.b));
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    const auto& g = r.records[i];
    write_text_file(fmt::format("{}/game-{:03}.svg", dir, i),
                    planner::render_game_svg(*loaded.plan.graphs[static_cast<std::size_t>(g.scenario_index)], g, o.a, o.b));
  }
}

void print_result(const MatchOptions& o, const planner::MatchResult& r) {
  // Every scenario named, also those a short match never reached.
  std::vector<planner::ScenarioScore> by_scenario = r.per_scenario;
  by_scenario.resize(o.scenarios.size());
  std::int64_t a_max = 0, b_max = 0;
  std::uint64_t a_it = 0, b_it = 0, decisions = 0;
  for (const auto& g : r.records) {
    a_max = std::max(a_max, g.a_max_us), b_max = std::max(b_max, g.b_max_us);
    a_it += g.a_iterations, b_it += g.b_iterations, decisions += static_cast<std::uint64_t>(g.decisions);
  }
  const double a_per_call = decisions ? static_cast<double>(a_it) / decisions : 0.0;
  const double b_per_call = decisions ? static_cast<double>(b_it) / decisions : 0.0;
  if (o.json) {
    nlohmann::ordered_json j = json_header("staralgo-match");
    j["a"] = o.a;
    j["b"] = o.b;
    j["scenarios"] = o.scenarios;
    j["budget_ms"] = o.budget_ms;
    j["budget_b_ms"] = o.budget_b_ms < 0 ? o.budget_ms : o.budget_b_ms;
    j["games"] = r.games;
    j["a_wins"] = r.a_wins;
    j["b_wins"] = r.b_wins;
    j["draws"] = r.draws;
    j["score_a"] = r.score_a;
    j["ci95"] = {r.ci95_low, r.ci95_high};
    j["elo"] = r.elo;
    j["elo_ci95"] = {r.elo_low, r.elo_high};
    j["pairs"] = {{"pairs", r.paired.pairs},
                  {"counts", r.paired.counts},
                  {"score", r.paired.mean},
                  {"ci95", {r.paired.ci95.low, r.paired.ci95.high}}};
    j["sprt"] = {{"elo0", o.sprt.elo0}, {"elo1", o.sprt.elo1},   {"alpha", o.sprt.alpha}, {"beta", o.sprt.beta},
                 {"llr", r.sprt.llr},   {"lower", r.sprt.lower}, {"upper", r.sprt.upper}, {"verdict", r.sprt.verdict}};
    j["decisions"] = decisions;
    j["a_iterations_per_call"] = a_per_call;
    j["b_iterations_per_call"] = b_per_call;
    j["a_max_call_us"] = a_max;
    j["b_max_call_us"] = b_max;
    nlohmann::ordered_json per = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < by_scenario.size(); ++k) {
      const planner::ScenarioScore& s = by_scenario[k];
      per.push_back({{"scenario", o.scenarios[k]}, {"games", s.games}, {"a_wins", s.a_wins}, {"b_wins", s.b_wins}, {"draws", s.draws},
                     {"score_a", s.score_a}});
    }
    j["per_scenario"] = std::move(per);
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("A = {}  vs  B = {}: {} games, budget {} ms{}\n", o.a, o.b, r.games, o.budget_ms,
             o.iterations ? fmt::format(", {} iterations", o.iterations) : "");
  fmt::print("A wins {}, B wins {}, draws {}; score A {:.3f} (Wilson 95% {:.3f}..{:.3f}), Elo {:+.0f} ({:+.0f}..{:+.0f})\n", r.a_wins,
             r.b_wins, r.draws, r.score_a, r.ci95_low, r.ci95_high, r.elo, r.elo_low, r.elo_high);
  const auto& p = r.paired;
  fmt::print("side-swapped pairs: {} (scoring 0/0.5/1/1.5/2: {}/{}/{}/{}/{}), pair score {:.3f} (95% {:.3f}..{:.3f})\n", p.pairs,
             p.counts[0], p.counts[1], p.counts[2], p.counts[3], p.counts[4], p.mean, p.ci95.low, p.ci95.high);
  fmt::print("SPRT Elo {:+g} vs {:+g} (alpha {:g}, beta {:g}): LLR {:.2f} in [{:.2f}, {:.2f}]: {}\n", o.sprt.elo1, o.sprt.elo0, o.sprt.alpha,
             o.sprt.beta, r.sprt.llr, r.sprt.lower, r.sprt.upper,
             r.sprt.verdict == "H1"   ? fmt::format("A is stronger by about {:+g} or more (H1)", o.sprt.elo1)
             : r.sprt.verdict == "H0" ? fmt::format("A is not stronger by {:+g} (H0)", o.sprt.elo1)
                                      : std::string("undecided, more games needed"));
  fmt::print("per call: A {:.0f} iterations (slowest {} us), B {:.0f} iterations (slowest {} us)\n", a_per_call, a_max, b_per_call, b_max);
  if (by_scenario.size() > 1)
    for (std::size_t k = 0; k < by_scenario.size(); ++k) {
      const planner::ScenarioScore& s = by_scenario[k];
      fmt::print("  {}: A wins {}, B wins {}, draws {} (score A {:.3f})\n", o.scenarios[k], s.a_wins, s.b_wins, s.draws, s.score_a);
    }
}

int run_match(const MatchOptions& o) {
  Loaded loaded;
  load_scenarios(o, loaded);
  planner::PlannerConfig a, b;
  a.algorithm = o.a;
  b.algorithm = o.b;
  if (o.threads > 0) a.threads = b.threads = o.threads;
  const planner::MatchConfig cfg = match_config(o);
  const std::int64_t t0 = now_ns();
  loaded.plan.progress = [&](const planner::MatchResult& r, int total) {
    // A progress line only for a person watching: not when stderr is a file or a CI log.
#if defined(_WIN32)
    const bool terminal = _isatty(_fileno(stderr)) != 0;
#else
    const bool terminal = ::isatty(::fileno(stderr)) != 0;
#endif
    if (o.quiet || !terminal) return;
    const double elapsed = (now_ns() - t0) / 1e9;
    const double left = r.games ? elapsed / r.games * (total - r.games) : 0;
    std::fprintf(stderr, "\rmatch: %d/%d games  A %d  B %d  draws %d  score %.3f  elapsed %.0f s  left ~%.0f s   ", r.games, total,
                 r.a_wins, r.b_wins, r.draws, r.score_a, elapsed, left);
    if (r.games == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
  const planner::MatchResult r = planner::play_match(loaded.plan, a, b, cfg);
  if (!o.log.empty()) write_log(o.log, r);
  if (!o.trace.empty()) write_trace(o.trace, r);
  if (!o.svg.empty()) write_pictures(o.svg, o, loaded, r);
  print_result(o, r);
  return 0;
}

}  // namespace

Command register_match(CLI::App& app) {
  auto o = std::make_shared<MatchOptions>();
  auto* sub = app.add_subcommand("match", "Play games between two planners on the abstract model (alias: arena)");
  sub->alias("arena");
  sub->add_option("--scenario", o->scenarios, "Scenario JSON (repeat for several; games cycle through them)")->required();
  sub->add_option("--map", o->map, "Map for a single scenario (default: the scenario's own)");
  sub->add_option("--a", o->a, "Player A: name[:key=value,...] ('staralgo algorithms' lists the keys)");
  sub->add_option("--b", o->b, "Player B: name[:key=value,...]");
  sub->add_option("--games", o->games, "Games (sides alternate; pairs share a seed)")->check(CLI::Range(1, 100000));
  sub->add_option("--budget-ms", o->budget_ms, "Budget per planner call in ms (0: iteration caps only)")->check(CLI::Range(0.0, 60000.0));
  sub->add_option("--budget-ms-b", o->budget_b_ms, "Player B's budget when it differs from A's")->check(CLI::Range(0.0, 60000.0));
  sub->add_option("--iterations", o->iterations, "Iteration/node cap per call")->check(CLI::Range(0.0, 1e9));
  sub->add_option("--iterations-b", o->iterations_b, "Player B's iteration cap when it differs from A's")->check(CLI::Range(0.0, 1e9));
  sub->add_option("--threads", o->threads, "Search workers of both planners (1..16)")->check(CLI::Range(1, 16));
  sub->add_option("--seed", o->seed, "Base seed");
  sub->add_option("--interval", o->interval, "Frames between planner calls")->check(CLI::Range(1, 86400));
  sub->add_option("--frame-limit", o->frame_limit, "End every game at this frame instead of the scenario's (0: the scenario's)")
      ->check(CLI::Range(0, 24 * 3600 * 4));
  sub->add_option("--jobs", o->jobs, "Games played at once")->check(CLI::Range(1, 64));
  sub->add_option("--world-combat", o->world_combat, "The world's combat model: sustained, decreased, lanchester");
  sub->add_option("--combat-noise", o->combat_noise, "Fight outcome noise x: pools scaled by 1+U(-x,x) per call");
  sub->add_option("--travel-noise", o->travel_noise, "Travel time noise x: durations scaled by 1+U(-x,x)");
  sub->add_option("--log", o->log, "Write one JSON line per game here");
  sub->add_option("--trace", o->trace, "Write every decision of every game here (text)");
  sub->add_option("--svg", o->svg, "Write pictures into this folder: match.svg (the score) and game-NNN.svg (each game)");
  sub->add_flag("--no-orders", o->no_orders, "Snapshots without the orders under way (every squad looks idle)");
  sub->add_flag("--no-production", o->no_production, "Snapshots without the production schedules");
  sub->add_flag("--no-convoy", o->no_convoy, "The world moves each group at its own speed (no convoys)");
  sub->add_option("--sprt-elo0", o->sprt.elo0, "SPRT null hypothesis: A - B is this many Elo")->capture_default_str();
  sub->add_option("--sprt-elo1", o->sprt.elo1, "SPRT alternative: A - B is this many Elo")->capture_default_str();
  sub->add_option("--sprt-alpha", o->sprt.alpha, "SPRT: chance of accepting elo1 when elo0 holds")->capture_default_str();
  sub->add_option("--sprt-beta", o->sprt.beta, "SPRT: chance of accepting elo0 when elo1 holds")->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No progress line (there is none when stderr is not a terminal)");
  sub->add_flag("--json", o->json, "Print JSON");
  return {sub, [o] { return run_match(*o); }};
}

}  // namespace staralgo::cli
