// Strategy: one planning algorithm behind the planner — a search (MCTSCD, Negamax) or a scripted
// baseline — deciding kMax's joint action at a normalised root. The registry maps names to
// factories; the planner owns one strategy per (algorithm, forward model).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "staralgo/core/budget.h"
#include "staralgo/core/executor.h"
#include "staralgo/model/action_generator.h"
#include "staralgo/model/portfolio_game.h"
#include "staralgo/model/rts_game.h"
#include "staralgo/planner/planner.h"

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
  /// True when more time can improve the decision (the async loop keeps searching).
  virtual bool anytime() const noexcept { return false; }
  /// True when every call starts its search afresh (Negamax's deepening, helped only by its
  /// table), so the async loop lengthens its slices; false when the search keeps its tree
  /// between calls (MCTSCD).
  virtual bool restarts() const noexcept { return true; }
};

/// What a strategy is built from. The referenced objects outlive it.
struct StrategyContext {
  const model::RtsGame& game;
  const model::Evaluation& eval;
  const PlannerConfig& config;
};

struct StrategyInfo {
  const char* name;
  const char* description;
  std::unique_ptr<Strategy> (*make)(const StrategyContext&);
};

/// Every registered strategy, in a fixed order.
const std::vector<StrategyInfo>& strategy_registry();
/// nullptr when the name is unknown.
const StrategyInfo* find_strategy(const std::string& name) noexcept;

// Factories (search_strategies.cpp, scripted_strategies.cpp).
std::unique_ptr<Strategy> make_mctscd(const StrategyContext&);
std::unique_ptr<Strategy> make_negamax(const StrategyContext&);
std::unique_ptr<Strategy> make_negamax_classic(const StrategyContext&);
std::unique_ptr<Strategy> make_random(const StrategyContext&);
std::unique_ptr<Strategy> make_hold(const StrategyContext&);
std::unique_ptr<Strategy> make_attack_nearest(const StrategyContext&);
std::unique_ptr<Strategy> make_simulate_retreat(const StrategyContext&);

}  // namespace staralgo::planner
