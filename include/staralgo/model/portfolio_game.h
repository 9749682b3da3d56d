// PortfolioGame: the abstract StarCraft game with squad scripts as the moves — the shape of
// search/game.h's DurativeGame concept, like RtsGame, over a smaller and better action space.
//
// A decision is one squad's (squad_scripts.h): the ready groups of the mover in one region and
// movement class choose one of the portfolio's options; the squad holding the most hit points
// decides first, then the next, until the mover has no ready group left (the first mover is kept
// meanwhile, so kMax still decides all its squads first at the root). A group remembers the
// script it follows (Group::script). Playouts are driven by scripts on both sides: a squad keeps
// its script with probability `keep`, else draws an option uniformly — so the opponent model is a
// set of plausible opponents (a squad that holds, advances, falls back, gathers...), not a prior
// learned from one bot's replays. With no script yet (the opponent at the root) it draws.
//
// Moves are the option itself (script, fight, goal), so a child is matched by what it means,
// not by its index. Stateless apart from references; thread-safe, allocation-free.
#pragma once

#include <cstdint>

#include "staralgo/model/rts_game.h"
#include "staralgo/model/squad_scripts.h"

namespace staralgo::model {

/// The choices of one squad.
struct SquadChoices {
  Player player = Player::kNone;
  Squad squad;
  int n = 0;
  ScriptOption option[kScriptCount];
  Action actions[kScriptCount * kMaxGroups];  ///< option o, member m at [o * squad.n + m]
  /// Playouts with fight noise (PortfolioParams::playout_noise): the frame of the last draw;
  /// each decision draws for the frames since. Kept across playouts (the search has no
  /// playout-start hook): a playout's first decision usually finds the previous playout's
  /// later end here and draws nothing, but one starting after it draws for that gap too.
  Frame noise_frame = 0;
};

/// One squad's pick.
struct ScriptMove {
  std::uint8_t pick = 0;  ///< index into SquadChoices::option
  ScriptOption option;
  std::uint64_t hash() const noexcept {
    return (static_cast<std::uint64_t>(option.script) << 40 | static_cast<std::uint64_t>(option.fight) << 32 | option.goal) *
               0x9E3779B97F4A7C15ull +
           0x5C417;
  }
  friend bool operator==(const ScriptMove& a, const ScriptMove& b) noexcept {
    return a.option.script == b.option.script && a.option.fight == b.option.fight && a.option.goal == b.option.goal;
  }
};

/// What the tree policy needs of one node's choices (search/game.h, HasChoiceSummary): the
/// options, and which of them the squad's script stands for.
struct ChoiceSummary {
  Player player = Player::kNone;
  bool has_squad = false;
  std::uint8_t n = 0;
  std::int8_t keep_pick = -1;      ///< the option of the script the squad follows in playouts
  std::int8_t probable_pick = -1;  ///< the option of the squad's own script (most_probable)
  ScriptOption option[kScriptCount];
};

struct PortfolioParams {
  ScriptParams scripts;
  double keep = 0.8;  ///< playouts: probability that a ready squad of kMax keeps its script
  /// Playouts: the same for kMin's squads; an opponent squad with no script yet holds. 1: the
  /// opponent goes on doing what it is seen doing (the tree still searches its options).
  double keep_opponent = 1.0;
  /// Plan stability: a squad switches from the script it follows (hold when none) only to an
  /// option whose mean beats it by this many standard errors of the difference (0: always the
  /// search's choice).
  double stability = 2.0;
  /// ... and by at least this much (values are in [-1, 1]): where every playout gives nearly
  /// the same value (the armies far apart) the standard error is near zero, and without a
  /// floor a difference of noise passes the test.
  double stability_margin = 0.0;
  /// The opponent's scripts at the root come from its observed orders (infer_scripts); false:
  /// drawn uniformly in the playouts.
  bool infer_opponent = true;
  /// The plan a squad of ours follows before any search chose one (new production, the first
  /// call): plan stability's incumbent, and the script it keeps in playouts. kHold: it stays
  /// where it is; kGather: it joins the largest army (and strikes with it once gathered).
  Script default_script = Script::kHold;
  /// Values are read after the fights under way are played to their end
  /// (ForwardModel::settle_fights): a horizon that falls in a fight does not value it half-fought.
  bool settle_fights = false;
  /// Playouts: an opponent squad that keeps its script defends instead while one of its bases
  /// holds our units (the defend script has a goal), and holds where it is once the threat is
  /// gone: the opponent goes on doing what it is seen doing, except that it answers an attack
  /// on its bases, as any bot does. false: it keeps its script whatever happens.
  bool opponent_defends = false;
  /// Playouts: a squad moving towards its goal walks on through every region that holds no
  /// enemy in one order (ScriptPortfolio::long_move) instead of deciding again at each border,
  /// stopping at the first region with enemies or at the goal. Fewer decisions per playout;
  /// an enemy that walks into a region the squad is crossing is not met on the way.
  bool long_moves = false;
  /// Playouts: an opponent squad that keeps holding out of contact stays idle to the end of
  /// the playout instead of for `ModelParams::idle_frames`. With `keep_opponent` 1 and without
  /// `opponent_defends` it would hold again at every later decision anyway (an idle group
  /// fights whoever comes into its region, as an attacking one does), so only the decision
  /// points go: about a third of a playout's decisions, each an end of the forward model's step.
  bool steady_holds = true;
  /// Playouts: fights are uncertain (0: off). At each playout decision every group in a region
  /// in contact has its pool scaled by 1 + U(-a, a), a = playout_noise * sqrt(frames since the
  /// last draw / 24) — the variance of one U(-playout_noise, playout_noise) factor per second
  /// of fighting, as a bot's fights differ from any prediction. The tree's own steps stay
  /// exact; playouts then sample how a fight may go, so an attack that wins only when the
  /// prediction is exact is valued as the gamble it is. Only the playout fast path
  /// (playout_step) draws: a deterministic search (Negamax's leaf playouts) is not affected.
  double playout_noise = 0.0;
  void validate() const;
};

class PortfolioGame {
 public:
  using State = GameState;
  using Moves = SquadChoices;
  using Move = ScriptMove;
  using ChoiceSummary = model::ChoiceSummary;

