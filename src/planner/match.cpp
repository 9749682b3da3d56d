#include "staralgo/planner/match.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "staralgo/core/error.h"
#include "staralgo/core/rng.h"
#include "staralgo/model/evaluation.h"

namespace staralgo::planner {

void MatchConfig::validate() const {
  auto bad = [](const char* field, auto v, const char* why) {
    throw InvalidArgument(fmt::format("MatchConfig.{} = {}: {}", field, v, why));
  };
  if (decision_interval < 1 || decision_interval > 24 * 60) bad("decision_interval", decision_interval, "must be in 1..1440 frames");
  if (!(budget_ms >= 0 && budget_ms <= 60000)) bad("budget_ms", budget_ms, "must be in [0, 60000]");
  if (budget_ms == 0 && iterations == 0) bad("budget_ms", budget_ms, "0 needs an iteration cap");
  if (!(budget_b_ms < 0 || budget_b_ms <= 60000)) bad("budget_b_ms", budget_b_ms, "must be < 0 (same as A) or in [0, 60000]");
  if (budget_b_ms == 0 && (iterations_b < 0 ? iterations == 0 : iterations_b == 0)) bad("budget_b_ms", budget_b_ms, "0 needs an iteration cap");
  if (iterations_b > 1000000000) bad("iterations_b", iterations_b, "must be at most 1e9");
  if (!(combat_noise >= 0 && combat_noise < 1)) bad("combat_noise", combat_noise, "must be in [0, 1)");
  if (!(travel_noise >= 0 && travel_noise < 1)) bad("travel_noise", travel_noise, "must be in [0, 1)");
  if (!(draw_margin >= 0 && draw_margin < 1)) bad("draw_margin", draw_margin, "must be in [0, 1)");
  if (max_units_per_side < 1 || max_units_per_side > 100000) bad("max_units_per_side", max_units_per_side, "must be in 1..100000");
  sprt.validate();
  world.validate();
}

namespace {

using model::GameState;
using model::Group;
using model::Order;

Player player_of(int side) { return side == 0 ? Player::kMax : Player::kMin; }

class Game {
 public:
  Game(const Scenario& sc, const model::RegionGraph& graph, const MatchConfig& cfg)
      : sc_(sc), cfg_(cfg), cat_(model::UnitCatalog::standard()),
        wm_(cat_, graph, {sc.sides[0].upgrades, sc.sides[1].upgrades}, cfg.world), rng_(cfg.seed, 0xA2E7A) {
    w_.set_frame(sc.frame);
    for (int side = 0; side < 2; ++side) {
      for (const SquadObservation& q : sc.sides[side].squads)
        for (const UnitObservation& u : q.units) add(side, u);
      for (const UnitObservation& u : sc.sides[side].buildings) add(side, u);
      for (const Production& p : sc.sides[side].production) next_production_[side].push_back(p.start);
    }
    wm_.normalize_root(w_);
  }

