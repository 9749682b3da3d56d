// MCTSCD: Monte-Carlo Tree Search Considering Durations.
//
// Reference: A. Uriarte and S. Ontanon, "Game-Tree Search over High-Level Game States in RTS
// Games", AIIDE 2014; the informed policies of "Improving MCTS Policies in StarCraft via
// Probabilistic Models Learned from Replay Data", AIIDE 2016. The original library's policies and
// defects, and what we do instead: docs/algorithms.md, "MCTSCD".
//
// One iteration: from the root, select a child by the tree policy until a node with no visits,
// a terminal node or max_depth; expand one child there (its state = parent state + the joint
// action, time advanced to the next decision, single-option decisions applied at once); play out
// with the default policy to `horizon_frames` past the root; back the value up, discounted by
// time_discount^(elapsed/10), as seen by kMax. A node whose mover is kMin selects on -mean.
// Durations: the mover of a node is whoever the game says decides there (the same player may
// decide twice in a row); simultaneous decisions come sequentialised with the first mover
// alternating along a path and kMax first at the root.
//
// Tree policies: UCB1 (mean + c sqrt(ln N / n)) with progressive widening (a new child while
// children < pw_c * N^pw_alpha) whose new children are drawn from the prior; epsilon-greedy
// (uniform exploration) and informed epsilon-greedy (exploration and first child from the prior),
// the original's default. Final choice: most visits (ties: better mean), or best mean.
//
// Departures from the original: the root is always a kMax decision with all end frames >= now;
// the budget is wall-clock and/or iterations; values never NaN; no duplicate children; exact
// UCB1; trees reused across frames; root- and tree-parallel workers; arena storage.
//
// Minimax backups (MctscdParams::minimax_weight): Lanctot, Winands, Pepels and Sturtevant,
// "Monte Carlo Tree Search with Heuristic Evaluations using Implicit Minimax Backups" (CIG 2014),
// with the nodes' own playout means in place of a static heuristic at the frontier.
//
// Parallel modes: root — one tree per worker (seeds root_seed + worker), merged at the root by
// summing visits and values of equal moves; tree — one shared tree, lock-free (see node.h for the
// memory-ordering contract). Iteration-capped runs are deterministic for 1 worker and for root
// mode (each worker runs its share of the cap); tree mode is not.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "staralgo/core/budget.h"
#include "staralgo/core/executor.h"
#include "staralgo/core/types.h"
#include "staralgo/search/search_stats.h"

