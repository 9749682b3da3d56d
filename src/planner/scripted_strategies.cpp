// The scripted baselines: random, hold, attack-nearest and simulate-retreat. They decide for
// each of kMax's ready groups independently, by picking one of its legal actions.
#include <algorithm>
#include <cmath>
#include <limits>

#include "staralgo/core/rng.h"
#include "strategy.h"

namespace staralgo::planner {

namespace {

using model::Action;
using model::GameState;
using model::Group;
using model::Order;

/// Shared plumbing: collect kMax's choices, let the script pick per group.
class ScriptedStrategy : public Strategy {
 public:
  explicit ScriptedStrategy(const StrategyContext& c) : m_(c.game.model()), game_(c.game) {}
  void decide(const GameState& root, const SearchBudget&, Executor&, Decision& out) noexcept override {
    const std::int64_t t0 = now_ns();
    out.n_actions = 0;
    out.n_options = 0;
    out.has_move = false;
    out.value = 0;
    out.stats = {};
    if (m_.terminal(root) || m_.to_move(root) != Player::kMax) return;
    model::collect_choices(m_, root, Player::kMax, moves_);
    move_.n = moves_.n;
    prepare(root);
    for (int i = 0; i < moves_.n; ++i) {
      const model::GroupChoice& c = moves_.choice[i];
      const Action want = pick(root, c.group, c);
      int k = 0;
      for (int a = 0; a < c.n; ++a)
        if (c.actions[a] == want) k = a;
      move_.pick[i] = static_cast<std::uint8_t>(k);
    }
    out.set_joint(moves_, move_);
    out.has_move = true;
    out.value = game_.value(root);
    out.stats.iterations = 1;
    out.stats.elapsed_us = (now_ns() - t0) / 1000;
  }

 protected:
  virtual void prepare(const GameState&) noexcept {}
  /// The action group `g` should take; one of c's actions (else the first is taken).
  virtual Action pick(const GameState& s, int g, const model::GroupChoice& c) noexcept = 0;

  static const Action* find(const model::GroupChoice& c, Order o) noexcept {
    for (int a = 0; a < c.n; ++a)
      if (c.actions[a].order == o) return &c.actions[a];
    return nullptr;
  }
  float distance(const Group& g, RegionId a, RegionId b) const noexcept {
    return g.is_flyer() ? m_.graph().air_distance(a, b) : m_.graph().ground_distance(a, b);
  }
  bool hurts(const Group& a, const Group& b) const noexcept { return m_.damage().dpf(a.player, a.type, b.type) > 0; }

  /// The region holding enemies `g` can hurt nearest to it (any enemy when it can hurt none),
  /// or kNoRegion when none is reachable.
  RegionId nearest_enemy_region(const GameState& s, const Group& g) const noexcept {
    RegionId best = kNoRegion;
    float best_d = model::kUnreachable;
    for (int pass = 0; pass < 2 && best == kNoRegion; ++pass)
      for (const Group& e : s.groups()) {
        if (e.player != Player::kMin || (pass == 0 && !hurts(g, e))) continue;
        const float d = distance(g, g.region, e.region);
        if (d < best_d || (d == best_d && e.region < best)) best_d = d, best = e.region;
      }
    return best;
  }
  /// The legal move that brings `g` closest to `goal` (nullptr when none gets closer).
  const Action* step_towards(const Group& g, const model::GroupChoice& c, RegionId goal) const noexcept {
    const Action* best = nullptr;
    float best_d = distance(g, g.region, goal);
    for (int a = 0; a < c.n; ++a) {
      if (c.actions[a].order != Order::kMove) continue;
      const float d = distance(g, c.actions[a].target, goal);
      if (d < best_d) best_d = d, best = &c.actions[a];
    }
    return best;
  }
  /// attack-nearest's rule: attack in contact, else walk to the nearest enemy region.
  Action advance_on(const GameState& s, const Group& g, const model::GroupChoice& c) const noexcept {
    if (const Action* a = find(c, Order::kAttack)) return *a;
    const RegionId goal = nearest_enemy_region(s, g);
    if (goal != kNoRegion)
      if (const Action* a = step_towards(g, c, goal)) return *a;
    const Action* idle = find(c, Order::kIdle);
    return idle ? *idle : c.actions[0];
  }

  const model::ForwardModel& m_;
  const model::RtsGame& game_;
  model::ChoiceSet moves_;  // buffers (a ChoiceSet is ~9 KB)
  model::JointAction move_;
};

class RandomStrategy final : public ScriptedStrategy {
 public:
  explicit RandomStrategy(const StrategyContext& c) : ScriptedStrategy(c), seed_(c.config.seed) {}

 protected:
  void prepare(const GameState& s) noexcept override { rng_.reseed(seed_ ^ s.frame(), calls_++); }
  Action pick(const GameState&, int, const model::GroupChoice& c) noexcept override { return c.actions[rng_.below(c.n)]; }

