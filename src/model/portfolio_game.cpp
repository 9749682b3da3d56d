#include "staralgo/model/portfolio_game.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "staralgo/core/error.h"
#include "staralgo/core/scratch.h"

namespace staralgo::model {

void PortfolioParams::validate() const {
  scripts.validate();
  if (!(keep >= 0 && keep <= 1)) throw InvalidArgument(fmt::format("PortfolioParams.keep = {}: must be in [0, 1]", keep));
  if (!(keep_opponent >= 0 && keep_opponent <= 1))
    throw InvalidArgument(fmt::format("PortfolioParams.keep_opponent = {}: must be in [0, 1]", keep_opponent));
  if (!(stability_margin >= 0 && stability_margin <= 2))
    throw InvalidArgument(fmt::format("PortfolioParams.stability_margin = {}: must be in [0, 2]", stability_margin));
  if (!(stability >= 0 && stability <= 10))
    throw InvalidArgument(fmt::format("PortfolioParams.stability = {}: must be in [0, 10]", stability));
  if (!(playout_noise >= 0 && playout_noise <= 0.5))
    throw InvalidArgument(fmt::format("PortfolioParams.playout_noise = {}: must be in [0, 0.5]", playout_noise));
  if (default_script != Script::kHold && default_script != Script::kGather)
    throw InvalidArgument(fmt::format("PortfolioParams.default_script = {}: must be hold or gather", to_string(default_script)));
}

PortfolioGame::PortfolioGame(const ForwardModel& model, const Evaluation& eval, PortfolioParams params)
    : base_(model, eval), portfolio_(model, params.scripts), params_(params) {
  params_.validate();
}

void PortfolioGame::moves(const State& s, Player p, Moves& out) const noexcept {
  out.player = p;
  portfolio_.next_squad(s, p, out.squad);
  out.n = portfolio_.options(s, out.squad, out.option, out.actions);
}

int PortfolioGame::option_of(const Moves& m, Script script) noexcept {
  if (script == Script::kNone) return -1;
  const auto bit = static_cast<ScriptMask>(1u << static_cast<int>(script));
  for (int o = 0; o < m.n; ++o)
    if (m.option[o].scripts & bit) return o;
  return -1;
}

void PortfolioGame::decode(const Moves& m, std::uint64_t i, Move& out) const noexcept {
  out.pick = static_cast<std::uint8_t>(i);
  out.option = m.option[i];
}

void PortfolioGame::sample_uniform(const Moves& m, Rng& rng, Move& out) const noexcept {
  decode(m, m.n > 0 ? rng.below(static_cast<std::uint64_t>(m.n)) : 0, out);
}

Script PortfolioGame::playout_script(const State& s, const Squad& q) const noexcept {
  const auto current = static_cast<Script>(s.group(q.members[0]).script);
  if (q.player != Player::kMin) return current;
  // An opponent without a script holds; one that defended holds once the threat is gone
  // (while it lasts keep_option() / playout_step() take defend first).
  return current == Script::kNone || (current == Script::kDefend && params_.opponent_defends) ? Script::kHold : current;
}

int PortfolioGame::keep_option(const State& s, const Moves& m) const noexcept {
  if (m.squad.n == 0) return -1;
  if (defends(m.player))
    if (const int o = option_of(m, Script::kDefend); o >= 0) return o;
  return option_of(m, playout_script(s, m.squad));
}

void PortfolioGame::sample_policy(const State& s, const Moves& m, Rng& rng, Move& out) const noexcept {
  const double keep = m.player == Player::kMin ? params_.keep_opponent : params_.keep;
  if (m.squad.n > 0 && rng.uniform() < keep) {
    const int o = keep_option(s, m);
    if (o >= 0) {
      decode(m, static_cast<std::uint64_t>(o), out);
      return;
    }
  }
  sample_uniform(m, rng, out);
}

void PortfolioGame::perturb_fights(State& s, Moves& buf, Rng& rng) const noexcept {
  const Frame now = s.frame();
  const Frame elapsed = now - buf.noise_frame;
  buf.noise_frame = now;
  if (elapsed <= 0) return;
  // One factor of variance a^2 / 3 per 24 frames, summed over the frames elapsed (capped at the
  // longest fight an Attack order covers), and the factor kept away from 0.
  const double a = params_.playout_noise * std::sqrt(std::min<double>(elapsed, model().params().max_attack_frames) / 24.0);
  // Contact asked once per region (a state's groups stand in few regions).
  RegionId asked[kMaxGroups];
  bool fighting[kMaxGroups];
  int n_asked = 0;
  for (Group& g : s.groups()) {
    if (g.count == 0) continue;
    int k = 0;
    while (k < n_asked && asked[k] != g.region) ++k;
    if (k == n_asked) asked[n_asked] = g.region, fighting[n_asked++] = model().in_contact(s, g.region);
    if (!fighting[k]) continue;
    const double f = std::clamp(1.0 + a * (2.0 * rng.uniform() - 1.0), 0.25, 1.75);
    const HitPoints max_pool = model().catalog().type(g.type).max_pool() * kHpOne;
    g.hp = std::clamp<HitPoints>(static_cast<HitPoints>(std::lround(g.hp * f)), 1, std::max<HitPoints>(1, max_pool));
  }
}

void PortfolioGame::playout_step(State& s, Player p, Moves& buf, Rng& rng) const noexcept {
  if (params_.playout_noise > 0) perturb_fights(s, buf, rng);
  buf.player = p;
  portfolio_.next_squad(s, p, buf.squad);
  if (buf.squad.n == 0) {
    buf.n = 0;
    return;
  }
  const Script current = playout_script(s, buf.squad);
  const double keep = p == Player::kMin ? params_.keep_opponent : params_.keep;
  Move mv;
  // A squad that keeps its script evaluates only that script (an opponent under attack at
  // home: defend first, as keep_option() does).
  bool kept = false;
  if (current != Script::kNone && rng.uniform() < keep) {
    kept = defends(p) && portfolio_.option_for(s, buf.squad, Script::kDefend, buf.option[0], buf.actions);
    if (!kept) kept = portfolio_.option_for(s, buf.squad, current, buf.option[0], buf.actions);
  }
  if (kept) {
    buf.n = 1;
    decode(buf, 0, mv);
  } else {
    buf.n = portfolio_.options(s, buf.squad, buf.option, buf.actions);
    sample_uniform(buf, rng, mv);
  }
  if (params_.long_moves && mv.pick < buf.n)
    for (int k = 0; k < buf.squad.n; ++k) {
      Action& a = buf.actions[mv.pick * buf.squad.n + k];
      if (a.order == Order::kMove) a.target = portfolio_.long_move(s, buf.squad.members[k], a.target, mv.option.goal);
    }
  apply(s, buf, mv);
  // A holding opponent that will hold at each later decision too: no later decision (see
  // PortfolioParams::steady_holds). Members in contact keep their Attack order and its end.
  if (kept && p == Player::kMin && current == Script::kHold && params_.steady_holds && params_.keep_opponent >= 1 && !defends(p))
    for (int k = 0; k < buf.squad.n; ++k) {
      Group& g = s.group(buf.squad.members[k]);
      if (g.order == Order::kIdle) g.end = kFrameNever;
    }
}

void PortfolioGame::most_probable(const State& s, const Moves& m, Move& out) const noexcept {
  const int o = m.squad.n > 0 ? option_of(m, static_cast<Script>(s.group(m.squad.members[0]).script)) : -1;
  decode(m, static_cast<std::uint64_t>(o >= 0 ? o : 0), out);
}

void PortfolioGame::summarize(const State& s, const Moves& m, ChoiceSummary& out) const noexcept {
  out.player = m.player;
  out.has_squad = m.squad.n > 0;
  out.n = static_cast<std::uint8_t>(m.n);
  out.keep_pick = static_cast<std::int8_t>(keep_option(s, m));
  out.probable_pick = static_cast<std::int8_t>(m.squad.n > 0 ? option_of(m, static_cast<Script>(s.group(m.squad.members[0]).script)) : -1);
  for (int o = 0; o < kScriptCount; ++o) out.option[o] = o < m.n ? m.option[o] : ScriptOption{};
  if (m.n == 0) out.option[0] = m.option[0];  // decode(m, 0) reads it
}

void PortfolioGame::sample_uniform(const ChoiceSummary& c, Rng& rng, Move& out) const noexcept {
  const std::uint8_t pick = c.n > 0 ? static_cast<std::uint8_t>(rng.below(c.n)) : 0;
  out.pick = pick;
  out.option = c.option[pick];
}

void PortfolioGame::sample_policy(const ChoiceSummary& c, Rng& rng, Move& out) const noexcept {
  const double keep = c.player == Player::kMin ? params_.keep_opponent : params_.keep;
  if (c.has_squad && rng.uniform() < keep && c.keep_pick >= 0) {
    out.pick = static_cast<std::uint8_t>(c.keep_pick);
    out.option = c.option[c.keep_pick];
    return;
  }
  sample_uniform(c, rng, out);
}

void PortfolioGame::most_probable(const ChoiceSummary& c, Move& out) const noexcept {
  const std::uint8_t pick = c.probable_pick >= 0 ? static_cast<std::uint8_t>(c.probable_pick) : 0;
  out.pick = pick;
  out.option = c.option[pick];
}

void PortfolioGame::apply(State& s, const Moves& m, const Move& mv) const noexcept {
  if (m.n == 0 || mv.pick >= m.n) return;
  Scratch<GroupAction, kMaxGroups> acts;
  const int n = m.squad.n;
  // The script a squad remembers: its own when this option stands for it, else the option's.
  const Script current = n > 0 ? static_cast<Script>(s.group(m.squad.members[0]).script) : Script::kNone;
  const ScriptOption& o = m.option[mv.pick];
  Script keep = current != Script::kNone && (o.scripts & (1u << static_cast<int>(current))) ? current : o.script;
  // An opponent that answers an attack on its base remembers that it defends (so that it holds
  // once the threat is gone), whichever script the merged option is first named after.
  if (defends(m.player) && keep != current && (o.scripts & (1u << static_cast<int>(Script::kDefend)))) keep = Script::kDefend;
  for (int k = 0; k < n; ++k) {
    acts[k] = {m.squad.members[k], m.actions[mv.pick * n + k]};
    s.group(m.squad.members[k]).script = static_cast<std::uint8_t>(keep);
  }
  const Player first = s.first_mover();
  model().apply(s, m.player, {acts.data(), static_cast<std::size_t>(n)});
  // One squad at a time: the mover keeps the move while it has ready groups; the first mover
  // flips (in ForwardModel::apply) only with its last squad.
  if (s.has_ready(m.player)) s.set_first_mover(first);
}

double PortfolioGame::value(const State& s) const noexcept {
  if (!params_.settle_fights) return base_.value(s);
  State settled = s;
  model().settle_fights(settled);
  return base_.value(settled);
}

void PortfolioGame::infer_scripts(State& s, Player p) const noexcept {
  const RegionGraph& graph = model().graph();
  auto to_buildings = [&](const Group& g, RegionId from) {
    float best = kUnreachable;
    for (const Group& b : s.groups())
      if (b.player != p && b.is_building()) best = std::min(best, g.is_flyer() ? graph.air_distance(from, b.region) : graph.ground_distance(from, b.region));
    return best;
  };
  for (Group& g : s.groups()) {
    if (g.player != p || g.is_building() || g.script != 0) continue;
    Script sc = Script::kHold;
    if ((g.order == Order::kMove || g.order == Order::kRetreat) && g.end > s.frame() && g.target != g.region)
      sc = to_buildings(g, g.target) < to_buildings(g, g.region) ? Script::kAdvance
           : g.order == Order::kRetreat                             ? Script::kFallBack
                                                                    : Script::kHold;
    g.script = static_cast<std::uint8_t>(sc);
  }
}

void PortfolioGame::default_scripts(State& s, Player p) const noexcept {
  if (params_.default_script == Script::kHold) return;  // validate() admits hold and gather only
  for (Group& g : s.groups())
    if (g.player == p && !g.is_building() && g.script == 0) g.script = static_cast<std::uint8_t>(params_.default_script);
}

std::uint64_t PortfolioGame::state_key(const State& s) const noexcept {
  std::uint64_t k = base_.state_key(s);
  for (const Group& g : s.groups()) {
    const bool ready = !g.is_building() && g.end <= s.frame();
    std::uint64_t h = (static_cast<std::uint64_t>(ready) << 40) ^
                      (ready ? 0 : (static_cast<std::uint64_t>(g.order) << 32 | static_cast<std::uint64_t>(g.target) << 8)) ^
                      (static_cast<std::uint64_t>(g.region) << 16) ^ (static_cast<std::uint64_t>(g.type) << 48) ^
                      static_cast<std::uint64_t>(g.player);
    h *= 0xC2B2AE3D27D4EB4Full;
    h ^= h >> 29;
    k += h;
  }
  return k;
}

}  // namespace staralgo::model
