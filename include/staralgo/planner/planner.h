// Planner: the bot-facing API. Give it the map's region graph once; each time, a Snapshot and a
// budget; get one order per squad.
//
// Squads and groups: the abstract game wants groups of one unit type in one region, so the
// planner splits each squad's units by (type, region) — units of several squads with the same
// type and region share one group — and each squad follows the group that holds the most of its
// units (the first such group on ties). Hold is returned for squads whose group has no choice,
// for every squad when the game is already decided (no enemies known), and — with region
// kNoRegion — for a squad that has no units.
//
// Algorithms by spec (PlannerConfig::algorithm, planner/algorithm_spec.h): mctscd, negamax,
// negamax-classic, and the baselines random, hold, attack-nearest, simulate-retreat.
//
// Threading: one Planner per bot; calls come from one thread at a time (the bot's). plan()
// blocks for at most the budget plus a small overrun; begin()/poll()/update()/collect() run the
// search on a background thread while the bot's frame returns. Exceptions never escape a worker:
// they are kept and rethrown by the next call. Nothing here throws from the search hot path; the
// API boundary throws staralgo::InvalidArgument for bad snapshots or configurations.
//
// Memory across calls: a Planner remembers the scripts its last plan gave (plan stability) and
// whether it has seen the enemy move a squad in this game (the `passive` opponent model of
// MCTSCD and Negamax).
// Use one Planner per game (a snapshot at an earlier frame than the last starts the enemy's
// history again; the remembered scripts are matched by squad and place as always).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "staralgo/core/budget.h"
#include "staralgo/model/evaluation.h"
#include "staralgo/model/forward_model.h"
#include "staralgo/model/region_graph.h"
#include "staralgo/model/unit_catalog.h"
#include "staralgo/planner/algorithm_spec.h"
#include "staralgo/planner/plan.h"
#include "staralgo/planner/snapshot.h"
#include "staralgo/sched/executors.h"

namespace staralgo::planner {

struct PlannerConfig {
  /// The algorithm and its parameters, "name[:key=value,...]" (planner/algorithm_spec.h), e.g.
  /// "mctscd", "mctscd:c=0.7,parallel=tree", "negamax:depth=8,actions=orders". `staralgo
  /// algorithms` (or algorithms_help()) lists every algorithm with its keys and defaults.
  std::string algorithm = "mctscd";
  model::ModelParams model;          ///< the planner's forward model (spec keys combat, retreat, convoy override)
  /// How searches value a state: the material balance, army concentration at the weight
  /// `concentration` and threatened bases at the weight `threat` (spec keys of the same names;
  /// both 0 by default, docs/algorithms.md says why).
  model::EvaluationParams evaluation;
  int threads = 1;                   ///< search workers, 1..16 (spec key threads overrides)
  sched::Backend backend = sched::Backend::kAuto;
  std::uint64_t seed = 1;            ///< for every randomised algorithm (spec key seed overrides)
  /// Async mode: length of one background search slice (a plan is published after each).
  double async_slice_ms = 5.0;
  /// Throws InvalidArgument naming the bad field, or the bad part of the spec.
  void validate() const;
};

class Planner {
 public:
  /// Throws InvalidArgument for a bad configuration or an empty graph.
  explicit Planner(model::RegionGraph graph, PlannerConfig config = {},
                   const model::UnitCatalog& catalog = model::UnitCatalog::standard());
  ~Planner();
  Planner(const Planner&) = delete;  // owns threads and search trees
  Planner& operator=(const Planner&) = delete;

  /// Plans synchronously. Blocks up to the budget (plus a small overrun). Allocates for the
  /// result and while the search warms up. Throws InvalidArgument for a bad snapshot. A snapshot
  /// with no squads gives an empty plan; one with no enemies gives hold orders. When every
  /// squad is under way there is nothing to decide: the plan keeps their orders and the call
  /// returns at once — unless MCTSCD's `ponder=1` spends the budget searching ahead for the
  /// next decision. The budget is kept even when the host starves the search: a deadline that
  /// passes before the first iteration ends gives the algorithm's default plan (over scripts:
  /// every squad keeps its script, hold when it has none) with `stats.iterations` 0, not a late
  /// one.
  Plan plan(const Snapshot& snapshot, const SearchBudget& budget);

  /// Gets ready for a game observed as `snapshot` (call it once before the first timed call:
  /// onStart, or the first frame with an army): builds the forward model for its upgrades and
  /// production and warms the search — its arenas, the fight memo — with a 64-iteration search
  /// that it then forgets (1–5 ms on the bundled scenarios, docs/benchmarks.md). The next
  /// plan() spends its budget searching instead. Leaves no tree, no remembered scripts and no
  /// record of the enemy: a capped plan() after it gives the same plan as without it. Throws like plan(). Not while
  /// async runs.
  void prepare(const Snapshot& snapshot);

  /// Starts searching `snapshot` in the background; returns at once. Thread: the bot's.
  void begin(const Snapshot& snapshot);
  /// The best plan so far, or nullopt before the first search slice ends. Never blocks for
  /// longer than a mutex hand-off; allocates the copy it returns.
  std::optional<Plan> poll();
  /// A new observation: the background search moves to it (reusing its tree where it matches).
  void update(const Snapshot& snapshot);
  /// Stops the background search and returns its best plan; blocks until the worker has
  /// stopped (one search slice at most). Rethrows an exception the worker caught.
  Plan collect();

  /// The abstract state a search would start from for `snapshot` (normalised, kMax = the bot),
  /// for tools, benches and research. Throws like plan(). Not while async runs.
  model::GameState observe(const Snapshot& snapshot);

  /// Maps pixel positions to regions (e.g. BWEM's area at a tile, or MapAnalysis::region_at).
  /// Without one, a position goes to the region with the nearest centre. Not while async runs.
  void set_region_locator(std::function<RegionId(Position)> locate);

  const model::RegionGraph& graph() const noexcept;
  const PlannerConfig& config() const noexcept;
  /// The registered algorithm names, and a one-line description of each (the whole schema:
  /// algorithm_catalog()).
  static std::vector<std::string> algorithms();
  static std::string describe(const std::string& algorithm);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Test hooks (not for bots).
namespace testing {
/// The next background search slice of whichever Planner runs one first fails inside its
/// worker thread, as an unexpected error would: tests check that it surfaces on the bot's next
/// call and leaves the Planner usable.
void fail_next_worker_slice() noexcept;
}  // namespace testing

}  // namespace staralgo::planner