  GameRecord play(Planner& a, Planner& b, int a_side) {
    GameRecord rec;
    rec.a_side = a_side;
    rec.scenario = sc_.name;
    rec.seed = cfg_.seed;
    Planner* side_planner[2] = {a_side == 0 ? &a : &b, a_side == 0 ? &b : &a};
    Frame next_decision = w_.frame();
    int eliminated = -1;
    while (true) {
      eliminated = eliminated_side();
      if (eliminated >= 0 || w_.frame() >= sc_.frame_limit || !any_mobile()) break;
      const Frame now = w_.frame();
      produce(now, rec);
      if (now >= next_decision) {
        if (cfg_.timeline) rec.timeline.push_back(timeline_point(a_side));
        perturb_fights();
        for (int side = 0; side < 2; ++side) {
          const Plan plan = side_planner[side]->plan(snapshot(side), budget(side != a_side));
          if (cfg_.trace) rec.trace.push_back(describe(side, side == a_side ? "A" : "B", plan));
          apply(side, plan);
          const bool is_a = (side == a_side);
          (is_a ? rec.a_iterations : rec.b_iterations) += plan.stats.iterations;
          // The first call builds the planner's model and arenas: kept apart from the steady state.
          auto& mx = rec.decisions == 0 ? (is_a ? rec.a_first_us : rec.b_first_us) : (is_a ? rec.a_max_us : rec.b_max_us);
          mx = std::max(mx, plan.stats.elapsed_us);
          if (rec.decisions > 0) {
            const double ms = static_cast<double>(plan.stats.elapsed_us) / 1000.0;
            int bin = 0;
            while (bin < kLatencyBins - 1 && ms > kLatencyEdgesMs[static_cast<std::size_t>(bin)]) ++bin;
            ++rec.latency[is_a ? 0 : 1][static_cast<std::size_t>(bin)];
            call_ms_[is_a ? 0 : 1].push_back(ms);
          }
        }
        ++rec.decisions;
        next_decision = now + cfg_.decision_interval;
      }
      Frame target = std::min(next_decision, sc_.frame_limit);
      for (int side = 0; side < 2; ++side)
        for (Frame f : next_production_[side]) target = std::min(target, std::max(f, now + 1));
      wm_.advance(w_, target);
      if (w_.frame() < target) hold_ready(next_decision);
    }
    if (cfg_.timeline) {
      rec.timeline.push_back(timeline_point(a_side));
      for (const Group& g : w_.groups())
        rec.final_groups.push_back({(g.player == player_of(a_side)) ? 0 : 1, g.type, g.count, g.region, g.is_building()});
    }
    for (int k = 0; k < 2; ++k) {
      std::vector<double>& v = call_ms_[k];
      LatencySummary& ls = rec.latency_summary[k];
      ls.calls = static_cast<int>(v.size());
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
      ls.p50 = at(0.5), ls.p99 = at(0.99), ls.p999 = at(0.999), ls.max = v.back();
      const double budget = k == 0 || cfg_.budget_b_ms < 0 ? cfg_.budget_ms : cfg_.budget_b_ms;  // A's, or B's own
      if (budget > 0) ls.over_twice_budget = static_cast<int>(v.end() - std::upper_bound(v.begin(), v.end(), 2 * budget));
    }
    rec.frames = w_.frame() - sc_.frame;
    const double v = model::DestroyScoreEvaluation().value(wm_, w_);
    rec.balance_a = a_side == 0 ? v : -v;
    if (eliminated >= 0) {
      const int winner_side = 1 - eliminated;
      rec.winner = winner_side == a_side ? 0 : 1;
    } else {
      rec.by_limit = w_.frame() >= sc_.frame_limit;
      rec.winner = rec.balance_a > cfg_.draw_margin ? 0 : (rec.balance_a < -cfg_.draw_margin ? 1 : -1);
    }
    return rec;
  }

 private:
  void add(int side, const UnitObservation& u) {
    const model::UnitType& t = u.type_id >= 0 ? cat_.type(static_cast<UnitTypeId>(u.type_id)) : cat_.by_name(u.type);
    if (!t.is_plannable) return;
    Group g = wm_.make_group(player_of(side), t.id, u.count, u.region, w_.frame());
    if (u.hit_points || u.shields)
      g.hp = std::max<HitPoints>(1, hp_from_points(static_cast<double>(u.hit_points.value_or(static_cast<float>(t.hit_points)) +
                                                                       u.shields.value_or(static_cast<float>(t.shields)))));
    if (!w_.add(g)) throw CapacityError(fmt::format("match: scenario '{}' needs more than {} groups", sc_.name, model::kMaxGroups));
  }

  TimelinePoint timeline_point(int a_side) const {
    TimelinePoint t;
    t.frame = w_.frame();
    for (const Group& g : w_.groups()) {
      const model::UnitType& ty = cat_.type(g.type);
      t.value[g.player == player_of(a_side) ? 0 : 1] += static_cast<float>(g.count) * static_cast<float>(std::max(1, ty.destroy_score));
    }
    for (const Group& g : w_.groups())
      if (wm_.in_contact(w_, g.region)) {
        t.fighting = true;
        break;
      }
    return t;
  }

  SearchBudget budget(bool player_b) const {
    const double ms = player_b && cfg_.budget_b_ms >= 0 ? cfg_.budget_b_ms : cfg_.budget_ms;
    SearchBudget b = ms > 0 ? SearchBudget::millis(ms) : SearchBudget{};
    b.iterations = player_b && cfg_.iterations_b >= 0 ? static_cast<std::uint64_t>(cfg_.iterations_b) : cfg_.iterations;
    return b;
  }

  int eliminated_side() const {
    bool any[2] = {false, false};
    for (const Group& g : w_.groups()) any[index_of(g.player)] = true;
    if (!any[0] && !any[1]) return -1;  // both gone at once: decided by score (a draw)
    return !any[0] ? 0 : (!any[1] ? 1 : -1);
  }
  bool any_mobile() const {
    for (const Group& g : w_.groups())
      if (!g.is_building()) return true;
    return false;
  }

