// NaiveMC: a flat combinatorial bandit over the root player's joint decision — the sequence of
// decisions it takes at the root frame (one per squad over squad scripts) — valued by playouts of
// the game's policy. Each iteration either explores, drawing each decision from its own bandit
// (per-decision statistics: a squad's option is judged by every joint action it was part of), or
// exploits, replaying the joint action with the best mean so far; the result is the joint action
// tried most. So a squad's choice is learnt from every playout, not only from the playouts that
// reached its node, and joint actions that work together (attack together, stay together) are
// found without a tree over every order of decisions.
//
// Reference: S. Ontañón, "The Combinatorial Multi-Armed Bandit Problem and its Application to
// Real-Time Strategy Games", AIIDE 2013 (NaiveMC, and NaiveMCTS as its tree version); the
// per-decision and joint statistics are the "local" and "global" bandits of that paper. Our
// departures: decisions are the game's own sequence at the root frame (a squad's options may
// depend on the squads before it), the first iteration plays the incumbent (every decision's
// most probable move: the squads' current scripts), and the incumbent's statistics are returned
// beside the best's, so a caller can keep its plan unless the new one is clearly better.
//
// One thread; no allocation, locks or exceptions in search() (the tables are sized at
// construction). The game must be a DurativeGame (game.h) whose decisions have few choices: the
// first kMaxArms choices of a decision have statistics, the rest are drawn uniformly.
#pragma once

#include <cstdint>
#include <memory>

#include "staralgo/core/budget.h"
#include "staralgo/core/types.h"
#include "staralgo/search/search_stats.h"

namespace staralgo::search {

struct NaiveMcParams {
  /// Probability that an iteration explores (draws every decision from its own bandit) rather
  /// than replays the best joint action so far (the paper's epsilon_0).
  double explore = 0.75;
  /// A decision's bandit draws uniformly with this probability, else takes its best mean
  /// (choices never tried first) (the paper's epsilon_l).
  double epsilon_local = 0.33;
  Frame horizon_frames = 720;        ///< playouts stop this far past the root
  double discount_per_10_frames = 0.999;
  int max_joint = 4096;              ///< distinct joint actions with statistics (more are not recorded)
  std::uint64_t seed = 1;
  /// Throws InvalidArgument naming the bad field.
  void validate() const;
};

template <class G>
struct NaiveMcResult {
  static constexpr int kMaxLine = 32;
  static constexpr int kMaxArms = 16;
  /// The chosen joint action: one move per decision of the root player at the root frame.
  typename G::Move line[kMaxLine]{};
  int line_length = 0;
  typename G::Moves root_moves{};  ///< the first decision's choices
  bool has_move = false;
  double value = 0;          ///< the chosen joint action's mean (kMax's view)
  std::uint64_t visits = 0;  ///< its playouts
  double stddev = 1;         ///< of its values (1 with fewer than two)
  /// The incumbent joint action (every decision's most probable move), tried first.
  typename G::Move incumbent[kMaxLine]{};
  int incumbent_length = 0;
  double incumbent_mean = 0;
  std::uint64_t incumbent_visits = 0;
  double incumbent_stddev = 1;
  /// The first decision's bandit: each tried choice's hash, playouts and mean.
  struct Arm {
    std::uint64_t move_hash = 0;
    std::uint64_t visits = 0;
    double mean = 0;
  };
  Arm first_arms[kMaxArms];
  int n_first_arms = 0;
  int joint_actions = 0;  ///< distinct joint actions tried
  SearchStats stats;
};

template <class G>
class NaiveMc {
 public:
  /// The game must outlive the engine. Throws InvalidArgument on bad parameters.
  NaiveMc(const G& game, NaiveMcParams params);
  ~NaiveMc();
  NaiveMc(const NaiveMc&) = delete;
  NaiveMc& operator=(const NaiveMc&) = delete;

  const NaiveMcParams& params() const noexcept { return params_; }
  /// Searches the root player's joint decision at `root` within `budget` (deadline and/or
  /// iteration cap). Never throws.
  NaiveMcResult<G> search(const typename G::State& root, const SearchBudget& budget) noexcept;

 private:
  struct Impl;
  const G* game_;
  NaiveMcParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace staralgo::search
