// mctscd: Monte-Carlo tree search considering durations (search/mctscd.h) over squad scripts
// (the default) or over the original per-group orders — its settings, their schema and its
// strategies. Adding a key: one line in schema() below.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "search_settings.h"
#include "staralgo/core/error.h"
#include "squad_decisions.h"
#include "staralgo/search/mctscd.h"
#include "staralgo/search/naive_mc.h"

namespace staralgo::planner {

namespace {

using model::PortfolioGame;

struct Settings {
  search::MctscdParams engine;   // threads and seed come from the PlannerConfig
  ActionSpace actions = ActionSpace::kScripts;
  /// Over scripts a squad no search has chosen a plan for gathers with the army (Negamax's too
  /// since 2026-12-25; the engine's default is hold): against hold 0.763 over 396 games against
  /// 0.727, 8 losses against 21; against Negamax 0.596 against 0.587 (docs/results.md,
  /// 2026-12-18, night).
  model::PortfolioParams portfolio = [] {
    model::PortfolioParams p;
    p.default_script = model::Script::kGather;
    return p;
  }();
  /// One search per squad with its share of the budget (true), or one search whose principal
  /// line decides the squads (false).
  bool per_squad = false;
  /// Over scripts: the opponent's decisions at the root's frame follow its policy (as
  /// `blind`) while the planner has not yet seen it move a squad in this game
  /// (OpponentHistory::seen_moving), and are searched as answers to ours from then on. A tree
  /// that lets an opponent answer our simultaneous choice is a worst case worth assuming of a
  /// searcher; of an opponent that has never left its positions it makes every advance look
  /// punished by a counter-attack that does not come. On since 2026-12-24 (fifteenth
  /// session; all 33 mirrors, seed 7): against hold at equal iterations 0.838 against 0.725,
  /// simulate-retreat 0.848 against 0.831, attack-nearest 0.982 against 0.965, Negamax 0.649
  /// against 0.626, the default without it 0.490 head to head, and 20 ms against 5 ms 0.583
  /// against 0.545 (docs/results.md).
  bool blind_while_passive = true;
  /// Unset: UCB1 over scripts (the informed prior exists only over orders), engine's over orders.
  std::optional<search::TreePolicy> tree_policy;
  /// Unset: 720 frames (30 s) over scripts, engine's 2,880 over orders. Scripts reach their
  /// fights sooner than the prior's random orders; over scripts 720 scored best against Negamax
  /// of 480 / 720 / 960 / 1,440 (within the runs' spread) and as well against the scripts
  /// (docs/results.md).
  std::optional<Frame> horizon;
  /// Over scripts: the root's joint decision by a tree over the squads in turn (false), or by
  /// NaiveMC's combinatorial bandit (true; search/naive_mc.h).
  bool naive_root = false;
  search::NaiveMcParams naive;
  /// Unset: over scripts, minimax backups at the opponent's nodes with weight 0.5 (against
  /// Negamax it scored above plain means by about 0.03, inside single runs' spread, and above
  /// backups at both kinds of node and weight 1: results.md); over orders the engine's (off).
  std::optional<double> minimax;
  std::optional<bool> minimax_min_only;
  /// Over scripts: a later squad takes the line's move only when its node has this many
  /// visits (else it keeps its script).
  int line_visits = 8;
  /// Over scripts: a later squad of the line leaves its script only for a clearly better option
  /// (plan stability's test against its own script's sibling). On since 2026-12-18, with
  /// kept_line: against Negamax 0.616 over 396 games (kept_line alone 0.626, line_stability
  /// alone 0.614, neither 0.596: all within one run's spread); without it a later squad takes
  /// the line's move on noise where every option is worth the same (test
  /// PlannerDefaultScript.GatherBringsASplitArmyTogetherHoldLeavesItToChance).
  bool line_stability = true;
  /// Over scripts: when plan stability keeps the first squad's script against the search's
  /// choice, the later squads take the tree's line below the kept move (true), or keep their
  /// scripts too (false, the behaviour before 2026-12-18). On (docs/results.md).
  bool kept_line = true;
  /// Over scripts: search ahead at calls where no squad of ours is free (Strategy::ponder).
  /// Off: against Negamax 0.597 over 500 games against 0.590 without (docs/results.md), not
  /// worth the budget it spends on calls that would otherwise cost nothing.
  bool ponder = false;
  /// Unset: over scripts, a tree is reused for at most 12 frames after it was built (unbounded
  /// with ponder, whose trees are for a later call); over orders the engine's (no bound).
  /// Reused across calls, the matched node's subtree keeps statistics gathered on predicted
  /// states that the world has since moved away from, and a longer search carries more of
  /// them: with the bound (12 frames: repeated calls on one observation and async slices keep
  /// their tree, calls a decision apart start afresh) 20 ms against 5 ms scored 0.579 over
  /// 594 games on all 33 mirrors (seeds 7, 53, 47) against 0.542 without, and the two
  /// searches met at 5 ms 74 / 74 / 50 (docs/results.md, 2026-12-24, eleventh session).
  std::optional<Frame> reuse_age;
};

const ParamSchema<Settings>& schema() {
  static const ParamSchema<Settings> s = [] {
    ParamSchema<Settings> t;
    t.choice<search::TreePolicy>("policy", "tree policy (auto: ucb1 over scripts, informed over orders)",
                                 {{"ucb1", search::TreePolicy::kUcb1},
                                  {"egreedy", search::TreePolicy::kEpsilonGreedy},
                                  {"informed", search::TreePolicy::kInformedEpsilonGreedy}},
                                 [](Settings& x) -> auto& { return x.tree_policy; });
    t.number("c", 0, 100, "UCB1 exploration constant (values are in [-1, 1])", [](Settings& x) -> auto& { return x.engine.exploration_c; });
    t.number("root_c", -1, 100, "UCB1 exploration constant at the root (-1: c)", [](Settings& x) -> auto& { return x.engine.root_exploration_c; });
    t.number("c_growth", 0, 100, "UCB1 constant growing with a node's visits N: c * (1 + c_growth * ln(N / c_base)) above c_base (0: off)",
             [](Settings& x) -> auto& { return x.engine.exploration_growth; });
    t.number("c_base", 1, 1e9, "visits above which the UCB1 constant grows (with c_growth)",
             [](Settings& x) -> auto& { return x.engine.exploration_base; });
    t.number("eps", 0, 1, "exploration probability of the epsilon-greedy policies", [](Settings& x) -> auto& { return x.engine.epsilon; });
    t.number("pw_c", 0.01, 1000, "progressive widening: children allowed = pw_c * visits^pw_alpha",
             [](Settings& x) -> auto& { return x.engine.pw_c; });
    t.number("pw_alpha", 0.01, 1, "progressive widening exponent", [](Settings& x) -> auto& { return x.engine.pw_alpha; });
    t.number("horizon", 1, 86400, "playouts stop this many frames past the root (auto: 720 over scripts, 2880 over orders)",
             [](Settings& x) -> auto& { return x.horizon; });
    t.number("max_depth", 0, 250, "tree depth cut in decisions (0: none)", [](Settings& x) -> auto& { return x.engine.max_depth; });
    t.choice<bool>("playouts", "default policy over orders: the learned prior or uniform", {{"informed", true}, {"uniform", false}},
                   [](Settings& x) -> auto& { return x.engine.informed_playouts; });
    t.number("discount", 0.5, 1, "value discount per 10 frames of a playout", [](Settings& x) -> auto& { return x.engine.discount_per_10_frames; });
    t.choice<search::FinalChoice>("final", "the root move returned: most visits or best mean",
                                  {{"visits", search::FinalChoice::kMostVisited}, {"mean", search::FinalChoice::kBestMean}},
                                  [](Settings& x) -> auto& { return x.engine.final_choice; });
    t.choice<search::ParallelMode>("parallel", "with threads > 1: one tree per worker (root) or one shared lock-free tree",
                                   {{"root", search::ParallelMode::kRoot}, {"tree", search::ParallelMode::kTree}},
                                   [](Settings& x) -> auto& { return x.engine.parallel; });
    t.number("virtual_loss", 0, 100, "tree mode: losses added per in-flight visit", [](Settings& x) -> auto& { return x.engine.virtual_loss; });
    ParamInfo mem;
    mem.key = "memory_mb";
    mem.type = ParamType::kInt;
    mem.min = 1;
    mem.max = 4096;
    mem.default_value = std::to_string(search::MctscdParams{}.memory_cap_bytes >> 20);
    mem.help = "all search trees together (MiB); a full tree stops growing, the search goes on";
    t.custom(std::move(mem), [](Settings& x, const SpecSetting& v) {
      // At most half the address space: a 32-bit build (a Windows bot DLL) has 2,047 MiB, and
      // 4,096 << 20 would wrap to 0 there.
      constexpr std::size_t kMaxMb = std::numeric_limits<std::size_t>::max() >> 21;
      if (v.integer < 1 || static_cast<unsigned long long>(v.integer) > kMaxMb)
        throw InvalidArgument(fmt::format("key 'memory_mb' = {}: this build can address at most {} MiB", v.integer, kMaxMb));
      x.engine.memory_cap_bytes = static_cast<std::size_t>(v.integer) << 20;
    });
    t.number("minimax", 0, 1, "minimax backups: the weight of a node's minimax beside its mean (0: plain means; auto: 0.5 over scripts, 0 over orders)",
             [](Settings& x) -> auto& { return x.minimax; });
    t.number("minimax_visits", 1, 1000000, "minimax backups: visits a child needs before its minimax counts",
             [](Settings& x) -> auto& { return x.engine.minimax_visits; });
    t.choice<bool>("minimax_at", "minimax backups: at every node, or at the opponent's only, ours backing up means (auto: min over scripts, both over orders)",
                   {{"both", false}, {"min", true}}, [](Settings& x) -> auto& { return x.minimax_min_only; });
    t.number("quiet", 0, 86400, "quiet extension: frames a playout goes on while nothing has happened at the horizon (0: off)",
             [](Settings& x) -> auto& { return x.engine.quiet_extension_frames; });
    t.number("leaf_frames", 0, 86400, "leaf-relative playouts: a playout runs this many frames past its leaf, not to the horizon (0: off)",
             [](Settings& x) -> auto& { return x.engine.leaf_playout_frames; });
    t.number("quiet_max", 0, 86400, "quiet extension: no playout runs more than this many frames past the root",
             [](Settings& x) -> auto& { return x.engine.quiet_max_frames; });
    t.number("quiet_eps", 0, 1, "quiet extension: a value within this of the root's counts as nothing happened",
             [](Settings& x) -> auto& { return x.engine.quiet_epsilon; });
    t.number("deepen", 0, 100000000, "horizon deepening: after this many iterations a tree whose root options are still worth the same (within quiet_eps) restarts with twice the horizon (0: off)",
             [](Settings& x) -> auto& { return x.engine.deepen_after; });
    t.number("deepen_max", 1, 86400, "horizon deepening: the longest horizon, frames past the root",
             [](Settings& x) -> auto& { return x.engine.deepen_max_frames; });
    t.flag("crn", "common random numbers: the k-th playouts below siblings draw the same numbers",
           [](Settings& x) -> auto& { return x.engine.common_random; });
    t.flag("reuse", "keep the subtree matching the next observed root", [](Settings& x) -> auto& { return x.engine.reuse_tree; });
    t.number("reuse_age", 0, 86400, "tree reuse: frames after a tree was built that it may still be reused (0: no bound; auto: 12 over scripts, none with ponder or over orders)",
             [](Settings& x) -> auto& { return x.reuse_age; });
    t.flag("reuse_same", "tree reuse past reuse_age: still reuse a tree whose root is the new observation unchanged",
           [](Settings& x) -> auto& { return x.engine.reuse_unchanged; });
    t.flag("reuse_frozen", "tree reuse: an observation matched at the old root is searched from that root's frame, not the observed one",
           [](Settings& x) -> auto& { return x.engine.reuse_frozen; });
    t.flag("simultaneous", "the opponent's decisions at the root's frame are searched with statistics shared across our choices there (decoupled UCT), not as answers to them",
           [](Settings& x) -> auto& { return x.engine.simultaneous_opponent; });
    t.flag("passive", "scripts: the opponent's decisions at the root's frame follow its policy (as blind=1) until the planner has seen it move a squad in this game (off with simultaneous=1)",
           [](Settings& x) -> auto& { return x.blind_while_passive; });
    t.flag("blind", "the opponent's decisions at the root's frame follow the playout policy (its own script), not its best answer to ours",
           [](Settings& x) -> auto& { return x.engine.blind_opponent; });
    add_portfolio_keys(t, [](Settings& x) -> auto& { return x.actions; }, [](Settings& x) -> auto& { return x.portfolio; });
    t.number("line_visits", 1, 1000000, "scripts: visits a later squad's node needs for the squad to take the line's move (else it keeps its script)",
             [](Settings& x) -> auto& { return x.line_visits; });
    t.number("noise", 0, 0.5, "playouts: fights are uncertain, each fighting group's pool scaled by 1 + U(-a, a) per second of fighting (0: exact)",
             [](Settings& x) -> auto& { return x.portfolio.playout_noise; });
    t.flag("line_stability", "scripts: a later squad of the line, too, leaves its script only for a clearly better option",
           [](Settings& x) -> auto& { return x.line_stability; });
    t.flag("kept_line", "scripts: when the first squad keeps its script, the later squads follow the tree's line below it (else they keep theirs)",
           [](Settings& x) -> auto& { return x.kept_line; });
    t.flag("per_squad", "scripts: one search per squad with its share of the budget", [](Settings& x) -> auto& { return x.per_squad; });
    t.flag("ponder", "scripts: at calls where no squad of ours is free, search ahead so the next decision starts from a grown tree",
           [](Settings& x) -> auto& { return x.ponder; });
    t.choice<bool>("root", "scripts: the root's joint decision by a tree over the squads in turn, or NaiveMC's combinatorial bandit (one thread)",
                   {{"tree", false}, {"naive", true}}, [](Settings& x) -> auto& { return x.naive_root; });
    t.number("explore", 0, 1, "root=naive: probability that an iteration draws each squad from its own bandit (else the best joint action)",
             [](Settings& x) -> auto& { return x.naive.explore; });
    t.number("eps_local", 0, 1, "root=naive: a squad's bandit draws uniformly with this probability (else its best mean)",
             [](Settings& x) -> auto& { return x.naive.epsilon_local; });
    return t;
  }();
  return s;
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

// ---- squad scripts --------------------------------------------------------------------------

class PortfolioMctscdStrategy final : public Strategy {
 public:
  PortfolioMctscdStrategy(const StrategyContext& c, const search::MctscdParams& p, const Settings& st)
      : game_(c.game.model(), c.eval, st.portfolio), engine_(game_, p), stability_(st.portfolio.stability),
        stability_margin_(st.portfolio.stability_margin),
        infer_(st.portfolio.infer_opponent), per_squad_(st.per_squad), min_line_visits_(static_cast<std::uint64_t>(st.line_visits)),
        line_stability_(st.line_stability), kept_line_(st.kept_line), ponder_(st.ponder && p.reuse_tree && !st.per_squad),
        blind_(p.blind_opponent), blind_while_passive_(st.blind_while_passive) {}
  void observed(const OpponentHistory& history) noexcept override {
    if (blind_while_passive_) engine_.set_blind_opponent(blind_ || !history.seen_moving);
  }
  search::SearchStats ponder(const model::GameState& root, const SearchBudget& budget, Executor& executor) noexcept override {
    if (!ponder_) return {};
    model::GameState start = root;
    if (infer_) game_.infer_scripts(start, Player::kMin);
    game_.default_scripts(start, Player::kMax);
    // The root is the next decision point (the enemy's, or ours when a squad arrives); the
    // tree stays for the next call to reuse.
    return engine_.search(start, budget, executor).stats;
  }
  void decide(const model::GameState& root, const SearchBudget& budget, Executor& executor, Decision& out) noexcept override {
    model::GameState start = root;
    if (infer_) game_.infer_scripts(start, Player::kMin);
    game_.default_scripts(start, Player::kMax);
    if (per_squad_) {
      decide_per_squad(start, budget, executor, out);
      return;
    }
    auto r = engine_.search(start, budget, executor);
    keep_previous(start, r);
    // The searched line decides the squads it covers; the rest keep their script (or hold).
    replay_line(game_, start, choices_, r.line, r.line_length, out);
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
      total.horizon_frames = std::max(total.horizon_frames, r.stats.horizon_frames);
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
    explain_options(game_, r.root_moves, r.has_move, r.line_length > 0 ? &r.line[0] : nullptr,
                    [&](std::uint64_t hash, std::uint64_t& visits, double& mean) {
                      for (int k = 0; k < r.n_children; ++k)
                        if (r.children[k].move_hash == hash) visits = r.children[k].visits, mean = r.children[k].mean;
                    }, out);
  }

  // Plan stability: the first squad keeps the script it follows (the previous plan's, set by
  // the planner; its default plan when it has none) unless the search's choice beats it by `stability`
  // standard errors of the difference of their means. When it keeps it, the later squads keep
  // theirs too, or, with kept_line_, take the tree's line below the kept move. Later squads take
  // the line's move only when its node has at least min_line_visits_ visits and, with
  // line_stability, when it beats their own script's sibling in the same way (else they, and
  // the squads after, keep their scripts).
  void keep_previous(const model::GameState& root, search::MctscdResult<PortfolioGame>& r) noexcept {
    keep_first(root, r);
    for (int i = 1; i < r.line_length; ++i) {
      const auto& mine = r.line_move_stat[i];
      const auto& dflt = r.line_default_stat[i];
      const bool unclear = line_stability_ && stability_ > 0 && dflt.visits > 0 && !dflt.same &&
                           !clearly_better(mine.mean, mine.stddev, mine.visits, dflt.mean, dflt.stddev, dflt.visits, stability_, stability_margin_);
      if (r.line_visits[i] < min_line_visits_ || unclear) {
        r.line_length = i;
        break;
      }
    }
  }

  // The first squad's part of plan stability (see keep_previous).
  void keep_first(const model::GameState& root, search::MctscdResult<PortfolioGame>& r) noexcept {
    if (r.line_length == 0 || stability_ <= 0) return;
    const model::SquadChoices& ch = r.root_moves;
    if (ch.squad.n == 0) return;
    int cur = PortfolioGame::option_of(ch, static_cast<model::Script>(root.group(ch.squad.members[0]).script));
    if (cur < 0) cur = 0;  // no option stands for its script: hold
    if (find_option(ch, r.line[0]) == cur) return;
    model::ScriptMove keep;
    game_.decode(ch, static_cast<std::uint64_t>(cur), keep);
    const search::MctscdResult<PortfolioGame>::Child *best = nullptr, *current = nullptr;
    for (int k = 0; k < r.n_children; ++k) {
      if (r.children[k].move_hash == r.line[0].hash()) best = &r.children[k];
      if (r.children[k].move_hash == keep.hash()) current = &r.children[k];
    }
    const bool switch_ok = best != nullptr && current != nullptr && current->visits > 0 &&
                           clearly_better(best->mean, best->stddev, best->visits, current->mean, current->stddev, current->visits,
                                          stability_, stability_margin_);
    if (switch_ok) return;
    // The plan's value is the kept move's, not that of the move the search would have made.
    if (current != nullptr && current->visits > 0) {
      r.value = current->mean;
      r.move_visits = current->visits;
    }
    if (kept_line_ && engine_.line_from(keep, r)) return;
    r.line[0] = keep;
    r.line_length = 1;
  }

  PortfolioGame game_;
  model::SquadChoices choices_;  // the root's squads, one at a time (4 KB: a member, not a local)
  search::Mctscd<PortfolioGame> engine_;
  double stability_;
  double stability_margin_;
  bool infer_;
  bool per_squad_;
  std::uint64_t min_line_visits_;
  bool line_stability_;
  bool kept_line_;
  bool ponder_;
  bool blind_;  // blind_opponent as configured
  bool blind_while_passive_;
};

// The root's joint decision by NaiveMC: every squad at the root frame at once. Plan stability
// as for the tree: the incumbent (every squad keeps its script, its default plan when it has none) stays
// unless the chosen joint action's mean beats it by `stability` standard errors.
class PortfolioNaiveStrategy final : public Strategy {
 public:
  PortfolioNaiveStrategy(const StrategyContext& c, const search::NaiveMcParams& p, const model::PortfolioParams& portfolio)
      : game_(c.game.model(), c.eval, portfolio),
        engine_(game_, p),
        stability_(portfolio.stability),
        stability_margin_(portfolio.stability_margin),
        infer_(portfolio.infer_opponent) {}
  void decide(const model::GameState& root, const SearchBudget& budget, Executor&, Decision& out) noexcept override {
    model::GameState start = root;
    if (infer_) game_.infer_scripts(start, Player::kMin);
    game_.default_scripts(start, Player::kMax);
    auto r = engine_.search(start, budget);
    const model::ScriptMove* line = r.line;
    int length = r.line_length;
    if (stability_ > 0 && r.incumbent_length > 0 && !std::equal(r.line, r.line + r.line_length, r.incumbent, r.incumbent + r.incumbent_length) &&
        !clearly_better(r.value, r.stddev, r.visits, r.incumbent_mean, r.incumbent_stddev, r.incumbent_visits, stability_, stability_margin_))
      line = r.incumbent, length = r.incumbent_length;
    replay_line(game_, start, choices_, line, length, out);
    out.value = r.value;
    explain_options(game_, r.root_moves, r.has_move, length > 0 ? &line[0] : nullptr,
                    [&](std::uint64_t hash, std::uint64_t& visits, double& mean) {
                      for (int k = 0; k < r.n_first_arms; ++k)
                        if (r.first_arms[k].move_hash == hash) visits = r.first_arms[k].visits, mean = r.first_arms[k].mean;
                    }, out);
    out.stats = std::move(r.stats);
  }
  bool anytime() const noexcept override { return true; }

 private:
  PortfolioGame game_;
  model::SquadChoices choices_;
  search::NaiveMc<PortfolioGame> engine_;
  double stability_;
  double stability_margin_;
  bool infer_;
};

std::unique_ptr<Strategy> make(const StrategyContext& c) {
  Settings st;
  schema().apply(c.spec, st);
  search::MctscdParams p = st.engine;
  p.threads = c.config.threads;
  p.seed = c.config.seed;
  const bool scripts = st.actions == ActionSpace::kScripts;
  if (st.blind_while_passive && p.simultaneous_opponent) {
    // The two model the same decisions. Asked for both: a named error; passive only by default:
    // simultaneous=1 replaces it.
    for (const SpecSetting& v : c.spec.settings)
      if (v.key == "passive")
        throw InvalidArgument("mctscd: key 'passive' excludes 'simultaneous' (two models of the opponent's decisions at the root's frame)");
    st.blind_while_passive = false;
  }
  p.tree_policy = st.tree_policy.value_or(scripts ? search::TreePolicy::kUcb1 : p.tree_policy);
  p.horizon_frames = st.horizon.value_or(scripts ? Frame{720} : p.horizon_frames);
  p.minimax_weight = st.minimax.value_or(scripts ? 0.5 : p.minimax_weight);
  p.minimax_min_only = st.minimax_min_only.value_or(scripts ? true : p.minimax_min_only);
  p.reuse_max_age = st.reuse_age.value_or(scripts && !st.ponder ? Frame{12} : p.reuse_max_age);
  if (scripts && st.naive_root) {
    search::NaiveMcParams np = st.naive;
    np.horizon_frames = p.horizon_frames;
    np.discount_per_10_frames = p.discount_per_10_frames;
    np.seed = p.seed;
    return std::make_unique<PortfolioNaiveStrategy>(c, np, st.portfolio);
  }
  if (scripts) return std::make_unique<PortfolioMctscdStrategy>(c, p, st);
  return std::make_unique<MctscdStrategy>(c.game, p);
}

}  // namespace

const Algorithm& mctscd_algorithm() {
  static const Algorithm a{{"mctscd", "Monte-Carlo tree search considering durations (anytime, root/tree parallel)", schema().infos()}, make};
  return a;
}

}  // namespace staralgo::planner
