#include "staralgo/planner/planner.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "root_state.h"
#include "staralgo/core/error.h"
#include "staralgo/model/evaluation.h"
#include "staralgo/model/rts_game.h"
#include "strategy.h"

namespace staralgo::planner {

namespace {

// The configuration a planner runs: the spec's planner keys applied over the config's fields.
PlannerConfig resolve(const PlannerConfig& c, const AlgorithmSpec& spec) {
  PlannerConfig r = c;
  apply_planner_keys(spec, r);
  r.algorithm = spec.to_string();
  return r;
}

}  // namespace

void PlannerConfig::validate() const {
  const AlgorithmSpec spec = parse_algorithm_spec(algorithm);  // names the bad part of the spec
  const PlannerConfig r = resolve(*this, spec);
  if (r.threads < 1 || r.threads > 16) throw InvalidArgument(fmt::format("PlannerConfig.threads = {}: must be in 1..16", r.threads));
  if (!(async_slice_ms > 0 && async_slice_ms <= 10000))
    throw InvalidArgument(fmt::format("PlannerConfig.async_slice_ms = {}: must be in (0, 10000]", async_slice_ms));
  r.model.validate();
  r.evaluation.validate();
}

namespace {
std::atomic<bool>& testing_fail_next_slice() {
  static std::atomic<bool> flag{false};
  return flag;
}
}  // namespace

void testing::fail_next_worker_slice() noexcept { testing_fail_next_slice().store(true); }

struct Planner::Impl {
  model::RegionGraph graph;
  PlannerConfig config;   // as given
  AlgorithmSpec spec;     // config.algorithm, checked
  PlannerConfig run;      // resolved: the spec's planner keys applied
  const Algorithm* algorithm = nullptr;
  const model::UnitCatalog& catalog;
  RegionLocator locate;
  std::unique_ptr<Executor> executor;
  model::DestroyScoreEvaluation eval;  // rebuilt from run.evaluation

  // The forward model and strategy for the current upgrades (rebuilt when they change).
  std::array<model::Upgrades, 2> upgrades{};
  std::unique_ptr<model::ForwardModel> model;
  std::unique_ptr<model::RtsGame> game;
  std::unique_ptr<Strategy> strategy;
  Decision decision;  // reused buffer
  // Plan stability: the script each squad followed in the last plan, with the squad's main type
  // and the region its order leads to. Found again by squad id when the type and place still
  // fit, else by (type, region): the squad may have been renumbered (the arena numbers squads
  // by group index) or merged.
  struct Remembered {
    int squad = 0;
    UnitTypeId type = 0;
    RegionId from = kNoRegion, to = kNoRegion;
    std::uint8_t script = 0;
  };
  std::vector<Remembered> remembered;
  // Whether the enemy has been seen on the move in this game (MCTSCD's passive-opponent model).
  OpponentWatch opponents;

  void recall_scripts(RootState& root) const {
    if (remembered.empty()) return;
    for (const SquadLink& l : root.squads) {
      const int g = main_group(root.state, l);
      if (g < 0 || root.state.group(g).script != 0) continue;
      const Remembered* hit = nullptr;
      for (const Remembered& r : remembered)
        if (r.squad == l.id && r.type == l.type && (r.from == l.region || r.to == l.region)) hit = &r;
      for (std::size_t k = 0; k < remembered.size() && !hit; ++k)
        if (remembered[k].type == l.type && remembered[k].to == l.region) hit = &remembered[k];
      if (hit) root.state.group(g).script = hit->script;
    }
  }
  void remember_scripts(const RootState& root, const Decision& d, const std::vector<SquadOrder>& orders) {
    remembered.clear();
    for (std::size_t i = 0; i < root.squads.size() && i < orders.size(); ++i) {
      const SquadLink& l = root.squads[i];
      const int g = main_group(root.state, l);
      if (g < 0) continue;
      std::uint8_t sc = root.state.group(g).script;  // committed squads keep theirs
      for (int k = 0; k < d.n_actions; ++k)
        if (d.actions[k].group == g) sc = d.scripts[k];
      if (sc) remembered.push_back({l.id, l.type, l.region, orders[i].target_region, sc});
    }
  }