  void produce(Frame now, GameRecord& rec) {
    bool added = false;
    for (int side = 0; side < 2; ++side) {
      bool has_building = false;
      long long units = 0;
      for (const Group& g : w_.groups())
        if (g.player == player_of(side)) has_building |= g.is_building(), units += g.count;
      for (std::size_t i = 0; i < next_production_[side].size(); ++i) {
        Frame& next = next_production_[side][i];
        const Production& p = sc_.sides[side].production[i];
        while (next <= now) {
          if (has_building)
            for (const UnitObservation& u : p.units) {
              if (w_.full() || units + u.count > cfg_.max_units_per_side) {
                rec.production_capped = true;
                continue;
              }
              add(side, u);
              units += u.count;
              added = true;
            }
          next += p.every;
        }
      }
    }
    if (added) w_.merge_groups();
  }

  // What `side` observes: every own mobile group as a squad (id = its index), own buildings,
  // every enemy group (fog-free).
  Snapshot snapshot(int side) const {
    Snapshot s;
    s.frame = w_.frame();
    s.own_upgrades = sc_.sides[side].upgrades;
    s.enemy_upgrades = sc_.sides[1 - side].upgrades;
    const Player me = player_of(side);
    if (cfg_.observe_production)
      for (int k = 0; k < 2; ++k)
        for (const Production& p : sc_.sides[k].production)
          for (const UnitObservation& u : p.units) {
            ProductionObservation po;
            po.enemy = k != side;
            po.type_id = u.type_id;
            po.type = u.type;
            po.count = u.count;
            po.region = u.region;
            po.start = p.start;
            po.every = p.every;
            s.production.push_back(po);
          }
    for (int i = 0; i < w_.size(); ++i) {
      const Group& g = w_.group(i);
      const model::UnitType& t = cat_.type(g.type);
      UnitObservation u;
      u.type_id = g.type;
      u.count = g.count;
      u.region = g.region;
      const double pool = hp_to_points(g.hp);
      const double hp = std::clamp(pool, 1.0 / kHpOne, static_cast<double>(t.hit_points));
      u.hit_points = static_cast<float>(hp);
      u.shields = static_cast<float>(std::clamp(pool - hp, 0.0, static_cast<double>(t.shields)));
      // Orders under way (fog-free: the enemy's too, as a bot's movement estimate would give).
      std::optional<OrderObservation> order;
      if (cfg_.observe_orders && !g.is_building() && g.end > s.frame &&
          (g.order == Order::kMove || g.order == Order::kRetreat || g.order == Order::kAttack))
        order = OrderObservation{g.order, g.target, std::nullopt, g.end, g.start};
      if (g.player != me) {
        u.last_seen = s.frame;
        u.order = order;
        s.enemies.push_back(u);
      } else if (g.is_building()) {
        s.own_buildings.push_back(u);
      } else {
        s.squads.push_back({i, {u}, order});
      }
    }
    return s;
  }

  void apply(int side, const Plan& plan) {
    const Player p = player_of(side);
    const Frame now = w_.frame();
    model::GroupAction acts[model::kMaxGroups];
    int n = 0;
    for (const SquadOrder& o : plan.orders) {
      if (o.squad < 0 || o.squad >= w_.size()) continue;
      const Group& g = w_.group(o.squad);
      if (g.player != p || g.is_building() || !(g.end <= now || g.order == Order::kIdle)) continue;
      model::Action legal[model::kMaxActionsPerGroup];
      const int k = wm_.legal_actions(w_, o.squad, legal);
      const model::Action want{o.order, o.target_region};
      model::Action chosen = legal[0];
      for (int i = 0; i < k; ++i)
        if (legal[i] == want) chosen = want;
      acts[n++] = {static_cast<std::int16_t>(o.squad), chosen};
    }
    if (n == 0) return;
    wm_.apply(w_, p, {acts, static_cast<std::size_t>(n)});
    if (cfg_.travel_noise > 0) {
      // One factor per convoy (groups sent from one region to one region together).
      std::pair<std::uint32_t, double> factors[model::kMaxGroups];
      int nf = 0;
      for (int i = 0; i < n; ++i) {
        Group& g = w_.group(acts[i].group);
        if ((g.order == Order::kMove || g.order == Order::kRetreat) && g.start == now && g.end < kFrameNever) {
          const std::uint32_t key = static_cast<std::uint32_t>(g.region) << 16 | g.target;
          int k = 0;
          while (k < nf && factors[k].first != key) ++k;
          if (k == nf) factors[nf++] = {key, 1.0 + cfg_.travel_noise * (2.0 * rng_.uniform() - 1.0)};
          g.end = now + std::max<Frame>(1, static_cast<Frame>(std::lround((g.end - now) * factors[k].second)));
        }
      }
    }
  }

