// A forward model on the grid graph with helpers to place armies.
#pragma once

#include <memory>

#include "staralgo/model/action_generator.h"
#include "staralgo/model/forward_model.h"
#include "test_graphs.h"

namespace staralgo::test {

/// Plays `s` on towards `limit` in at most `max_steps` steps (an advance or a decision each):
/// time moves on while no one may act, and `decide(p)` gives the player to move its orders.
/// Returns the decisions made; afterwards `s` is at `limit`, or over, or the steps ran out.
template <class Decide>
long play_until(const model::ForwardModel& fm, model::GameState& s, Frame limit, int max_steps, Decide&& decide) {
  long decisions = 0;
  for (int step = 0; step < max_steps && s.frame() < limit; ++step) {
    const Player p = fm.to_move(s);
    if (p == Player::kNone) {
      if (fm.terminal(s)) break;
      fm.advance(s, limit);
      continue;
    }
    decide(p);
    ++decisions;
  }
  return decisions;
}

struct ModelFixture {
  model::RegionGraph graph = grid_graph();
  std::unique_ptr<model::ForwardModel> fm;
  explicit ModelFixture(model::ModelParams p = {}) {
    fm = std::make_unique<model::ForwardModel>(model::UnitCatalog::standard(), graph, std::array<model::Upgrades, 2>{}, p);
  }
  void add(model::GameState& s, Player p, const char* type, int count, RegionId r) const {
    const auto& t = model::UnitCatalog::standard().by_name(type);
    s.add(fm->make_group(p, t.id, count, r, s.frame()));
  }
  /// A typical mid-game state: bases in the corners, mixed armies around the map.
  model::GameState typical() const {
    model::GameState s;
    s.set_frame(8000);
    add(s, Player::kMax, "Terran_Command_Center", 1, 0);
    add(s, Player::kMax, "Terran_Bunker", 1, 1);
    add(s, Player::kMax, "Terran_Marine", 12, 1);
    add(s, Player::kMax, "Terran_Medic", 4, 1);
    add(s, Player::kMax, "Terran_Siege_Tank_Tank_Mode", 3, 4);
    add(s, Player::kMax, "Terran_Vulture", 6, 5);
    add(s, Player::kMax, "Terran_Goliath", 4, 9);
    add(s, Player::kMax, "Terran_Wraith", 2, 6);
    add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
    add(s, Player::kMin, "Zerg_Sunken_Colony", 2, 14);
    add(s, Player::kMin, "Zerg_Zergling", 24, 10);
    add(s, Player::kMin, "Zerg_Hydralisk", 12, 11);
    add(s, Player::kMin, "Zerg_Mutalisk", 8, 7);
    add(s, Player::kMin, "Zerg_Lurker", 2, 13);
    add(s, Player::kMin, "Zerg_Overlord", 3, 16);
    fm->normalize_root(s);
    return s;
  }
};

}  // namespace staralgo::test