  // Async mode. `mu` guards everything below; the worker owns `strategy` while running.
  std::thread worker;
  std::mutex mu;
  std::condition_variable cv;
  bool running = false;
  bool stop = false;
  std::optional<RootState> pending;
  std::optional<Plan> latest;
  std::exception_ptr error;

  Impl(model::RegionGraph g, PlannerConfig c, const model::UnitCatalog& cat)
      : graph(std::move(g)), config(std::move(c)), catalog(cat) {
    config.validate();
    spec = parse_algorithm_spec(config.algorithm);
    run = resolve(config, spec);
    eval = model::DestroyScoreEvaluation(run.evaluation);
    algorithm = find_registered(spec.algorithm);
    if (graph.size() == 0) throw InvalidArgument("Planner: the region graph has no regions");
    executor = sched::make_executor(run.threads, run.backend);
    // The forward model and strategy for a game's start (no upgrades, no production), built
    // here so that the first plan() call spends its budget searching; a first snapshot with
    // upgrades or production rebuilds them (ensure_model).
    ensure_model({}, {});
  }
  ~Impl() { stop_worker(); }

  void ensure_model(const std::array<model::Upgrades, 2>& up, const std::vector<model::Reinforcement>& prod) {
    if (model && up == upgrades && prod == model->production()) return;
    // New production alone keeps the rules (damage table, fight memo); new upgrades rebuild them.
    std::unique_ptr<model::ForwardModel> next =
        model && up == upgrades ? model->with_production(prod) : std::make_unique<model::ForwardModel>(catalog, graph, up, run.model, prod);
    strategy.reset();
    game.reset();
    model = std::move(next);
    upgrades = up;
    game = std::make_unique<model::RtsGame>(*model, eval);
    strategy = algorithm->make(StrategyContext{*game, eval, run, spec});
  }

  // `record`: the observation joins the game's history of the enemy (plan and the async
  // calls); prepare() and the public observe() only read it, so that neither changes a plan.
  RootState observe(const Snapshot& s, bool record = true) {
    std::vector<model::Reinforcement> prod = production_of(s, catalog, graph, locate);
    ensure_model({s.own_upgrades, s.enemy_upgrades}, prod);
    RootState r = build_root(s, *model, locate);
    r.production = std::move(prod);
    r.opponent = record ? opponents.observe(r.state) : opponents.history();
    return r;
  }

  Plan make_plan(const RootState& root, const Decision& d) const {
    Plan p;
    p.algorithm = spec.algorithm;
    p.orders = orders_from(root, *model, d.has_move ? d.span() : std::span<const model::GroupAction>());
    for (int k = 0; k < d.n_options; ++k) {
      const Decision::Option& o = d.options[k];
      p.options.push_back({d.options_group, model::to_string(o.option.script), o.option.goal, o.option.fight, o.visits, o.mean, o.chosen});
    }
    for (std::size_t i = 0; i < p.orders.size() && i < root.squads.size(); ++i) {
      const int g = main_group(root.state, root.squads[i]);
      if (g < 0) continue;
      std::uint8_t sc = root.state.group(g).script;
      for (int k = 0; k < d.n_actions; ++k)
        if (d.actions[k].group == g) sc = d.scripts[k];
      if (sc) p.orders[i].script = model::to_string(static_cast<model::Script>(sc));
    }
    p.value = std::isfinite(d.value) ? d.value : 0.0;
    p.ignored_units = root.ignored_units;
    p.groups = root.state.size();
    p.stats = d.stats;
    return p;
  }

