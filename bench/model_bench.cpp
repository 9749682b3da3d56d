// Google Benchmark micro-benchmarks of the model and map analysis: state copy, one decision step,
// one combat per model, a 512 x 512 map analysis, the raw playout rate, and a model rebuild.
#include <benchmark/benchmark.h>

#include "bench_common.h"

namespace staralgo::bench {
namespace {

void BM_StateCopy(benchmark::State& st) {
  const model::GameState& root = mid_problem().root;
  model::GameState copy;
  for (auto _ : st) {
    copy = root;
    benchmark::DoNotOptimize(copy);
  }
  st.counters["groups"] = root.size();
  st.counters["bytes"] = static_cast<double>(8 + sizeof(model::Group) * static_cast<std::size_t>(root.size()));
}
BENCHMARK(BM_StateCopy);

// One decision: collect choices, sample the prior, apply, advance to the next decision.
void BM_DecisionStep(benchmark::State& st) {
  Problem& p = mid_problem();
  const model::RtsGame& g = *p.game;
  model::ChoiceSet moves;
  model::JointAction mv;
  Rng rng(7);
  model::GameState s = p.root;
  std::uint64_t steps = 0;
  for (auto _ : st) {
    if (g.terminal(s) || s.frame() > p.root.frame() + 2880) s = p.root;
    Player who = g.to_move(s);
    if (who == Player::kNone) {
      g.advance(s, kFrameNever);
      continue;
    }
    g.moves(s, who, moves);
    g.sample_policy(s, moves, rng, mv);
    g.apply(s, moves, mv);
    ++steps;
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(steps));
}
BENCHMARK(BM_DecisionStep);

// One fight played to the end by the forward model's combat model (its damage table built once,
// as in a search): 16 Marines, 4 Medics, 4 Tanks and 2 Goliaths against 8 Zealots, 10 Dragoons,
// a Reaver and 2 Archons in one region.
void BM_Combat(benchmark::State& st) {
  const auto& cat = model::UnitCatalog::standard();
  model::ModelParams params;
  params.combat = static_cast<model::CombatModelKind>(st.range(0));
  const model::ForwardModel fm(cat, mid_problem().graph, {}, params);
  model::GameState fight;
  const std::pair<const char*, int> a[] = {{"Terran_Marine", 16}, {"Terran_Medic", 4}, {"Terran_Siege_Tank_Tank_Mode", 4}, {"Terran_Goliath", 2}};
  const std::pair<const char*, int> b[] = {{"Protoss_Zealot", 8}, {"Protoss_Dragoon", 10}, {"Protoss_Reaver", 1}, {"Protoss_Archon", 2}};
  for (const auto& [name, n] : a) fight.add(fm.make_group(Player::kMax, cat.by_name(name).id, n, 0));
  for (const auto& [name, n] : b) fight.add(fm.make_group(Player::kMin, cat.by_name(name).id, n, 0));
  for (auto _ : st) {
    model::GameState s = fight;
    benchmark::DoNotOptimize(fm.resolve_combat(s, 0, 0));
  }
  st.SetLabel(model::to_string(params.combat));
}
BENCHMARK(BM_Combat)->Arg(0)->Arg(1)->Arg(2);

void BM_MapAnalysis512(benchmark::State& st) {
  const mapping::WalkGrid grid = mapping::load_map(data_path("maps/sscait/FightingSpirit.map"));
  for (auto _ : st) benchmark::DoNotOptimize(mapping::analyze(grid));
  st.counters["cells"] = static_cast<double>(grid.width) * grid.height;
  st.SetLabel(std::to_string(grid.width) + "x" + std::to_string(grid.height));
}
BENCHMARK(BM_MapAnalysis512)->Unit(benchmark::kMillisecond);

void BM_RawPlayout(benchmark::State& st) {
  Problem& p = st.range(0) ? mid_problem() : small_problem();
  model::ChoiceSet moves;
  model::JointAction mv;
  Rng rng(3);
  for (auto _ : st) {
    model::GameState s = p.root;
    raw_playout(*p.game, s, 2880, rng, moves, mv);
    benchmark::DoNotOptimize(s);
  }
  st.SetLabel(p.name);
}
BENCHMARK(BM_RawPlayout)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// What a plan() call waits for when the rules change: a forward model built afresh (its damage
// table; arg 0: equal upgrades, as at a game's start; 1: one side upgraded), against the same
// rules under a new production schedule (ForwardModel::with_production, arg 2).
void BM_ModelRebuild(benchmark::State& st) {
  Problem& p = mid_problem();
  std::array<model::Upgrades, 2> up{};
  if (st.range(0) == 1) up[0].set(model::Upgrade::kTerranInfantryWeapons, 1);
  const std::vector<model::Reinforcement> prod = {model::Reinforcement{Player::kMax, 0, 1, 0, 0, 240}};
  const model::ForwardModel rules(model::UnitCatalog::standard(), p.graph, up);
  for (auto _ : st) {
    if (st.range(0) == 2) {
      auto m = rules.with_production(prod);
      benchmark::DoNotOptimize(m);
    } else {
      model::ForwardModel m(model::UnitCatalog::standard(), p.graph, up, {}, prod);
      benchmark::DoNotOptimize(m);
    }
  }
  st.SetLabel(st.range(0) == 0 ? "equal upgrades" : st.range(0) == 1 ? "one side upgraded" : "with_production");
}
BENCHMARK(BM_ModelRebuild)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace staralgo::bench

BENCHMARK_MAIN();
