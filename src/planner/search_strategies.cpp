// The search strategies, and the one place MCTSCD and Negamax are instantiated for the RTS
// games (tests and benches link these instances through the planner library).
//
// Two action spaces (PlannerConfig::actions): `scripts` (default) searches over squad scripts
// (model/portfolio_game.h), one squad per decision; `orders` is the original abstraction, a
// joint action of one order per group (model/rts_game.h).
#include <algorithm>
#include <cmath>

#include "search/mctscd_impl.h"
#include "search/negamax_impl.h"
#include "staralgo/core/clock.h"
#include "staralgo/model/portfolio_game.h"
#include "strategy.h"

namespace staralgo::search {
static_assert(DurativeGame<model::RtsGame>);
static_assert(DurativeGame<model::PortfolioGame>);
template class Mctscd<model::RtsGame>;
template class Negamax<model::RtsGame>;
template class Mctscd<model::PortfolioGame>;
template class Negamax<model::PortfolioGame>;
}  // namespace staralgo::search

namespace staralgo::planner {

void Decision::set_joint(const model::ChoiceSet& moves, const model::JointAction& move) noexcept {
  n_actions = 0;
  for (int i = 0; i < moves.n; ++i) scripts[n_actions] = 0, actions[n_actions++] = {moves.choice[i].group, model::picked(moves, move, i)};
  for (int f = 0; f < moves.n_followers; ++f)
    scripts[n_actions] = 0, actions[n_actions++] = {moves.follower[f], model::picked(moves, move, moves.follows[f])};
}

namespace {

// Both engines' results carry the same fields; the decision takes them over.
template <class Result>
void take(Result&& r, Decision& out) noexcept {
  out.has_move = r.has_move;
  if (r.has_move) out.set_joint(r.root_moves, r.move);
  else out.n_actions = 0;
  out.value = r.value;
  out.stats = std::move(r.stats);
  out.n_options = 0;
}

class MctscdStrategy final : public Strategy {
 public:
  MctscdStrategy(const model::RtsGame& game, search::MctscdParams p) : engine_(game, p) {}
  void decide(const model::GameState& root, const SearchBudget& budget, Executor& executor, Decision& out) noexcept override {
    take(engine_.search(root, budget, executor), out);
  }
  bool anytime() const noexcept override { return true; }
  bool restarts() const noexcept override { return false; }  // the tree is reused

 private:
  search::Mctscd<model::RtsGame> engine_;
};

class NegamaxStrategy final : public Strategy {
 public:
  NegamaxStrategy(const model::RtsGame& game, search::NegamaxParams p) : engine_(game, p), anytime_(p.iterative_deepening) {}
  void decide(const model::GameState& root, const SearchBudget& budget, Executor&, Decision& out) noexcept override {
    take(engine_.search(root, budget), out);
  }
  bool anytime() const noexcept override { return anytime_; }

 private:
  search::Negamax<model::RtsGame> engine_;
  bool anytime_;
};

// ---- squad scripts --------------------------------------------------------------------------

using model::PortfolioGame;

// Plays kMax's squads at the root frame: `pick(state, choices, move)` chooses each squad's
// option (a squad with one option takes it), then reads the orders every ready group got.
template <class Pick>
void decide_squads(const PortfolioGame& game, const model::GameState& root, model::SquadChoices& choices, Decision& out,
                   Pick&& pick) noexcept {
  model::GameState s = root;
  model::ScriptMove mv;
  for (int guard = 0; guard < model::kMaxGroups; ++guard) {
    if (game.terminal(s) || game.to_move(s) != Player::kMax || s.frame() != root.frame()) break;
    game.moves(s, Player::kMax, choices);
    if (choices.n == 0) break;
    if (choices.n == 1) game.decode(choices, 0, mv);
    else pick(s, choices, mv);
    game.apply(s, choices, mv);
  }
  out.n_actions = 0;
  for (int g = 0; g < root.size(); ++g) {
    const model::Group& before = root.group(g);
    if (before.player != Player::kMax || before.is_building() || before.end > root.frame()) continue;
    const model::Group& after = s.group(g);
    out.scripts[out.n_actions] = after.script;
    out.actions[out.n_actions++] = {static_cast<std::int16_t>(g), {after.order == model::Order::kNothing ? model::Order::kIdle : after.order, after.target}};
  }
  out.has_move = out.n_actions > 0;
}

// The move of `choices` that means the same as `want` (-1 when none does).
int find_option(const model::SquadChoices& choices, const model::ScriptMove& want) noexcept {
  for (int o = 0; o < choices.n; ++o)
    if (model::ScriptMove{static_cast<std::uint8_t>(o), choices.option[o]} == want) return o;
  return -1;
}

int squads_left(const model::GameState& s) noexcept { return model::ScriptPortfolio::ready_squads(s, Player::kMax); }

// The share of what is left of `budget` for one of `left` squads.
SearchBudget slice(const SearchBudget& budget, int left) noexcept {
  SearchBudget b = budget;
  left = std::max(1, left);
  if (budget.has_deadline()) b.deadline_ns = now_ns() + std::max<std::int64_t>(0, (budget.deadline_ns - now_ns()) / left);
  if (budget.iterations) b.iterations = std::max<std::uint64_t>(1, budget.iterations / static_cast<std::uint64_t>(left));
  return b;
}

class PortfolioMctscdStrategy final : public Strategy {
 public:
  PortfolioMctscdStrategy(const StrategyContext& c, search::MctscdParams p)
      : game_(c.game.model(), c.eval, c.config.portfolio), engine_(game_, p), stability_(c.config.portfolio.stability),
        infer_(c.config.portfolio.infer_opponent), per_squad_(c.config.portfolio.per_squad) {}
  void decide(const model::GameState& root, const SearchBudget& budget, Executor& executor, Decision& out) noexcept override {
    model::GameState start = root;
    if (infer_) game_.infer_scripts(start, Player::kMin);
    if (per_squad_) {
      decide_per_squad(start, budget, executor, out);
      return;
    }
    auto r = engine_.search(start, budget, executor);
    keep_previous(root, r);
    int next = 0;
    // The searched line decides the squads it covers; the rest keep their script (or hold).
    decide_squads(game_, root, choices_, out, [&](const model::GameState& s, const model::SquadChoices& ch, model::ScriptMove& mv) {
      const int o = next < r.line_length ? find_option(ch, r.line[next]) : -1;
      if (o >= 0) {
        ++next;
        game_.decode(ch, static_cast<std::uint64_t>(o), mv);
      } else {
        next = r.line_length;
        game_.most_probable(s, ch, mv);
      }
    });
    out.value = r.value;
    explain(r, out);
    out.stats = std::move(r.stats);
  }
  bool anytime() const noexcept override { return true; }
  bool restarts() const noexcept override { return false; }