namespace staralgo::search {

enum class TreePolicy : std::uint8_t { kUcb1, kEpsilonGreedy, kInformedEpsilonGreedy };
enum class FinalChoice : std::uint8_t { kMostVisited, kBestMean };
enum class ParallelMode : std::uint8_t { kRoot, kTree };

struct MctscdParams {
  TreePolicy tree_policy = TreePolicy::kInformedEpsilonGreedy;
  double exploration_c = 0.5;        ///< UCB1 constant (values are in [-1, 1])
  /// UCB1 constant at the root only (negative: exploration_c). The root's choice is the one the
  /// caller acts on, so there the search should identify the best move (simple regret) rather
  /// than keep playing it (cumulative regret), which wants more exploration (Tolpin & Shimony,
  /// "MCTS based on simple regret", AAAI 2012); plan stability's test between the chosen and the
  /// current move reads the siblings' visits too.
  double root_exploration_c = -1.0;
  /// Exploration that widens with a node's visits (0: off, the constant above everywhere). A
  /// node with N visits explores with c * (1 + exploration_growth * ln(N / exploration_base))
  /// once N exceeds exploration_base, as AlphaZero's c(s) grows with log N (Silver et al.,
  /// Science 2018). A short search, whose nodes stay below the base, plays as with the plain
  /// constant; a longer one spends its extra visits at its busiest nodes on their
  /// less-visited siblings, which a fixed constant starves as the log term flattens.
  double exploration_growth = 0.0;
  double exploration_base = 1000.0;
  double epsilon = 0.2;              ///< exploration probability of the epsilon-greedy policies
  double pw_c = 2.0;                 ///< progressive widening: children allowed = pw_c * N^pw_alpha
  double pw_alpha = 0.5;
  Frame horizon_frames = 2880;       ///< playouts stop this far past the root (2 min)
  int max_depth = 10;                ///< tree depth cut (0 = none)
  bool informed_playouts = true;     ///< playouts sample the prior (false: uniform)
  double discount_per_10_frames = 0.999;
  FinalChoice final_choice = FinalChoice::kMostVisited;
  int threads = 1;                   ///< workers (capped by the executor's concurrency)
  ParallelMode parallel = ParallelMode::kRoot;
  int virtual_loss = 1;              ///< tree mode: losses added per in-flight visit
  std::uint64_t seed = 1;
  std::size_t memory_cap_bytes = std::size_t{256} << 20;  ///< all arenas together
  bool reuse_tree = true;            ///< keep the subtree matching the next observed root
  /// Tree reuse keeps nodes whose states were searched from an earlier root (their frames stay
  /// as they were). A tree first built at frame f is reused only while the new root's frame is
  /// at most f + this (0: no bound). Without a bound, a position that does not change (armies
  /// holding) keeps matching the same tree call after call, its children fall ever further
  /// behind, and their playouts run ever longer to the new root's horizon: 11 -> 40 µs an
  /// iteration over 40 calls on fightingspirit-mid (bench/call_loop.py).
  Frame reuse_max_age = 0;
  /// Past reuse_max_age, a tree is still reused when its old root itself matches the new
  /// observation (nothing changed that the state key sees: same units in the same regions,
  /// same orders under way); its subtree is not searched for a match.
  bool reuse_unchanged = false;
  /// A tree reused at its old root (the observation unchanged) is searched from that root's
  /// stored state and frame instead of taking the observed one, so its descendants' frames and
  /// the horizon stay on one time base (the observation's later frame is not seen).
  bool reuse_frozen = false;
  /// The opponent's decisions at the root's frame (which a turn-taking tree puts after ours,
  /// as if it saw them) follow the game's policy instead of the tree policy: the opponent is
  /// not given our simultaneous choice to answer. Later decisions are searched as usual.
  bool blind_opponent = false;
  /// The opponent's decisions at the root's frame are searched as simultaneous with ours
  /// (decoupled UCT): UCB1 over statistics of each of its choices shared by every line of our
  /// choices there, and backed up as means, not minima, since it cannot see what it would
  /// punish. Later decisions are searched as usual. Excludes blind_opponent.
  bool simultaneous_opponent = false;
  /// Minimax backups (0: off): a node also keeps the minimax of its children's backed-up values
  /// (max where kMax decides, min where kMin does; its mean while no child has minimax_visits),
  /// and the tree policy, the final choice and the root means read
  /// (1 - w) * mean + w * minimax. A mean averages the opponent's bad replies with its good ones;
  /// the minimax does not.
  double minimax_weight = 0.0;
  int minimax_visits = 4;            ///< visits a child needs before its minimax counts
  /// Minimax backups at kMin's nodes only: kMax's nodes back up the visit-weighted mean of
  /// their children's values (pessimistic about the opponent's answer, not optimistic about
  /// our own noisy best).
  bool minimax_min_only = false;
  /// Common random numbers: a playout from a node draws from a stream fixed by the node's depth
  /// and how often it was visited before, so the k-th playouts of siblings share their random
  /// numbers and their difference shows the move, less the dice (false: one stream per worker).
  bool common_random = false;
  /// Quiet extension: a playout whose value at the horizon is still within `quiet_epsilon` of
  /// the root's (nothing was won or lost: the armies have not met) goes on for this many more
  /// frames, as often as it stays quiet, up to `quiet_max_frames` past the root (0: off). A
  /// decision whose consequences all lie past the horizon is then valued by them, not by a
  /// flat value that leaves the choice to noise.
  Frame quiet_extension_frames = 0;
  /// Leaf-relative playouts (0: off): a playout runs this many frames past the frame of the
  /// leaf it starts from, instead of to the horizon; the tree itself still ends at the horizon.
  /// Every line is then valued the same time after its last searched decision (as Negamax
  /// values its leaves), not the later decisions of a line by ever shorter playouts.
  Frame leaf_playout_frames = 0;
  Frame quiet_max_frames = 2880;
  double quiet_epsilon = 0.002;
  /// Horizon deepening (0: off): after this many iterations of a tree, if the means of the
  /// root's children still lie within `quiet_epsilon` of each other (no option is yet worth
  /// more than another: no playout reached anything that tells them apart), the tree is
  /// discarded and the search goes on with twice the horizon, up to `deepen_max_frames`; the
  /// test repeats after as many iterations of each new tree. A longer search spends its extra
  /// iterations looking further where the shorter look saw nothing; where options differ the
  /// horizon stays. Each tree keeps one horizon, so siblings are always compared over the same
  /// span (a per-playout extension mixes spans). Single worker and root-parallel workers (each
  /// deepens its own tree); a shared tree (tree-parallel) keeps its horizon.
  std::uint64_t deepen_after = 0;
  Frame deepen_max_frames = 2880;
  /// Throws InvalidArgument naming the bad field.
  void validate() const;
};

template <class G>
struct MctscdResult {
  /// Longest principal line kept: the root mover's further decisions at the root frame.
  static constexpr int kMaxLine = 32;
  typename G::Move move{};       ///< the root decision (valid when has_move)
  /// The most visited moves below the chosen child while the root's mover still decides at the
  /// root's frame (a game that splits one player's decision into several moves, e.g. one per
  /// squad, gets the rest of the decision here); line[0] == move when line_length > 0.
  typename G::Move line[kMaxLine]{};
  std::uint64_t line_visits[kMaxLine]{};  ///< visits of each line move's node
  int line_length = 0;
  /// Beside each line move i >= 1, the statistics of the line move and of its sibling the
  /// game's most_probable() names at that node (the squad's own script, for a game of scripts),
  /// so a caller can keep that default unless the line's move is clearly better.
  struct LineStat {
    std::uint64_t visits = 0;  ///< 0: not a child (the default was never expanded)
    double mean = 0;           ///< kMax's view, blended as the children's means are
    double stddev = 1;
    bool same = false;         ///< the default is the line's move itself
  };
  LineStat line_move_stat[kMaxLine]{};
  LineStat line_default_stat[kMaxLine]{};
  /// The root's children merged over the trees (first kMaxChildren), for callers that weigh
  /// the choice themselves (e.g. keep the previous plan unless another is clearly better).
  static constexpr int kMaxChildren = 32;
  struct Child {
    std::uint64_t move_hash = 0;
    std::uint64_t visits = 0;
    double mean = 0;    ///< kMax's view (blended with the minimax when minimax_weight > 0)
    double stddev = 1;  ///< of the backed-up values (1 with fewer than two visits)
  };
  Child children[kMaxChildren];
  int n_children = 0;
  typename G::Moves root_moves{}; ///< the root's choices, to read `move`
  bool has_move = false;
  double value = 0;              ///< mean value of the chosen child (kMax's view)
  std::uint64_t move_visits = 0;
  SearchStats stats;
};

/// The search engine for one game type. Owns its trees (for reuse) and arenas; not thread-safe
/// itself (one search at a time), uses up to params.threads workers of the executor.
template <class G>
class Mctscd {
 public:
  Mctscd(const G& game, MctscdParams params);
  ~Mctscd();
  Mctscd(const Mctscd&) = delete;
  Mctscd& operator=(const Mctscd&) = delete;