  std::string describe(int side, const char* who, const Plan& plan) const {
    std::string line = fmt::format("frame {} side {} ({}) value {:+.3f}:", w_.frame(), side, who, plan.value);
    for (const Group& g : w_.groups())
      if (g.player == player_of(side) && !g.is_building())
        line += fmt::format(" [{} x{} @{} {}{}]", cat_.type(g.type).name, g.count, g.region, model::to_string(g.order),
                            g.target != g.region ? fmt::format("->{}", g.target) : std::string());
    line += " orders:";
    for (const SquadOrder& o : plan.orders)
      line += fmt::format(" {}:{}{}{}", o.squad, model::to_string(o.order), o.target_region != o.region ? fmt::format("->{}", o.target_region) : std::string(),
                          o.script.empty() ? std::string() : "(" + o.script + ")");
    // The first decided squad's options as the search saw them (visits, mean; * the chosen).
    if (!plan.options.empty()) {
      line += fmt::format(" options of group {}:", plan.options.front().squad_group);
      for (const PlanOption& o : plan.options)
        line += fmt::format(" {}{}->{}{} n={} m={:+.3f}", o.chosen ? "*" : "", o.script, o.goal, o.fight ? "" : "(leave)", o.visits, o.mean);
    }
    return line;
  }

  void perturb_fights() {
    if (cfg_.combat_noise <= 0) return;
    for (Group& g : w_.groups()) {
      if (!wm_.in_contact(w_, g.region)) continue;
      const double f = 1.0 + cfg_.combat_noise * (2.0 * rng_.uniform() - 1.0);
      const HitPoints max_pool = cat_.type(g.type).max_pool() * kHpOne;
      g.hp = std::clamp<HitPoints>(static_cast<HitPoints>(std::lround(g.hp * f)), 1, max_pool);
    }
  }

  void hold_ready(Frame until) {
    const Frame now = w_.frame();
    for (Group& g : w_.groups()) {
      if (g.is_building() || g.end > now) continue;
      g.order = Order::kIdle;
      g.target = g.region;
      g.start = now;
      g.end = std::max(until, now + 1);
    }
  }

