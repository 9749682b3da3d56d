// Helpers the search strategies share: taking an engine's result as the Decision, playing kMax's
// squads one by one at the root frame over squad scripts, and splitting a budget over squads.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "staralgo/core/clock.h"
#include "staralgo/model/portfolio_game.h"
#include "strategy.h"

namespace staralgo::planner {

/// Plan stability's test: a challenger (mean, standard deviation and visits of its values)
/// replaces the incumbent only when its mean is higher by `z` standard errors of the difference
/// and by at least `margin`. The margin matters where every playout gives nearly the same value
/// (the armies far apart): the standard error is then near zero and any difference, however
/// small, would pass. False when the challenger has fewer than two visits.
inline bool clearly_better(double mean, double sd, std::uint64_t visits, double incumbent_mean, double incumbent_sd,
                           std::uint64_t incumbent_visits, double z, double margin) noexcept {
  if (visits < 2) return false;
  const double se = std::sqrt(sd * sd / static_cast<double>(visits) +
                              incumbent_sd * incumbent_sd / static_cast<double>(std::max<std::uint64_t>(incumbent_visits, 2)));
  return mean - incumbent_mean > std::max(z * se, margin);
}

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

/// Plays a searched line (one move per squad, in decision order) at the root: squads take the
/// line's moves while the line matches their choices; from the first that it does not, every
/// squad keeps its script (hold when it has none).
inline void replay_line(const model::PortfolioGame& game, const model::GameState& root, model::SquadChoices& choices,
                        const model::ScriptMove* line, int length, Decision& out) noexcept {
  int next = 0;
  decide_squads(game, root, choices, out, [&](const model::GameState& s, const model::SquadChoices& ch, model::ScriptMove& mv) {
    const int o = next < length ? find_option(ch, line[next]) : -1;
    if (o >= 0) {
      ++next;
      game.decode(ch, static_cast<std::uint64_t>(o), mv);
    } else {
      next = length;
      game.most_probable(s, ch, mv);
    }
  });
}

/// The first decided squad's options as the decision's explanation: `stats(hash, visits,
/// mean)` fills an option's statistics from the search; `chosen` is the move taken (or null).
template <class Stats>
void explain_options(const model::PortfolioGame& game, const model::SquadChoices& root_moves, bool has_move,
                     const model::ScriptMove* chosen, Stats&& stats, Decision& out) noexcept {
  out.n_options = 0;
  out.options_group = root_moves.squad.n > 0 ? root_moves.squad.members[0] : -1;
  for (int o = 0; o < root_moves.n && has_move; ++o) {
    model::ScriptMove m;
    game.decode(root_moves, static_cast<std::uint64_t>(o), m);
    Decision::Option& d = out.options[out.n_options++];
    d = {m.option, 0, 0.0, chosen != nullptr && m == *chosen};
    stats(m.hash(), d.visits, d.mean);
  }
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
