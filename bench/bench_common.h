// What the benches share: the bundled scenarios as search roots on their analysed maps, and the
// RTS game around them. Benches only use public headers.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "staralgo/mapping/map_analyzer.h"
#include "staralgo/model/evaluation.h"
#include "staralgo/model/rts_game.h"
#include "staralgo/planner/planner.h"
#include "staralgo/planner/scenario.h"

namespace staralgo::bench {

inline std::string data_path(const std::string& rel) { return std::string(STARALGO_DATA_DIR) + "/" + rel; }

/// One scenario ready to search: its graph, forward model, game and normalised root (side 0).
struct Problem {
  std::string name;
  model::RegionGraph graph;
  std::unique_ptr<model::ForwardModel> model;
  model::DestroyScoreEvaluation eval;
  std::unique_ptr<model::RtsGame> game;
  model::GameState root;
  planner::Snapshot snapshot;  ///< side 0's observation (what a bot would pass)

  explicit Problem(const std::string& scenario_file) {
    const std::string path = data_path("scenarios/" + scenario_file);
    graph = mapping::load_graph(planner::scenario_map(path));
    const planner::Scenario sc = planner::load_scenario(path, graph);
    name = sc.name;
    planner::Planner p(graph);
    snapshot = sc.snapshot(0);
    root = p.observe(snapshot);
    model = std::make_unique<model::ForwardModel>(model::UnitCatalog::standard(), graph,
                                                  std::array<model::Upgrades, 2>{sc.sides[0].upgrades, sc.sides[1].upgrades});
    game = std::make_unique<model::RtsGame>(*model, eval);
  }
};

/// The small and mid-size problems every bench uses (cached: map analysis costs ~50 ms).
inline Problem& small_problem() {
  static Problem p("fightingspirit-small.json");
  return p;
}
inline Problem& mid_problem() {
  static Problem p("fightingspirit-mid.json");
  return p;
}

/// One playout exactly as MCTSCD runs it (prior policy, same horizon), without any tree: the
/// ceiling the engine's iteration rate is compared with.
inline void raw_playout(const model::RtsGame& g, model::GameState& s, Frame horizon, Rng& rng, model::ChoiceSet& moves,
                        model::JointAction& mv) {
  const Frame limit = frame_add(s.frame(), horizon);
  while (!g.terminal(s) && s.frame() < limit) {
    const Player p = g.to_move(s);
    if (p == Player::kNone) {
      g.advance(s, limit);
      continue;
    }
    g.moves(s, p, moves);
    g.sample_policy(s, moves, rng, mv);
    g.apply(s, moves, mv);
  }
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace staralgo::bench
