// Strategy: one planning algorithm behind the planner — a search (MCTSCD, Negamax) or a scripted
// baseline — deciding kMax's joint action at a normalised root. Each algorithm's file defines
// its settings, their schema (param_schema.h) and its factory, and exposes them as an Algorithm;
// algorithm_registry.cpp lists the algorithms. The planner owns one strategy per (spec, forward
// model).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "staralgo/core/budget.h"
#include "staralgo/core/executor.h"
#include "staralgo/model/action_generator.h"
#include "staralgo/model/portfolio_game.h"
#include "staralgo/model/rts_game.h"
#include "staralgo/planner/algorithm_spec.h"
#include "staralgo/planner/planner.h"
#include "opponent_watch.h"

namespace staralgo::planner {

/// kMax's decision at the root (has_move false: nothing to decide): the new order of each of
/// kMax's ready groups that gets one.
struct Decision {
  model::GroupAction actions[model::kMaxGroups];
  std::uint8_t scripts[model::kMaxGroups] = {};  ///< the squad script behind each action (0: none)
  int n_actions = 0;
  bool has_move = false;
  double value = 0;
  search::SearchStats stats;
  /// The first decided squad's options and their statistics (MCTSCD over scripts).
  struct Option {
    model::ScriptOption option;
    std::uint64_t visits = 0;
    double mean = 0;
    bool chosen = false;
  };
  Option options[model::kScriptCount];
  int n_options = 0;
  int options_group = -1;
  /// Takes a joint action over `moves` (leaders and their followers) as the decision.
  void set_joint(const model::ChoiceSet& moves, const model::JointAction& move) noexcept;
  std::span<const model::GroupAction> span() const noexcept { return {actions, static_cast<std::size_t>(n_actions)}; }
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  /// Decides at `root` (a normalised kMax decision) within `budget`. Never throws.
  virtual void decide(const model::GameState& root, const SearchBudget& budget, Executor& executor, Decision& out) noexcept = 0;
  /// Called before each decide() and ponder() with what the planner has seen of the opponent
  /// in this game up to that root (a strategy is rebuilt when the rules change; the history
  /// is the planner's). Never throws.
  virtual void observed(const OpponentHistory& history) noexcept { (void)history; }
  /// Called instead of decide() when kMax has nothing to decide at `root` (every group is
  /// under way): a strategy that keeps its tree between calls may spend the budget searching
  /// ahead, so that the call where a squad is next free starts from a grown tree. Returns what
  /// the search did (all zeros when the strategy does not ponder). Never throws.
  virtual search::SearchStats ponder(const model::GameState& root, const SearchBudget& budget, Executor& executor) noexcept {
    (void)root, (void)budget, (void)executor;
    return {};
  }
  /// True when more time can improve the decision (the async loop keeps searching).
  virtual bool anytime() const noexcept { return false; }
  /// True when every call starts its search afresh (Negamax's deepening, helped only by its
  /// table), so the async loop lengthens its slices; false when the search keeps its tree
  /// between calls (MCTSCD).
  virtual bool restarts() const noexcept { return true; }
};

/// What a strategy is built from. The referenced objects outlive it. `config` is the resolved
/// configuration (the spec's planner keys applied); `spec` is its checked algorithm spec.
struct StrategyContext {
  const model::RtsGame& game;
  const model::Evaluation& eval;
  const PlannerConfig& config;
  const AlgorithmSpec& spec;
};

/// A registered algorithm: what it says about itself, and how to build it.
struct Algorithm {
  AlgorithmInfo info;
  std::unique_ptr<Strategy> (*make)(const StrategyContext&);
};

/// Every registered algorithm, in a fixed order (algorithm_registry.cpp).
const std::vector<const Algorithm*>& algorithm_registry();
/// nullptr when the name is unknown.
const Algorithm* find_registered(std::string_view name) noexcept;

/// The spec's planner keys (threads, seed, combat, retreat, convoy, siege) applied to `config`.
void apply_planner_keys(const AlgorithmSpec& spec, PlannerConfig& config);

}  // namespace staralgo::planner