 private:
  // One search per squad, each with its share of what is left of the budget; the next search
  // reuses the subtree below the move just made.
  void decide_per_squad(const model::GameState& start, const SearchBudget& budget, Executor& executor, Decision& out) noexcept {
    search::SearchStats total;
    double value = 0;
    bool first = true;
    const std::int64_t t0 = now_ns();
    out.n_options = 0;
    decide_squads(game_, start, choices_, out, [&](const model::GameState& s, const model::SquadChoices& ch, model::ScriptMove& mv) {
      auto r = engine_.search(s, slice(budget, squads_left(s)), executor);
      keep_previous(s, r);
      const int o = r.line_length > 0 ? find_option(ch, r.line[0]) : -1;
      if (o >= 0) game_.decode(ch, static_cast<std::uint64_t>(o), mv);
      else game_.most_probable(s, ch, mv);
      if (first) {
        explain(r, out);
        value = r.value;
        total.workers = r.stats.workers;
        first = false;
      }
      total.iterations += r.stats.iterations;
      total.playouts += r.stats.playouts;
      total.nodes = std::max(total.nodes, r.stats.nodes);
      total.reused_nodes += r.stats.reused_nodes;
      total.arena_bytes = std::max(total.arena_bytes, r.stats.arena_bytes);
      total.max_depth = std::max(total.max_depth, r.stats.max_depth);
      total.memory_capped |= r.stats.memory_capped;
      total.aborted_iteration |= r.stats.aborted_iteration;
      if (total.worker_iterations.size() < r.stats.worker_iterations.size()) total.worker_iterations.resize(r.stats.worker_iterations.size());
      for (std::size_t w = 0; w < r.stats.worker_iterations.size(); ++w) total.worker_iterations[w] += r.stats.worker_iterations[w];
    });
    total.elapsed_us = (now_ns() - t0) / 1000;
    out.value = value;
    out.stats = std::move(total);
  }

  // The root squad's options with their statistics.
  void explain(const search::MctscdResult<PortfolioGame>& r, Decision& out) const noexcept {
    out.n_options = 0;
    out.options_group = r.root_moves.squad.n > 0 ? r.root_moves.squad.members[0] : -1;
    for (int o = 0; o < r.root_moves.n && r.has_move; ++o) {
      model::ScriptMove m;
      game_.decode(r.root_moves, static_cast<std::uint64_t>(o), m);
      Decision::Option& d = out.options[out.n_options++];
      d = {m.option, 0, 0.0, r.line_length > 0 && m == r.line[0]};
      for (int k = 0; k < r.n_children; ++k)
        if (r.children[k].move_hash == m.hash()) d.visits = r.children[k].visits, d.mean = r.children[k].mean;
    }
  }