  /// The model and evaluation must outlive the game.
  PortfolioGame(const ForwardModel& model, const Evaluation& eval, PortfolioParams params = {});

  const ForwardModel& model() const noexcept { return base_.model(); }
  const ScriptPortfolio& portfolio() const noexcept { return portfolio_; }
  const PortfolioParams& params() const noexcept { return params_; }

  Player to_move(const State& s) const noexcept { return base_.to_move(s); }
  bool terminal(const State& s) const noexcept { return base_.terminal(s); }
  Frame frame(const State& s) const noexcept { return s.frame(); }
  void advance(State& s, Frame limit) const noexcept { base_.advance(s, limit); }
  void moves(const State& s, Player p, Moves& out) const noexcept;
  std::uint64_t move_count(const Moves& m) const noexcept { return static_cast<std::uint64_t>(m.n); }
  void decode(const Moves& m, std::uint64_t i, Move& out) const noexcept;
  /// Choice i of a summary (i < c.n), as decode() gives it from the moves summarized.
  void decode(const ChoiceSummary& c, std::uint64_t i, Move& out) const noexcept {
    out.pick = static_cast<std::uint8_t>(i);
    out.option = c.option[i];
  }
  void sample_uniform(const Moves& m, Rng& rng, Move& out) const noexcept;
  /// Keeps the squad's script with probability `keep`, else draws uniformly.
  void sample_policy(const State& s, const Moves& m, Rng& rng, Move& out) const noexcept;
  /// One playout decision of `p` in place (search/game.h's optional fast path): the next squad
  /// keeps its script with probability `keep` — only that script is evaluated — else draws one
  /// of all the options uniformly. The same distribution as moves() + sample_policy().
  void playout_step(State& s, Player p, Moves& buf, Rng& rng) const noexcept;
  /// playout_noise's draw for the frames since buf.noise_frame (see there); public for tests.
  void perturb_fights(State& s, Moves& buf, Rng& rng) const noexcept;
  /// The squad's current script when it is offered, else hold.
  void most_probable(const State& s, const Moves& m, Move& out) const noexcept;
  /// The same draws from a node's stored summary of `m` (search/game.h, HasChoiceSummary).
  void summarize(const State& s, const Moves& m, ChoiceSummary& out) const noexcept;
  void sample_policy(const ChoiceSummary& c, Rng& rng, Move& out) const noexcept;
  void sample_uniform(const ChoiceSummary& c, Rng& rng, Move& out) const noexcept;
  void most_probable(const ChoiceSummary& c, Move& out) const noexcept;
  std::uint64_t move_count(const ChoiceSummary& c) const noexcept { return c.n; }
  void apply(State& s, const Moves& m, const Move& mv) const noexcept;
  double value(const State& s) const noexcept;
  std::uint64_t move_hash(const Move& m) const noexcept { return m.hash(); }

  std::size_t state_bytes(const State& s) const noexcept { return base_.state_bytes(s); }
  void store_state(const State& s, void* out) const noexcept { base_.store_state(s, out); }
  void load_state(const void* in, State& s) const noexcept { base_.load_state(in, s); }
  std::size_t move_bytes(const Move&) const noexcept { return sizeof(Move); }
  void store_move(const Move& m, void* out) const noexcept { std::memcpy(out, &m, sizeof(Move)); }
  void load_move(const void* in, Move& m) const noexcept { std::memcpy(&m, in, sizeof(Move)); }
  std::uint64_t state_hash(const State& s) const noexcept { return base_.state_hash(s); }
  /// RtsGame's composition key plus which groups are ready and where committed ones go: a
  /// node's children are one squad's options, so a reused node must have the same squad to move.
  std::uint64_t state_key(const State& s) const noexcept;

  /// Opponent model at a root: each of `p`'s groups without a script gets the one its observed
  /// order suggests — a move that brings it nearer the other side's buildings: advance; any
  /// other retreat: fall back; any other move (going home, gathering) and otherwise (holding,
  /// fighting): hold — a defender that walks home fights there (fall-back would have it leave
  /// its own base when attacked, which made attacks look cheap). The enemy is assumed to go on
  /// doing what it is seen doing; playouts and the tree may still change it.
  void infer_scripts(State& s, Player p) const noexcept;
  /// Each of `p`'s mobile groups without a script gets PortfolioParams::default_script (none
  /// when that is kHold: a squad without a script holds anyway, and draws in playouts).
  void default_scripts(State& s, Player p) const noexcept;

  /// The option of `m` that stands for `script` (-1 when none does).
  static int option_of(const Moves& m, Script script) noexcept;

 private:
  /// The script a squad follows in playouts (an opponent squad without one holds).
  Script playout_script(const State& s, const Squad& q) const noexcept;
  /// The option of `m` a squad that keeps its script takes (-1 when none stands for it).
  int keep_option(const State& s, const Moves& m) const noexcept;
  bool defends(Player p) const noexcept { return p == Player::kMin && params_.opponent_defends; }

  RtsGame base_;
  ScriptPortfolio portfolio_;
  PortfolioParams params_;
};

}  // namespace staralgo::model