  const Scenario& sc_;
  const MatchConfig& cfg_;
  const model::UnitCatalog& cat_;
  model::ForwardModel wm_;
  GameState w_;
  Rng rng_;
  std::array<std::vector<Frame>, 2> next_production_;
  std::array<std::vector<double>, 2> call_ms_;  ///< A's [0] and B's [1] call latencies after the first
};

}  // namespace

namespace {
// What plan() would reject must not reach the world: the match builds its state from the
// scenario directly, so each side's observation goes through the planner's checks first.
void validate_scenario(const Scenario& scenario, Planner& planner) {
  if (scenario.frame_limit <= scenario.frame)
    throw InvalidArgument(fmt::format("scenario '{}': frame_limit {} is not after its start frame {}: no game would be played",
                                      scenario.name, scenario.frame_limit, scenario.frame));
  for (int side = 0; side < 2; ++side) {
    try {
      (void)planner.observe(scenario.snapshot(side));
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(fmt::format("scenario '{}', side {}: {}", scenario.name, side, e.what()));
    }
  }
}
}  // namespace

GameRecord play_game(const Scenario& scenario, const model::RegionGraph& graph, const PlannerConfig& a, const PlannerConfig& b,
                     int a_side, const MatchConfig& config) {
  config.validate();
  if (a_side != 0 && a_side != 1) throw InvalidArgument(fmt::format("play_game: a_side {} is not 0 or 1", a_side));
  Planner pa(graph, a), pb(graph, b);
  validate_scenario(scenario, pa);
  // Each side gets ready on the position as it starts, as a bot's onStart would (untimed).
  pa.prepare(scenario.snapshot(a_side));
  pb.prepare(scenario.snapshot(1 - a_side));
  Game game(scenario, graph, config);
  return game.play(pa, pb, a_side);
}

void summarize(MatchResult& r, const SprtParams& sprt_params) {
  r.games = static_cast<int>(r.records.size());
  r.a_wins = r.b_wins = r.draws = 0;
  r.per_scenario.clear();
  for (const GameRecord& g : r.records) {
    (g.winner == 0 ? r.a_wins : g.winner == 1 ? r.b_wins : r.draws)++;
    if (g.scenario_index < 0) continue;
    const auto k = static_cast<std::size_t>(g.scenario_index);
    if (k >= r.per_scenario.size()) r.per_scenario.resize(k + 1);
    ScenarioScore& s = r.per_scenario[k];
    ++s.games;
    (g.winner == 0 ? s.a_wins : g.winner == 1 ? s.b_wins : s.draws)++;
  }
  for (ScenarioScore& s : r.per_scenario)
    if (s.games > 0) s.score_a = (s.a_wins + 0.5 * s.draws) / s.games;
  if (r.games == 0) return;
  const double points = r.a_wins + 0.5 * r.draws;
  r.score_a = points / r.games;
  const Interval ci = wilson_interval(points, r.games);
  r.ci95_low = ci.low;
  r.ci95_high = ci.high;
  r.elo = elo_from_score(r.score_a);
  r.elo_low = elo_from_score(ci.low);
  r.elo_high = elo_from_score(ci.high);
  std::vector<double> scores;
  scores.reserve(r.records.size());
  for (const GameRecord& g : r.records) scores.push_back(g.winner == 0 ? 1.0 : g.winner == 1 ? 0.0 : 0.5);
  r.paired = paired_score(scores);
  r.sprt = sprt(r.paired, sprt_params);
}

MatchResult play_match(const MatchPlan& plan, const PlannerConfig& a, const PlannerConfig& b, const MatchConfig& config) {
  config.validate();
  a.validate();
  b.validate();
  if (plan.scenarios.empty() || plan.scenarios.size() != plan.graphs.size())
    throw InvalidArgument("play_match: needs at least one scenario, each with its graph");
  if (plan.games < 1 || plan.games > 100000) throw InvalidArgument(fmt::format("play_match: games {} is outside 1..100000", plan.games));
  if (plan.jobs < 1 || plan.jobs > 64) throw InvalidArgument(fmt::format("play_match: jobs {} is outside 1..64", plan.jobs));

  // Game i: scenario (i / 2) % n, world seed config.seed + i / 2, A on side i % 2.
  auto play_one = [&](int i) {
    const std::size_t sc = static_cast<std::size_t>(i / 2) % plan.scenarios.size();
    MatchConfig c = config;
    c.seed = config.seed + static_cast<std::uint64_t>(i / 2);
    PlannerConfig pa = a, pb = b;
    pa.seed = a.seed + static_cast<std::uint64_t>(i);
    pb.seed = b.seed + static_cast<std::uint64_t>(i) + 7919;
    GameRecord rec = play_game(plan.scenarios[sc], *plan.graphs[sc], pa, pb, i % 2, c);
    rec.scenario_index = static_cast<int>(sc);
    return rec;
  };
  std::vector<GameRecord> records(static_cast<std::size_t>(plan.games));
  std::vector<char> done(records.size(), 0);
  std::atomic<int> next{0};
  std::mutex mu;
  std::condition_variable cv;
  int finished = 0;
  std::exception_ptr error;
  // Workers take games in order; the calling thread reports progress as games finish.
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < plan.games;) {
      GameRecord r;
      try {
        r = play_one(i);
      } catch (...) {
        std::lock_guard lk(mu);
        if (!error) error = std::current_exception();
        next.store(plan.games);
      }
      {
        std::lock_guard lk(mu);
        records[static_cast<std::size_t>(i)] = std::move(r);
        done[static_cast<std::size_t>(i)] = 1;
        ++finished;
      }
      cv.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min(plan.jobs, plan.games); ++j) threads.emplace_back(worker);
  for (int reported = 0; reported < plan.games;) {
    MatchResult partial;
    {
      std::unique_lock lk(mu);
      cv.wait(lk, [&] { return finished > reported || error; });
      if (error) break;
      reported = finished;
      for (std::size_t k = 0; k < records.size(); ++k)
        if (done[k]) partial.records.push_back(records[k]);
    }
    summarize(partial, config.sprt);
    if (plan.progress) plan.progress(partial, plan.games);
  }
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  MatchResult r;
  r.records = std::move(records);
  summarize(r, config.sprt);
  return r;
}

}  // namespace staralgo::planner
