// Helpers the search strategies share: taking an engine's result as the Decision, playing kMax's
// squads one by one at the root frame over squad scripts, and splitting a budget over squads.
#pragma once

#include <algorithm>
#include <utility>

#include "staralgo/core/clock.h"
#include "staralgo/model/portfolio_game.h"
#include "strategy.h"

namespace staralgo::planner {

/// Both engines' results over orders carry the same fields; the decision takes them over.
template <class Result>
void take(Result&& r, Decision& out) noexcept {
  out.has_move = r.has_move;
  if (r.has_move) out.set_joint(r.root_moves, r.move);
  else out.n_actions = 0;
  out.value = r.value;
  out.stats = std::move(r.stats);
  out.n_options = 0;
}

/// Plays kMax's squads at the root frame: `pick(state, choices, move)` chooses each squad's
/// option (a squad with one option takes it), then reads the orders every ready group got.
template <class Pick>
void decide_squads(const model::PortfolioGame& game, const model::GameState& root, model::SquadChoices& choices, Decision& out,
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
    out.actions[out.n_actions++] = {static_cast<std::int16_t>(g),
                                    {after.order == model::Order::kNothing ? model::Order::kIdle : after.order, after.target}};
  }
  out.has_move = out.n_actions > 0;
}

/// The move of `choices` that means the same as `want` (-1 when none does).
inline int find_option(const model::SquadChoices& choices, const model::ScriptMove& want) noexcept {
  for (int o = 0; o < choices.n; ++o)
    if (model::ScriptMove{static_cast<std::uint8_t>(o), choices.option[o]} == want) return o;
  return -1;
}

inline int squads_left(const model::GameState& s) noexcept { return model::ScriptPortfolio::ready_squads(s, Player::kMax); }

/// The share of what is left of `budget` for one of `left` squads.
inline SearchBudget slice(const SearchBudget& budget, int left) noexcept {
  SearchBudget b = budget;
  left = std::max(1, left);
  if (budget.has_deadline()) b.deadline_ns = now_ns() + std::max<std::int64_t>(0, (budget.deadline_ns - now_ns()) / left);
  if (budget.iterations) b.iterations = std::max<std::uint64_t>(1, budget.iterations / static_cast<std::uint64_t>(left));
  return b;
}

}  // namespace staralgo::planner