 private:
  std::uint64_t seed_;
  std::uint64_t calls_ = 0;
  Rng rng_;
};

class HoldStrategy final : public ScriptedStrategy {
 public:
  using ScriptedStrategy::ScriptedStrategy;

 protected:
  // Stay where you are; in contact fight back (Idle is not offered there).
  Action pick(const GameState&, int, const model::GroupChoice& c) noexcept override {
    if (const Action* a = find(c, Order::kIdle)) return *a;
    if (const Action* a = find(c, Order::kAttack)) return *a;
    return c.actions[0];
  }
};

class AttackNearestStrategy final : public ScriptedStrategy {
 public:
  using ScriptedStrategy::ScriptedStrategy;

 protected:
  Action pick(const GameState& s, int g, const model::GroupChoice& c) noexcept override { return advance_on(s, s.group(g), c); }
};

// The common bot heuristic (UAlbertaBot's combat simulation, FAP-based bots): simulate the fight
// the squad is heading for — its own units and every friendly unit already there against the
// enemies there — with the combat model; attack when it wins, otherwise fall back to the nearest
// region holding friendly buildings (a Retreat in contact, moves outside it).
class SimulateRetreatStrategy final : public ScriptedStrategy {
 public:
  using ScriptedStrategy::ScriptedStrategy;

 protected:
  void prepare(const GameState&) noexcept override { verdicts_.clear(); }

  Action pick(const GameState& s, int gi, const model::GroupChoice& c) noexcept override {
    const Group& g = s.group(gi);
    const RegionId goal = find(c, Order::kAttack) ? g.region : nearest_enemy_region(s, g);
    if (goal == kNoRegion || wins(s, g, goal)) return advance_on(s, g, c);
    if (const Action* a = find(c, Order::kRetreat)) return *a;
    const RegionId home = nearest_home(s, g);
    if (home != kNoRegion && home != g.region)
      if (const Action* a = step_towards(g, c, home)) return *a;
    const Action* idle = find(c, Order::kIdle);
    return idle ? *idle : c.actions[0];
  }

 private:
  // Plays the fight at `goal` — the enemies there against every friendly group there or in
  // g's region — with the planner's own forward model (its damage table and combat model).
  bool wins(const GameState& s, const Group& g, RegionId goal) noexcept {
    const auto key = std::make_pair(g.region, goal);
    for (const auto& [k, v] : verdicts_)
      if (k == key) return v;
    GameState fight;
    fight.set_frame(s.frame());
    bool present[2] = {false, false};
    for (const Group& o : s.groups()) {
      if (o.count == 0) continue;
      if (o.region != goal && !(o.player == Player::kMax && o.region == g.region && !o.is_building())) continue;
      Group c = o;
      c.region = c.target = goal;
      if (!c.is_building()) c.order = Order::kIdle, c.start = c.end = s.frame();
      fight.add(c);
      present[index_of(c.player)] = true;
    }
    const bool win = !(present[0] && present[1]) || m_.resolve_combat(fight, goal, 0).winner == Player::kMax;
    verdicts_.emplace_back(key, win);
    return win;
  }

  RegionId nearest_home(const GameState& s, const Group& g) const noexcept {
    RegionId best = kNoRegion;
    float best_d = model::kUnreachable;
    for (const Group& b : s.groups()) {
      if (b.player != Player::kMax || !b.is_building()) continue;
      const float d = distance(g, g.region, b.region);
      if (d < best_d) best_d = d, best = b.region;
    }
    return best;
  }

  std::vector<std::pair<std::pair<RegionId, RegionId>, bool>> verdicts_;
};

std::unique_ptr<Strategy> make_random(const StrategyContext& c) { return std::make_unique<RandomStrategy>(c); }
std::unique_ptr<Strategy> make_hold(const StrategyContext& c) { return std::make_unique<HoldStrategy>(c); }
std::unique_ptr<Strategy> make_attack_nearest(const StrategyContext& c) { return std::make_unique<AttackNearestStrategy>(c); }
std::unique_ptr<Strategy> make_simulate_retreat(const StrategyContext& c) { return std::make_unique<SimulateRetreatStrategy>(c); }

}  // namespace

// The scripts have no keys of their own (random draws with the planner's seed).
const Algorithm& random_algorithm() {
  static const Algorithm a{{"random", "every squad takes a uniformly random legal order", {}}, make_random};
  return a;
}
const Algorithm& hold_algorithm() {
  static const Algorithm a{{"hold", "every squad stays in its region (fights back when attacked)", {}}, make_hold};
  return a;
}
const Algorithm& attack_nearest_algorithm() {
  static const Algorithm a{{"attack-nearest", "every squad attacks the nearest region holding enemies", {}}, make_attack_nearest};
  return a;
}
const Algorithm& simulate_retreat_algorithm() {
  static const Algorithm a{{"simulate-retreat", "simulate the squad's next fight; attack if it wins, else retreat home", {}}, make_simulate_retreat};
  return a;
}

}  // namespace staralgo::planner
