// negamax and negamax-classic: alpha-beta considering durations (search/negamax.h) over squad
// scripts (the default) or over the original per-group orders, and the plain fixed-depth
// minimax — their settings, schemas and strategies. Adding a key: one line in a schema below.
#include <algorithm>
#include <cmath>

#include "search_settings.h"
#include "squad_decisions.h"
#include "staralgo/search/negamax.h"

namespace staralgo::planner {

namespace {

using model::PortfolioGame;

struct Settings {
  search::NegamaxParams engine;  // seed comes from the PlannerConfig
  ActionSpace actions = ActionSpace::kScripts;
  /// Over scripts a squad no search has chosen a plan for gathers with the army, as MCTSCD's
  /// does (the engine's default is hold). With the search's candidates ordered the script a
  /// squad follows first, a tie keeps that plan, so where no playout reaches a fight within
  /// the horizon the army gathers and then strikes instead of holding for the whole game:
  /// against hold on the 22 sc1 grids 0.739 against 0.568 (docs/results.md, 2026-12-25).
  model::PortfolioParams portfolio = [] {
    model::PortfolioParams p;
    p.default_script = model::Script::kGather;
    return p;
  }();
  /// Unset: 720 frames over scripts (measured stronger than static leaves, results.md), the
  /// engine's 0 (static leaves) over orders.
  std::optional<Frame> leaf_playout;
  /// Over scripts: the opponent's decisions at the root's frame follow its policy (as `blind`)
  /// while the planner has not yet seen it move a squad in this game, and are searched as
  /// answers to ours from then on: MCTSCD's passive-opponent model (mctscd_strategy.cpp), so
  /// the two searches compare over the same model of the opponent.
  bool blind_while_passive = true;
};

const ParamSchema<Settings>& schema() {
  static const ParamSchema<Settings> s = [] {
    ParamSchema<Settings> t;
    t.number("depth", 1, 120, "deepest iteration of the iterative deepening, in decisions", [](Settings& x) -> auto& { return x.engine.max_depth; });
    t.number("children", 1, 32, "children per node (the rest of a large joint-action space is not searched)",
             [](Settings& x) -> auto& { return x.engine.max_children; });
    t.number("tt_bits", 4, 24, "transposition table of 2^tt_bits entries of 16 bytes", [](Settings& x) -> auto& { return x.engine.tt_bits; });
    t.flag("tt", "use the transposition table", [](Settings& x) -> auto& { return x.engine.use_tt; });
    t.number("horizon", 1, 86400, "leaves lie at most this many frames past the root", [](Settings& x) -> auto& { return x.engine.horizon_frames; });
    t.number("playout_frames", 0, 86400, "scripted playout before a leaf is valued (auto: 720 over scripts, 0 over orders)",
             [](Settings& x) -> auto& { return x.leaf_playout; });
    t.number("discount", 0.5, 1, "value discount per 10 frames", [](Settings& x) -> auto& { return x.engine.discount_per_10_frames; });
    t.flag("passive", "scripts: the opponent's decisions at the root's frame follow its policy (as blind=1) until the planner has seen it move a squad in this game",
           [](Settings& x) -> auto& { return x.blind_while_passive; });
    t.flag("blind", "the opponent's decisions at the root's frame follow the game's policy (its own script), not its best answer to ours",
           [](Settings& x) -> auto& { return x.engine.blind_opponent; });
    add_portfolio_keys(t, [](Settings& x) -> auto& { return x.actions; }, [](Settings& x) -> auto& { return x.portfolio; });
    return t;
  }();
  return s;
}

struct ClassicSettings {
  int depth = 2;  // no pruning: the tree grows as children^depth
  int children = search::NegamaxParams{}.max_children;
  Frame horizon = search::NegamaxParams{}.horizon_frames;
};

const ParamSchema<ClassicSettings>& classic_schema() {
  static const ParamSchema<ClassicSettings> s = [] {
    ParamSchema<ClassicSettings> t;
    t.number("depth", 1, 6, "the fixed depth in decisions (no pruning: keep it small)", [](ClassicSettings& x) -> auto& { return x.depth; });
    t.number("children", 1, 32, "children per node", [](ClassicSettings& x) -> auto& { return x.children; });
    t.number("horizon", 1, 86400, "leaves lie at most this many frames past the root", [](ClassicSettings& x) -> auto& { return x.horizon; });
    return t;
  }();
  return s;
}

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

// Negamax decides one squad per search, splitting the budget over the squads still to decide.
class PortfolioNegamaxStrategy final : public Strategy {
 public:
  PortfolioNegamaxStrategy(const StrategyContext& c, const search::NegamaxParams& p, const model::PortfolioParams& portfolio,
                           bool blind_while_passive)
      : game_(c.game.model(), c.eval, portfolio), engine_(game_, p), anytime_(p.iterative_deepening),
        c_infer_(portfolio.infer_opponent), blind_(p.blind_opponent), blind_while_passive_(blind_while_passive) {}
  void observed(const OpponentHistory& history) noexcept override {
    if (blind_while_passive_) engine_.set_blind_opponent(blind_ || !history.seen_moving);
  }
  void decide(const model::GameState& root, const SearchBudget& budget, Executor&, Decision& out) noexcept override {
    search::SearchStats total;
    double value = 0;
    const std::int64_t t0 = now_ns();
    model::GameState start = root;
    if (c_infer_) game_.infer_scripts(start, Player::kMin);
    game_.default_scripts(start, Player::kMax);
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
  bool blind_;  // blind_opponent as configured
  bool blind_while_passive_;
};

std::unique_ptr<Strategy> make(const StrategyContext& c) {
  Settings st;
  schema().apply(c.spec, st);
  search::NegamaxParams p = st.engine;
  p.seed = c.config.seed;
  const bool scripts = st.actions == ActionSpace::kScripts;
  p.playout_frames = st.leaf_playout.value_or(scripts ? Frame{720} : p.playout_frames);
  if (scripts) return std::make_unique<PortfolioNegamaxStrategy>(c, p, st.portfolio, st.blind_while_passive);
  return std::make_unique<NegamaxStrategy>(c.game, p);
}

std::unique_ptr<Strategy> make_classic(const StrategyContext& c) {
  ClassicSettings st;
  classic_schema().apply(c.spec, st);
  search::NegamaxParams p = search::NegamaxParams::classic(st.depth);
  p.max_children = st.children;
  p.horizon_frames = st.horizon;
  p.seed = c.config.seed;
  return std::make_unique<NegamaxStrategy>(c.game, p);
}

}  // namespace

const Algorithm& negamax_algorithm() {
  static const Algorithm a{{"negamax", "iterative-deepening alpha-beta considering durations with a transposition table", schema().infos()}, make};
  return a;
}

const Algorithm& negamax_classic_algorithm() {
  static const Algorithm a{{"negamax-classic", "plain fixed-depth minimax (no pruning, no table), the original's intent", classic_schema().infos()},
                           make_classic};
  return a;
}

}  // namespace staralgo::planner
