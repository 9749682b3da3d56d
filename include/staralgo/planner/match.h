// Match: whole games on the abstract model between two planner configurations, so planners live
// with the consequences of their plans — reproducibly.
//
// The world is a GameState advanced by its own ForwardModel (its combat model may differ from
// the planners'), with optional seeded noise on fight outcomes and travel times. Every
// `decision_interval` frames each side gets a fog-free Snapshot through the public Planner API
// (every own mobile group is a squad; the squad id is the group's index), plans within the
// budget, and its orders are applied to the groups that may take new orders: ready groups and
// idle ones (holding is interruptible; moves and attacks run until they complete). Groups that
// become ready between decisions hold until the next one. Production adds units at frames
// start + k * every while the side still has a building. A game ends when a side has no units
// and no buildings, when neither side has mobile units, or at the scenario's frame limit —
// then decided by the destroy-score balance (|balance| < draw_margin is a draw).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "staralgo/planner/match_stats.h"
#include "staralgo/planner/planner.h"
#include "staralgo/planner/scenario.h"

namespace staralgo::planner {

struct MatchConfig {
  Frame decision_interval = 24;     ///< frames between planner calls (24 = 1 s)
  double budget_ms = 5;             ///< wall-clock budget per call (0: none)
  double budget_b_ms = -1;          ///< player B's budget when different (< 0: budget_ms)
  std::uint64_t iterations = 0;     ///< iteration / node cap per call (0: none); with budget_ms 0: deterministic
  long long iterations_b = -1;      ///< player B's cap when different (< 0: iterations)
  model::ModelParams world;         ///< the world's rules (combat model...)
  double combat_noise = 0;          ///< each fighting group's pool is scaled by 1 + U(-x, x) per decision
  double travel_noise = 0;          ///< each move's duration is scaled by 1 + U(-x, x)
  double draw_margin = 0.05;        ///< |destroy-score balance| below this at the limit is a draw
  std::uint64_t seed = 1;
  bool trace = false;               ///< record every decision in GameRecord::trace
  /// Record GameRecord::timeline and final_groups (about 10 KB a game: for pictures, not for
  /// long tournaments).
  bool timeline = false;
  /// Snapshots carry the orders under way (own: what was ordered; enemy: fog-free movement) so
  /// planners see committed squads as committed; false: every squad looks idle (the old world).
  bool observe_orders = true;
  /// Snapshots carry both sides' production schedules (fog-free), so the searches play the
  /// reinforcements into their futures.
  bool observe_production = true;
  /// Production stops adding units to a side that already has this many (Brood War's supply
  /// cap allows at most 400 units a side); GameRecord::production_capped says it happened.
  int max_units_per_side = 1000;
  /// The sequential test the summary reports (match_stats.h); it never stops a match early.
  SprtParams sprt;
  void validate() const;            ///< throws InvalidArgument naming the bad field
};

/// One point of a game's timeline, taken at every decision.
struct TimelinePoint {
  Frame frame = 0;
  std::array<float, 2> value{};  ///< destroy-score worth of what player A [0] and B [1] have alive
  bool fighting = false;         ///< some region is in contact
};
/// A group of the world when the game ended.
struct FinalGroup {
  int player = 0;  ///< 0 = player A, 1 = player B
  UnitTypeId type = 0;
  int count = 0;
  RegionId region = 0;
  bool building = false;
};
/// Planner-call latency histogram bins: bin k counts calls of at most kLatencyEdgesMs[k] ms (and
/// more than the previous edge); the last bin counts the rest.
inline constexpr std::array<double, 10> kLatencyEdgesMs = {0.5, 1, 2, 4, 5, 6, 8, 12, 16, 32};
inline constexpr int kLatencyBins = static_cast<int>(kLatencyEdgesMs.size()) + 1;

/// One player's planner-call latencies in a game (every call after the first), in ms.
struct LatencySummary {
  int calls = 0;
  double p50 = 0, p99 = 0, p999 = 0, max = 0;
  int over_twice_budget = 0;  ///< calls longer than twice the budget (0 without a budget)
};

struct GameRecord {
  int winner = -1;                  ///< 0 = player A, 1 = player B, -1 = draw
  int a_side = 0;                   ///< the scenario side A played
  std::string scenario;
  int scenario_index = 0;           ///< play_match: the scenario's index in MatchPlan::scenarios
  std::uint64_t seed = 0;
  Frame frames = 0;                 ///< frames played
  double balance_a = 0;             ///< destroy-score balance at the end, A's view, [-1, 1]
  bool by_limit = false;            ///< decided at the frame limit
  bool production_capped = false;   ///< some production was skipped (MatchConfig::max_units_per_side)
  int decisions = 0;                ///< planner calls per side
  std::uint64_t a_iterations = 0, b_iterations = 0;
  std::int64_t a_max_us = 0, b_max_us = 0;      ///< slowest planner call of each side after the first
  std::int64_t a_first_us = 0, b_first_us = 0;  ///< the first call (after Planner::prepare at the game's start)
  /// Latency of every planner call after the first, per player (A [0], B [1]), in bins.
  std::array<std::array<int, kLatencyBins>, 2> latency{};
  std::array<LatencySummary, 2> latency_summary{};  ///< the same calls' percentiles, A [0], B [1]
  std::vector<TimelinePoint> timeline;  ///< with MatchConfig::timeline: both sides' army value at every decision
  std::vector<FinalGroup> final_groups; ///< with MatchConfig::timeline: the world at the end
  /// With MatchConfig::trace: one line per decision and side — frame, side, the world's groups
  /// (type x count @ region, order) and the orders applied.
  std::vector<std::string> trace;
};

/// A's results in one scenario of a match (games cycle through the scenarios, so a scenario's
/// share cannot be read from the totals).
struct ScenarioScore {
  int games = 0, a_wins = 0, b_wins = 0, draws = 0;
  double score_a = 0;  ///< (wins + draws / 2) / games; 0 without games
};

struct MatchResult {
  int games = 0, a_wins = 0, b_wins = 0, draws = 0;
  double score_a = 0;               ///< (wins + draws / 2) / games
  double ci95_low = 0, ci95_high = 0;  ///< Wilson score interval of score_a
  double elo = 0;                   ///< Elo difference of A over B (clamped at +-800)
  double elo_low = 0, elo_high = 0; ///< the Elo of the Wilson interval's ends
  PairedScore paired;               ///< over the side-swapped pairs (game 2k, 2k + 1)
  SprtResult sprt;                  ///< MatchConfig::sprt's test over the pairs
  /// By GameRecord::scenario_index, up to the highest index played.
  std::vector<ScenarioScore> per_scenario;
  std::vector<GameRecord> records;
};

/// Plays one game: player A (config `a`) takes scenario side `a_side`. Deterministic for a
/// seed when both budgets are iteration caps (budget_ms = 0). Both sides' observations are
/// checked first as Planner::plan checks a snapshot: a bad scenario is an InvalidArgument
/// naming it and the problem, before any game is played.
GameRecord play_game(const Scenario& scenario, const model::RegionGraph& graph, const PlannerConfig& a,
                     const PlannerConfig& b, int a_side, const MatchConfig& config);

struct MatchPlan {
  std::vector<Scenario> scenarios;              ///< games cycle through them (pairs of swapped sides)
  std::vector<const model::RegionGraph*> graphs;  ///< the graph of each scenario
  int games = 10;
  int jobs = 1;                                 ///< games played at once
  /// Called after each game (from the calling thread), for progress lines.
  std::function<void(const MatchResult&, int total)> progress;
};

/// Plays `games` games: game i uses scenario (i / 2) % n, seed config.seed + i / 2, and A takes
/// side i % 2 (so every seed is played from both sides).
MatchResult play_match(const MatchPlan& plan, const PlannerConfig& a, const PlannerConfig& b, const MatchConfig& config);

/// Score, intervals, Elo and the sequential test of a result's records (fills the summary
/// fields; records in game order, so that games 2k and 2k + 1 are a pair).
void summarize(MatchResult& r, const SprtParams& sprt = {});

}  // namespace staralgo::planner