  /// Searches from `root` (a kMax decision; call the game's normalisation first) within
  /// `budget` and returns the best root move found so far. Never throws; allocates only while
  /// arenas warm up.
  MctscdResult<G> search(const typename G::State& root, const SearchBudget& budget, Executor& executor) noexcept;
  /// Replaces `result`'s principal line (from the last search()) by the line that starts with
  /// the root move `first` instead of the chosen one: `first`, then the most visited moves below
  /// it while the root's mover decides again at the root frame, with their statistics as
  /// search() gives them. For a caller that keeps another root move than the search's choice
  /// (plan stability) and still wants the tree's answer for the decisions after it. False, and
  /// `result` unchanged, when no tree has `first` as a visited root child. Valid until the
  /// next search() or clear().
  bool line_from(const typename G::Move& first, MctscdResult<G>& result) noexcept;
  /// Drops every tree (the next search starts fresh).
  void clear() noexcept;
  const MctscdParams& params() const noexcept { return params_; }
  /// blind_opponent for the searches from the next one on, for a caller whose model of the
  /// opponent follows what it has observed (the planner's passive-opponent rule). No effect
  /// with simultaneous_opponent, which excludes it.
  void set_blind_opponent(bool on) noexcept {
    if (!params_.simultaneous_opponent) params_.blind_opponent = on;
  }

 private:
  struct Impl;
  const G* game_;
  MctscdParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace staralgo::search