  void rethrow_worker_error() {
    std::exception_ptr e;
    {
      std::lock_guard lk(mu);
      std::swap(e, error);
    }
    if (e) {
      stop_worker();
      std::rethrow_exception(e);
    }
  }

  void start_worker(RootState root) {
    stop = false;
    running = true;
    latest.reset();
    pending.reset();
    worker = std::thread([this, r = std::move(root)]() mutable { worker_loop(std::move(r)); });
  }

  void stop_worker() {
    {
      std::lock_guard lk(mu);
      stop = true;
    }
    cv.notify_all();
    if (worker.joinable()) worker.join();
    running = false;
  }

  // The background loop: search in slices, publish a plan after each, move to a new observation
  // when one arrives. Catches everything: nothing escapes the thread.
  void worker_loop(RootState root) noexcept {
    try {
      if (testing_fail_next_slice().exchange(false)) throw Error("injected worker failure (planner::testing)");
      double slice = config.async_slice_ms;
      auto d = std::make_unique<Decision>();
      recall_scripts(root);  // the remembered scripts are the worker's while it runs
      for (;;) {
        {
          std::lock_guard lk(mu);
          if (stop) return;
          if (pending) {
            root = std::move(*pending);
            pending.reset();
            slice = config.async_slice_ms;
            recall_scripts(root);
          }
        }
        if (testing_fail_next_slice().exchange(false)) throw Error("injected worker failure (planner::testing)");
        const std::int64_t t0 = now_ns();
        strategy->observed(root.opponent);
        strategy->decide(root.state, SearchBudget::millis(slice), *executor, *d);
        Plan p = make_plan(root, *d);
        if (d->has_move) remember_scripts(root, *d, p.orders);
        p.stats.elapsed_us = (now_ns() - t0) / 1000;
        {
          std::lock_guard lk(mu);
          latest = std::move(p);
        }
        cv.notify_all();
        // A search that restarts each call needs ever longer slices to reach deeper.
        if (strategy->restarts()) slice = std::min(slice * 2, 1000.0);
        if (!strategy->anytime()) {
          std::unique_lock lk(mu);
          cv.wait(lk, [&] { return stop || pending.has_value(); });
        }
      }
    } catch (...) {
      {
        std::lock_guard lk(mu);
        error = std::current_exception();
      }
      cv.notify_all();
    }
  }
};

Planner::Planner(model::RegionGraph graph, PlannerConfig config, const model::UnitCatalog& catalog)
    : impl_(std::make_unique<Impl>(std::move(graph), std::move(config), catalog)) {}

Planner::~Planner() = default;

Plan Planner::plan(const Snapshot& snapshot, const SearchBudget& budget) {
  Impl& im = *impl_;
  if (im.running) throw InvalidArgument("Planner::plan: a background search is running (call collect() first)");
  const std::int64_t t0 = now_ns();
  RootState root = im.observe(snapshot);
  im.recall_scripts(root);
  im.strategy->observed(root.opponent);
  if (root.state.has_ready(Player::kMax) && !im.model->terminal(root.state)) {
    im.strategy->decide(root.state, budget, *im.executor, im.decision);
  } else {
    im.decision.has_move = false;  // every squad is committed (or the game is decided): nothing to choose
    im.decision.n_actions = 0;
    im.decision.value = 0;
    im.decision.n_options = 0;
    // A strategy that keeps its tree may search ahead meanwhile (MCTSCD's `ponder`).
    im.decision.stats = im.model->terminal(root.state) ? search::SearchStats{} : im.strategy->ponder(root.state, budget, *im.executor);
  }
  Plan p = im.make_plan(root, im.decision);
  if (im.decision.has_move) im.remember_scripts(root, im.decision, p.orders);
  p.stats.elapsed_us = (now_ns() - t0) / 1000;
  return p;
}

void Planner::prepare(const Snapshot& snapshot) {
  Impl& im = *impl_;
  if (im.running) throw InvalidArgument("Planner::prepare: a background search is running (call collect() first)");
  const RootState root = im.observe(snapshot, /*record=*/false);
  if (!root.state.has_ready(Player::kMax) || im.model->terminal(root.state)) return;
  // Enough iterations to touch the arenas' first blocks and the fights near the root: 1.2 ms
  // on fightingspirit-mid, 3.5 ms on 8 squads a side (bench/call_loop.py).
  constexpr std::uint64_t kWarmIterations = 64;
  auto d = std::make_unique<Decision>();
  im.strategy->observed(root.opponent);
  im.strategy->decide(root.state, SearchBudget::capped(kWarmIterations), *im.executor, *d);
  // Forget the warm-up search (its tree, its random draws); the fight memo's entries stay, as
  // they change no result (Planner.TheFightMemoChangesNoPlan).
  im.strategy = im.algorithm->make(StrategyContext{*im.game, im.eval, im.run, im.spec});
}

void Planner::begin(const Snapshot& snapshot) {
  Impl& im = *impl_;
  im.rethrow_worker_error();
  if (im.running) {
    update(snapshot);
    return;
  }
  im.start_worker(im.observe(snapshot));
}

std::optional<Plan> Planner::poll() {
  Impl& im = *impl_;
  im.rethrow_worker_error();
  std::lock_guard lk(im.mu);
  return im.latest;
}

void Planner::update(const Snapshot& snapshot) {
  Impl& im = *impl_;
  im.rethrow_worker_error();
  if (!im.running) {
    begin(snapshot);
    return;
  }
  if (std::array<model::Upgrades, 2>{snapshot.own_upgrades, snapshot.enemy_upgrades} != im.upgrades ||
      production_of(snapshot, im.catalog, im.graph, im.locate) != im.model->production()) {
    // New upgrades or production change the rules: restart the worker on a rebuilt model. The
    // snapshot is checked first against the running model (read only, so the worker may go on
    // using it): a bad one throws here and leaves the search running, as for any other update.
    (void)build_root(snapshot, *im.model, im.locate);
    im.stop_worker();
    im.start_worker(im.observe(snapshot));
    return;
  }
  RootState root = im.observe(snapshot);
  {
    std::lock_guard lk(im.mu);
    im.pending = std::move(root);
  }
  im.cv.notify_all();
}

Plan Planner::collect() {
  Impl& im = *impl_;
  if (!im.running) {
    im.rethrow_worker_error();
    throw InvalidArgument("Planner::collect: no background search (call begin() first)");
  }
  {
    // Make sure at least one slice has been published.
    std::unique_lock lk(im.mu);
    im.cv.wait(lk, [&] { return im.latest.has_value() || im.error != nullptr; });
  }
  im.stop_worker();
  im.rethrow_worker_error();
  std::lock_guard lk(im.mu);
  Plan p = std::move(*im.latest);
  im.latest.reset();
  return p;
}

model::GameState Planner::observe(const Snapshot& snapshot) {
  if (impl_->running) throw InvalidArgument("Planner::observe: a background search is running");
  return impl_->observe(snapshot, /*record=*/false).state;
}

void Planner::set_region_locator(std::function<RegionId(Position)> locate) {
  if (impl_->running) throw InvalidArgument("Planner::set_region_locator: a background search is running");
  impl_->locate = std::move(locate);
}

const model::RegionGraph& Planner::graph() const noexcept { return impl_->graph; }
const PlannerConfig& Planner::config() const noexcept { return impl_->config; }

std::vector<std::string> Planner::algorithms() {
  std::vector<std::string> out;
  for (const AlgorithmInfo& a : algorithm_catalog()) out.push_back(a.name);
  return out;
}

std::string Planner::describe(const std::string& algorithm) {
  const AlgorithmInfo* a = find_algorithm(algorithm);
  if (!a) throw InvalidArgument(fmt::format("unknown algorithm '{}'", algorithm));
  return a->description;
}

}  // namespace staralgo::planner