  // Plan stability: the first squad keeps the script it follows (the previous plan's, set by
  // the planner; hold when it has none) unless the search's choice beats it by `stability`
  // standard errors of the difference of their means. Later squads take the line's move only
  // when its node has at least kMinLineVisits visits (else they keep their script).
  static constexpr std::uint64_t kMinLineVisits = 8;
  void keep_previous(const model::GameState& root, search::MctscdResult<PortfolioGame>& r) noexcept {
    for (int i = 1; i < r.line_length; ++i)
      if (r.line_visits[i] < kMinLineVisits) {
        r.line_length = i;
        break;
      }
    if (r.line_length == 0 || stability_ <= 0) return;
    const model::SquadChoices& ch = r.root_moves;
    if (ch.squad.n == 0) return;
    int cur = PortfolioGame::option_of(ch, static_cast<model::Script>(root.group(ch.squad.members[0]).script));
    if (cur < 0) cur = 0;  // no script yet: hold is the default plan
    if (find_option(ch, r.line[0]) == cur) return;
    model::ScriptMove keep;
    game_.decode(ch, static_cast<std::uint64_t>(cur), keep);
    const search::MctscdResult<PortfolioGame>::Child *best = nullptr, *current = nullptr;
    for (int k = 0; k < r.n_children; ++k) {
      if (r.children[k].move_hash == r.line[0].hash()) best = &r.children[k];
      if (r.children[k].move_hash == keep.hash()) current = &r.children[k];
    }
    bool switch_ok = best != nullptr && current != nullptr && current->visits > 0 && best->visits > 1;
    if (switch_ok) {
      const double se = std::sqrt(best->stddev * best->stddev / static_cast<double>(best->visits) +
                                  current->stddev * current->stddev / static_cast<double>(std::max<std::uint64_t>(current->visits, 2)));
      switch_ok = best->mean - current->mean > stability_ * se;
    }
    if (!switch_ok) {
      r.line[0] = keep;
      r.line_length = 1;
    }
  }

  PortfolioGame game_;
  model::SquadChoices choices_;  // the root's squads, one at a time (4 KB: a member, not a local)
  search::Mctscd<PortfolioGame> engine_;
  double stability_;
  bool infer_;
  bool per_squad_;
};

// Negamax decides one squad per search, splitting the budget over the squads still to decide.
class PortfolioNegamaxStrategy final : public Strategy {
 public:
  PortfolioNegamaxStrategy(const StrategyContext& c, search::NegamaxParams p)
      : game_(c.game.model(), c.eval, c.config.portfolio), engine_(game_, p), anytime_(p.iterative_deepening),
        c_infer_(c.config.portfolio.infer_opponent) {}
  void decide(const model::GameState& root, const SearchBudget& budget, Executor&, Decision& out) noexcept override {
    search::SearchStats total;
    double value = 0;
    const std::int64_t t0 = now_ns();
    model::GameState start = root;
    if (c_infer_) game_.infer_scripts(start, Player::kMin);
    decide_squads(game_, start, choices_, out, [&](const model::GameState& s, const model::SquadChoices& ch, model::ScriptMove& mv) {
      auto r = engine_.search(s, slice(budget, squads_left(s)));
      const int o = r.has_move ? find_option(ch, r.move) : -1;
      if (o >= 0) game_.decode(ch, static_cast<std::uint64_t>(o), mv);
      else game_.most_probable(s, ch, mv);
      value = r.value;
      total.iterations += r.stats.iterations;
      total.nodes += r.stats.nodes;
      total.tt_hits += r.stats.tt_hits;
      total.max_depth = std::max(total.max_depth, r.stats.max_depth);
    });
    total.elapsed_us = (now_ns() - t0) / 1000;
    out.n_options = 0;
    out.value = value;
    out.stats = std::move(total);
  }
  bool anytime() const noexcept override { return anytime_; }

 private:
  PortfolioGame game_;
  model::SquadChoices choices_;
  search::Negamax<PortfolioGame> engine_;
  bool anytime_;
  bool c_infer_;
};

}  // namespace

std::unique_ptr<Strategy> make_mctscd(const StrategyContext& c) {
  search::MctscdParams p = c.config.mctscd;
  p.threads = c.config.threads;
  p.seed = c.config.seed;
  const bool scripts = c.config.actions == ActionSpace::kScripts;
  p.tree_policy = c.config.tree_policy.value_or(scripts ? search::TreePolicy::kUcb1 : p.tree_policy);
  p.horizon_frames = c.config.horizon.value_or(scripts ? Frame{1440} : p.horizon_frames);
  if (scripts) return std::make_unique<PortfolioMctscdStrategy>(c, p);
  return std::make_unique<MctscdStrategy>(c.game, p);
}

std::unique_ptr<Strategy> make_negamax(const StrategyContext& c) {
  search::NegamaxParams p = c.config.negamax;
  p.seed = c.config.seed;
  const bool scripts = c.config.actions == ActionSpace::kScripts;
  p.playout_frames = c.config.leaf_playout.value_or(scripts ? Frame{720} : p.playout_frames);
  if (scripts) return std::make_unique<PortfolioNegamaxStrategy>(c, p);
  return std::make_unique<NegamaxStrategy>(c.game, p);
}

std::unique_ptr<Strategy> make_negamax_classic(const StrategyContext& c) {
  search::NegamaxParams p = search::NegamaxParams::classic(c.config.classic_depth);
  p.max_children = c.config.negamax.max_children;
  p.horizon_frames = c.config.negamax.horizon_frames;
  p.seed = c.config.seed;
  return std::make_unique<NegamaxStrategy>(c.game, p);
}

}  // namespace staralgo::planner
