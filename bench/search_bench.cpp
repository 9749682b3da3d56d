// Paired, interleaved measurements of the searches, reported as ratios within one run (the
// machine is shared and noisy): MCTSCD 2 workers vs 1 (root, tree) beside the raw parallel
// playout ceiling, tree overhead, deadline overrun beside a do-nothing control, heap
// allocations per iteration, Negamax nodes/s, TT/ordering savings, ID overhead and depth by time,
// and the first plan() call of a fresh planner with and without Planner::prepare.
//
// Usage: staralgo_search_bench [--quick] [--rounds N]   (prints a Markdown table)
#include <fmt/format.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <thread>

#include "bench_common.h"
#include "staralgo/sched/executors.h"
#include "staralgo/search/mctscd.h"
#include "staralgo/search/negamax.h"
#include "staralgo/search/node.h"

// ---- a counting allocator hook: every operator new in the process is counted -----------------
namespace {
std::atomic<std::uint64_t> g_allocations{0};
}
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace staralgo::bench {
namespace {

using Engine = search::Mctscd<model::RtsGame>;

int g_rounds = 7;
double g_slice_ms = 300;  // one measurement
int g_deadline_calls = 1000;
bool g_deadline_only = false;

struct Ratio {
  double median = 0, lo = 0, hi = 0;
};
Ratio ratio_of(const std::vector<double>& r) { return {median(r), quantile(r, 0.0), quantile(r, 1.0)}; }
std::string fmt_ratio(const Ratio& r) { return fmt::format("{:.3f} (range {:.3f}–{:.3f})", r.median, r.lo, r.hi); }

// MCTSCD iterations per second with `threads` workers for one slice.
double engine_rate(Problem& p, int threads, search::ParallelMode mode, double ms, search::SearchStats* out = nullptr) {
  search::MctscdParams prm;
  prm.threads = threads;
  prm.parallel = mode;
  prm.reuse_tree = false;
  auto ex = sched::make_executor(threads);
  Engine e(*p.game, prm);
  const auto r = e.search(p.root, SearchBudget::millis(ms), *ex);
  if (out) *out = r.stats;
  return static_cast<double>(r.stats.iterations) / (static_cast<double>(r.stats.elapsed_us) / 1e6);
}

// Raw playouts per second on `threads` std::threads for `ms` (the machine's parallel ceiling).
double raw_rate(Problem& p, int threads, double ms) {
  std::atomic<std::uint64_t> total{0};
  const std::int64_t end = now_ns() + static_cast<std::int64_t>(ms * 1e6);
  const std::int64_t t0 = now_ns();
  auto body = [&](int w) {
    model::ChoiceSet moves;
    model::JointAction mv;
    Rng rng(11, static_cast<std::uint64_t>(w));
    std::uint64_t n = 0;
    while (now_ns() < end) {
      model::GameState s = p.root;
      raw_playout(*p.game, s, 2880, rng, moves, mv);
      ++n;
    }
    total += n;
  };
  std::thread ts[16];  // a fixed array: GCC 12 warns a false null dereference on vector<thread>
  const int extra = std::min(threads, 16) - 1;
  for (int w = 1; w <= extra; ++w) ts[w - 1] = std::thread(body, w);
  body(0);
  for (int w = 0; w < extra; ++w) ts[w].join();
  return static_cast<double>(total.load()) / ((now_ns() - t0) / 1e9);
}

void parallel_section(Problem& p) {
  std::vector<double> root_r, tree_r, raw_r, overhead;
  for (int round = 0; round < g_rounds; ++round) {
    // Interleaved: each round measures every configuration once, in a rotating order.
    const double e1 = engine_rate(p, 1, search::ParallelMode::kRoot, g_slice_ms);
    const double e2r = engine_rate(p, 2, search::ParallelMode::kRoot, g_slice_ms);
    const double e2t = engine_rate(p, 2, search::ParallelMode::kTree, g_slice_ms);
    const double r1 = raw_rate(p, 1, g_slice_ms);
    const double r2 = raw_rate(p, 2, g_slice_ms);
    root_r.push_back(e2r / e1);
    tree_r.push_back(e2t / e1);
    raw_r.push_back(r2 / r1);
    overhead.push_back(e1 / r1);
  }
  const Ratio ceil = ratio_of(raw_r), root = ratio_of(root_r), tree = ratio_of(tree_r);
  fmt::print("| MCTSCD 2 workers ÷ 1, root mode ({}) | {} |\n", p.name, fmt_ratio(root));
  fmt::print("| MCTSCD 2 workers ÷ 1, tree mode ({}) | {} |\n", p.name, fmt_ratio(tree));
  fmt::print("| raw playouts 2 threads ÷ 1 (ceiling) ({}) | {} |\n", p.name, fmt_ratio(ceil));
  fmt::print("| root efficiency vs ceiling (target ≥ 0.95) | {:.3f} |\n", root.median / ceil.median);
  fmt::print("| tree efficiency vs ceiling (target ≥ 0.90) | {:.3f} |\n", tree.median / ceil.median);
  fmt::print("| tree overhead: engine it/s ÷ raw playouts/s, 1 worker (target ≥ 0.90) ({}) | {} |\n", p.name,
             fmt_ratio(ratio_of(overhead)));
}

// What a bot sees: iterations per 5 ms Planner::plan call, in a loop of calls on one planner
// (tree reuse, warm arenas and threads), 2 workers vs 1; and the second worker's share.
void per_call_section(Problem& p) {
  std::vector<double> ratio, share;
  for (int round = 0; round < std::max(3, g_rounds / 2); ++round) {
    double per_call[2] = {0, 0};
    for (int t = 1; t <= 2; ++t) {
      planner::PlannerConfig cfg;
      cfg.threads = t;
      planner::Planner pl(p.graph, cfg);
      planner::Snapshot snap = p.snapshot;
      std::uint64_t it = 0, w0 = 0, w1 = 0;
      const int warm = 10, calls = 60;
      for (int i = 0; i < calls; ++i) {
        snap.frame = p.snapshot.frame + 24 * i;
        const auto plan = pl.plan(snap, SearchBudget::millis(5));
        if (i < warm) continue;
        it += plan.stats.iterations;
        w0 += plan.stats.worker_iterations.empty() ? 0 : plan.stats.worker_iterations[0];
        w1 += plan.stats.worker_iterations.size() > 1 ? plan.stats.worker_iterations[1] : 0;
      }
      per_call[t - 1] = static_cast<double>(it) / (calls - warm);
      if (t == 2 && w0 > 0) share.push_back(static_cast<double>(w1) / static_cast<double>(w0));
    }
    ratio.push_back(per_call[1] / per_call[0]);
  }
  fmt::print("| iterations per 5 ms Planner::plan call, 2 workers ÷ 1, steady loop of 50 calls ({}) | {} |\n", p.name,
             fmt_ratio(ratio_of(ratio)));
  fmt::print("| second worker's iterations ÷ first worker's in those calls | {:.3f} |\n", median(share));
}

// What a bot sees on its first call: iterations of the first 5 ms Planner::plan call of a fresh
// planner, without and with Planner::prepare before it, alternated round by round. The
// snapshot carries an upgrade, so the cold call also builds its model.
void first_call_section(Problem& p) {
  std::vector<double> cold, prepared;
  planner::Snapshot snap = p.snapshot;
  snap.own_upgrades.set(model::Upgrade::kTerranInfantryWeapons, 1);
  for (int round = 0; round < std::max(5, g_rounds); ++round)
    for (int prep = 0; prep < 2; ++prep) {
      planner::Planner pl(p.graph);
      if (prep) pl.prepare(snap);
      (prep ? prepared : cold).push_back(static_cast<double>(pl.plan(snap, SearchBudget::millis(5)).stats.iterations));
    }
  const double c = median(cold), w = median(prepared);
  fmt::print("| first 5 ms Planner::plan call of a fresh planner, iterations: cold / after prepare() ({}) | {:.0f} / {:.0f} ({:.3f}×) |\n",
             p.name, c, w, c > 0 ? w / c : 0.0);
}

struct Dist {
  double p50, p99, p999, max;
};
Dist dist_of(const std::vector<double>& v) { return {quantile(v, 0.5), quantile(v, 0.99), quantile(v, 0.999), quantile(v, 1.0)}; }

// Overrun (µs past the deadline, as the caller sees it) of `calls` searches at `ms`, beside a
// loop that only reads the clock until the same deadline; interleaved call by call.
void deadline_section(Problem& p, double ms, bool negamax) {
  std::vector<double> engine_over, control_over;
  search::MctscdParams prm;
  InlineExecutor ex;
  Engine e(*p.game, prm);
  search::Negamax<model::RtsGame> nm(*p.game, search::NegamaxParams{});
  const int calls = ms >= 10 ? std::max(100, g_deadline_calls / 10) : g_deadline_calls;
  for (int i = 0; i < calls; ++i) {
    {
      const SearchBudget b = SearchBudget::millis(ms);
      if (negamax) (void)nm.search(p.root, b);
      else (void)e.search(p.root, b, ex);
      engine_over.push_back((now_ns() - b.deadline_ns) / 1e3);
    }
    {
      const SearchBudget b = SearchBudget::millis(ms);
      while (now_ns() < b.deadline_ns) {
      }
      control_over.push_back((now_ns() - b.deadline_ns) / 1e3);
    }
  }
  const Dist d = dist_of(engine_over), c = dist_of(control_over);
  fmt::print("| {} overrun at {} ms, {} calls: p50 / p99 / p99.9 / max µs | {:.1f} / {:.1f} / {:.1f} / {:.1f} |\n",
             negamax ? "Negamax" : "MCTSCD", ms, calls, d.p50, d.p99, d.p999, d.max);
  fmt::print("| control loop at {} ms: p50 / p99 / p99.9 / max µs | {:.1f} / {:.1f} / {:.1f} / {:.1f} |\n", ms, c.p50, c.p99,
             c.p999, c.max);
  fmt::print("| {} p99 excess over control at {} ms (target ≤ 25 µs at 1 ms) | {:.1f} µs |\n", negamax ? "Negamax" : "MCTSCD", ms,
             d.p99 - c.p99);
}

void allocation_section(Problem& p) {
  search::MctscdParams prm;
  InlineExecutor ex;
  Engine e(*p.game, prm);
  (void)e.search(p.root, SearchBudget::capped(2000), ex);  // warm up: arenas grow to size
  e.clear();
  const std::uint64_t a0 = g_allocations.load();
  const auto r = e.search(p.root, SearchBudget::capped(2000), ex);
  const std::uint64_t allocs = g_allocations.load() - a0;
  fmt::print("| heap allocations per MCTSCD iteration after warm-up (2,000 iterations; target 0) | {:.4f} ({} in all) |\n",
             static_cast<double>(allocs) / static_cast<double>(r.stats.iterations), allocs);
  fmt::print("| hot node size (static_assert ≤ 32 B) | {} B |\n", sizeof(search::Node));
  fmt::print("| arena bytes ÷ nodes (node + stored state and move) | {:.0f} B |\n",
             static_cast<double>(r.stats.arena_bytes) / static_cast<double>(std::max<std::uint64_t>(1, r.stats.nodes)));
  search::Negamax<model::RtsGame> nm(*p.game, search::NegamaxParams{});
  (void)nm.search(p.root, SearchBudget::capped(5000));
  const std::uint64_t b0 = g_allocations.load();
  const auto rn = nm.search(p.root, SearchBudget::capped(20000));
  fmt::print("| heap allocations per Negamax node after warm-up | {:.4f} ({} in all) |\n",
             static_cast<double>(g_allocations.load() - b0) / static_cast<double>(std::max<std::uint64_t>(1, rn.stats.nodes)),
             g_allocations.load() - b0);
}

void negamax_section(Problem& small, Problem& mid) {
  using NM = search::Negamax<model::RtsGame>;
  // Nodes/s.
  {
    std::vector<double> rate;
    for (int r = 0; r < g_rounds; ++r) {
      NM nm(*mid.game, search::NegamaxParams{});
      const auto res = nm.search(mid.root, SearchBudget::millis(g_slice_ms / 3));
      rate.push_back(static_cast<double>(res.stats.nodes) / (res.stats.elapsed_us / 1e6));
    }
    fmt::print("| Negamax nodes/s ({}) | {:.0f} |\n", mid.name, median(rate));
  }
  // Nodes to complete depth d: plain alpha-beta vs TT + ordering; ID overhead.
  for (Problem* p : {&small, &mid}) {
    for (int d : {2, 3, 4}) {
      search::NegamaxParams plain;
      plain.use_tt = false;
      plain.iterative_deepening = false;
      plain.max_depth = d;
      search::NegamaxParams single = plain;
      single.use_tt = true;
      search::NegamaxParams id = single;
      id.iterative_deepening = true;
      NM a(*p->game, plain), b(*p->game, single), c(*p->game, id);
      const auto ra = a.search(p->root, SearchBudget::capped(20'000'000));
      const auto rb = b.search(p->root, SearchBudget::capped(20'000'000));
      const auto rc = c.search(p->root, SearchBudget::capped(20'000'000));
      fmt::print("| Negamax depth {} ({}): nodes plain αβ / with TT / ID+TT; TT saving; ID overhead (target ≤ 1.3) | {} / {} / {}; "
                 "{:.2f}×; {:.2f} |\n",
                 d, p->name, ra.stats.nodes, rb.stats.nodes, rc.stats.nodes,
                 static_cast<double>(ra.stats.nodes) / static_cast<double>(rb.stats.nodes),
                 static_cast<double>(rc.stats.nodes) / static_cast<double>(rb.stats.nodes));
    }
  }
  // Depth reached by time.
  for (Problem* p : {&small, &mid}) {
    std::string row;
    for (double ms : {1.0, 10.0, 50.0}) {
      std::vector<double> depth;
      for (int r = 0; r < 5; ++r) {
        NM nm(*p->game, search::NegamaxParams{});
        depth.push_back(nm.search(p->root, SearchBudget::millis(ms)).depth);
      }
      row += fmt::format("{}{} ms: {:.0f}", row.empty() ? "" : ", ", ms, median(depth));
    }
    fmt::print("| Negamax depth reached (median of 5) ({}) | {} |\n", p->name, row);
  }
}

}  // namespace
}  // namespace staralgo::bench

int main(int argc, char** argv) {
  using namespace staralgo::bench;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) g_rounds = 3, g_slice_ms = 100, g_deadline_calls = 300;
    else if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) g_rounds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--deadline-only")) g_deadline_only = true;
  }
  try {
    Problem& small = small_problem();
    Problem& mid = mid_problem();
    fmt::print("| measure | value |\n|---|---|\n");
    fmt::print("| machine | {} hardware threads; {} rounds of {} ms |\n", std::thread::hardware_concurrency(), g_rounds, g_slice_ms);
    if (g_deadline_only) {  // the stopper's before/after comparison (docs/benchmarks.md)
      deadline_section(mid, 1, false);
      deadline_section(mid, 1, true);
      return 0;
    }
    parallel_section(mid);
    per_call_section(mid);
    first_call_section(mid);
    deadline_section(mid, 1, false);
    deadline_section(mid, 10, false);
    deadline_section(mid, 1, true);
    allocation_section(mid);
    negamax_section(small, mid);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "staralgo_search_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
