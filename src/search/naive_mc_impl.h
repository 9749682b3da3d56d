// NaiveMC implementation (see include/staralgo/search/naive_mc.h). A template over the game,
// instantiated for the StarCraft model in the planner layer (src/planner/search_instances.cpp)
// and for the toy game in tests. No allocation, no locks and no exceptions inside search().
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "staralgo/core/clock.h"
#include "staralgo/core/rng.h"
#include "staralgo/search/game.h"
#include "staralgo/search/naive_mc.h"
#include "staralgo/search/search_steps.h"
#include "staralgo/search/stopper.h"

namespace staralgo::search {

template <class G>
struct NaiveMc<G>::Impl {
  using State = typename G::State;
  using Moves = typename G::Moves;
  using Move = typename G::Move;
  using Result = NaiveMcResult<G>;
  static constexpr int kLevels = Result::kMaxLine;
  static constexpr int kArms = Result::kMaxArms;

  // One decision's bandit: statistics per choice, by the choice's meaning (its hash).
  struct Local {
    std::uint64_t hash[kArms];
    double sum[kArms];
    std::uint64_t n[kArms];
    int size = 0;
    int find(std::uint64_t h) const noexcept {
      for (int a = 0; a < size; ++a)
        if (hash[a] == h) return a;
      return -1;
    }
  };
  // One joint action's statistics, in an open-addressing table keyed by the hash of its moves.
  struct Joint {
    std::uint64_t key = 0;  // 0: empty
    double sum = 0, sq = 0;
    std::uint64_t n = 0;
    int length = 0;
    int ordinal = 0;  // its place in `slots`, and its moves in `lines`
  };

  const G& game;
  const NaiveMcParams& p;
  Rng rng;
  State state;
  Moves moves;
  Local local[kLevels];
  std::vector<Joint> joints;  // a power of two >= 2 * max_joint
  std::vector<std::uint32_t> slots;  // the slots in use, in the order they were taken (the incumbent first)
  std::vector<Move> lines;           // the k-th joint action taken's moves at [k * kLevels, ...)
  std::uint64_t mask = 0;
  int used = 0;
  std::uint64_t searches = 0;

  Impl(const G& g, const NaiveMcParams& params) : game(g), p(params) {
    std::size_t size = 2;
    while (size < 2 * static_cast<std::size_t>(p.max_joint)) size <<= 1;
    joints.resize(size);
    slots.resize(static_cast<std::size_t>(p.max_joint));
    lines.resize(static_cast<std::size_t>(p.max_joint) * kLevels);
    mask = size - 1;
  }

  // The slot of `key` (its entry, or the empty slot where it would go; -1 when full).
  std::int64_t slot(std::uint64_t key) const noexcept {
    std::uint64_t i = (key * 0x9E3779B97F4A7C15ull) & mask;
    for (std::uint64_t probe = 0; probe <= mask; ++probe, i = (i + 1) & mask)
      if (joints[i].key == key || joints[i].key == 0) return static_cast<std::int64_t>(i);
    return -1;
  }

  const Move* line_of(const Joint& j) const noexcept { return lines.data() + static_cast<std::size_t>(j.ordinal) * kLevels; }
  static double mean_of(const Joint& j) noexcept { return j.n ? j.sum / static_cast<double>(j.n) : 0.0; }
  static double stddev_of(const Joint& j) noexcept {
    if (j.n < 2) return 1.0;
    const double n = static_cast<double>(j.n), m = j.sum / n;
    return std::sqrt(std::max(0.0, (j.sq - n * m * m) / (n - 1)));
  }

  // A decision's choice from its bandit: uniform with probability epsilon_local, else a choice
  // never tried, else the best mean for `mover`.
  void local_pick(int level, Player mover, Move& out) noexcept {
    const std::uint64_t n = game.move_count(moves);
    if (rng.uniform() < p.epsilon_local) {
      game.decode(moves, rng.below(static_cast<std::uint32_t>(std::min<std::uint64_t>(n, 0xFFFFFFFFu))), out);
      return;
    }
    const Local& L = local[level];
    const std::uint64_t tracked = std::min<std::uint64_t>(n, kArms);
    double best = -1e300;
    std::uint64_t best_i = 0;
    int untried = 0;
    Move mv;
    for (std::uint64_t i = 0; i < tracked; ++i) {
      game.decode(moves, i, mv);
      const int a = L.find(game.move_hash(mv));
      if (a < 0 || L.n[a] == 0) {
        // Untried choices first, one of them uniformly (reservoir sampling).
        if (rng.below(static_cast<std::uint32_t>(++untried)) == 0) best_i = i;
        continue;
      }
      if (untried) continue;
      double m = L.sum[a] / static_cast<double>(L.n[a]);
      if (mover == Player::kMin) m = -m;
      if (m > best) best = m, best_i = i;
    }
    game.decode(moves, best_i, out);
  }

  // The best joint action so far by mean (exploitation), or -1.
  std::int64_t best_joint(Player mover) const noexcept {
    std::int64_t best = -1;
    double best_mean = -1e300;
    for (int k = 0; k < used; ++k) {
      const std::uint32_t i = slots[static_cast<std::size_t>(k)];
      double m = mean_of(joints[i]);
      if (mover == Player::kMin) m = -m;
      if (m > best_mean) best_mean = m, best = static_cast<std::int64_t>(i);
    }
    return best;
  }

  // Plays the root player's decisions at the root frame (the incumbent, a replayed joint action
  // or the local bandits' draws), then a playout. Returns false when the deadline cut it short.
  enum class Mode { kIncumbent, kExplore, kExploit };
  bool iterate(const State& root, Player mover, Frame root_frame, Frame limit, Mode mode, std::int64_t replay, Stopper& stop,
               Move* line, int& length, double& value) noexcept {
    state = root;
    length = 0;
    for (; length < kLevels; ++length) {
      if (game.terminal(state) || game.frame(state) != root_frame || game.to_move(state) != mover) break;
      game.moves(state, mover, moves);
      const std::uint64_t n = game.move_count(moves);
      if (n == 0) break;
      Move& mv = line[length];
      bool done = false;
      if (n == 1) {
        game.decode(moves, 0, mv);
        done = true;
      } else if (mode == Mode::kIncumbent) {
        game.most_probable(state, moves, mv);
        done = true;
      } else if (mode == Mode::kExploit && replay >= 0 && length < joints[static_cast<std::size_t>(replay)].length) {
        // The replayed joint action's move here, if this decision still offers it.
        const std::uint64_t want = game.move_hash(line_of(joints[static_cast<std::size_t>(replay)])[length]);
        for (std::uint64_t i = 0; i < n && !done; ++i) {
          game.decode(moves, i, mv);
          done = game.move_hash(mv) == want;
        }
      }
      if (!done) local_pick(length, mover, mv);
      game.apply(state, moves, mv);
    }
    // The playout: the game's policy for both sides up to the horizon.
    Move scratch;
    if (!play_out(game, state, moves, scratch, rng, limit, true, [&] { return stop.check(true); })) return false;
    value = discounted_value(game, state, root_frame, p.discount_per_10_frames);
    return true;
  }

  void record(const Move* line, int length, double value) noexcept {
    std::uint64_t key = 0x51ED27A3ull;
    for (int l = 0; l < length; ++l) {
      const std::uint64_t h = game.move_hash(line[l]);
      key = (key ^ h) * 0x100000001B3ull + static_cast<std::uint64_t>(l);
      Local& L = local[l];
      int a = L.find(h);
      if (a < 0 && L.size < kArms) {
        a = L.size++;
        L.hash[a] = h;
        L.sum[a] = 0;
        L.n[a] = 0;
      }
      if (a >= 0) L.sum[a] += value, ++L.n[a];
    }
    if (key == 0) key = 1;
    const std::int64_t i = slot(key);
    if (i < 0) return;
    Joint& j = joints[static_cast<std::size_t>(i)];
    if (j.key == 0) {
      if (used >= p.max_joint) return;  // full: the joint action is not recorded
      j = Joint{key, 0, 0, 0, length, used};
      slots[static_cast<std::size_t>(used++)] = static_cast<std::uint32_t>(i);
      std::copy(line, line + length, lines.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(j.ordinal) * kLevels));
    }
    j.sum += value;
    j.sq += value * value;
    ++j.n;
  }

  void reset() noexcept {
    for (int k = 0; k < used; ++k) joints[slots[static_cast<std::size_t>(k)]].key = 0;
    for (auto& L : local) L.size = 0;
    used = 0;
  }
};

template <class G>
NaiveMc<G>::NaiveMc(const G& game, NaiveMcParams params) : game_(&game), params_(params) {
  params_.validate();
  impl_ = std::make_unique<Impl>(*game_, params_);
}

template <class G>
NaiveMc<G>::~NaiveMc() = default;

template <class G>
NaiveMcResult<G> NaiveMc<G>::search(const typename G::State& root_state, const SearchBudget& budget) noexcept {
  Impl& im = *impl_;
  const G& game = *game_;
  const Stopwatch clock;
  NaiveMcResult<G> result;
  Stopper stop;
  stop.start(budget);
  typename G::State root = root_state;
  const Frame start = game.frame(root);
  const Frame limit = frame_add(start, params_.horizon_frames);
  bool forced = false;
  const Player mover = prepare_root(game, root, result.root_moves, result.line[0], limit, forced);
  if (mover == Player::kNone || forced) {
    result.has_move = forced;
    result.line_length = forced ? 1 : 0;
    result.stats.elapsed_us = clock.elapsed_us();
    return result;
  }
  const Frame root_frame = game.frame(root);
  im.reset();
  im.rng.reseed(params_.seed + im.searches++ * 0x9E3779B97F4A7C15ull, 0);
  typename G::Move line[Impl::kLevels];
  int length = 0;
  std::uint64_t iterations = 0;
  while (!stop.check(true) && !Stopper::reached(iterations, budget.iterations)) {
    typename Impl::Mode mode = Impl::Mode::kIncumbent;
    std::int64_t replay = -1;
    if (iterations > 0) {
      replay = im.rng.uniform() < params_.explore ? -1 : im.best_joint(mover);
      mode = replay >= 0 ? Impl::Mode::kExploit : Impl::Mode::kExplore;
    }
    double value = 0;
    if (!im.iterate(root, mover, root_frame, limit, mode, replay, stop, line, length, value)) {
      result.stats.aborted_iteration = true;
      break;
    }
    im.record(line, length, value);
    ++iterations;
  }
  // The choice: the joint action tried most (ties: the better mean).
  std::int64_t best = -1;
  for (int k = 0; k < im.used; ++k) {
    const std::size_t i = im.slots[static_cast<std::size_t>(k)];
    const auto& j = im.joints[i];
    if (best < 0) {
      best = static_cast<std::int64_t>(i);
      continue;
    }
    const auto& b = im.joints[static_cast<std::size_t>(best)];
    const double mj = Impl::mean_of(j) * (mover == Player::kMin ? -1 : 1), mb = Impl::mean_of(b) * (mover == Player::kMin ? -1 : 1);
    if (j.n > b.n || (j.n == b.n && mj > mb)) best = static_cast<std::int64_t>(i);
  }
  if (best >= 0) {
    const auto& b = im.joints[static_cast<std::size_t>(best)];
    std::copy(im.line_of(b), im.line_of(b) + b.length, result.line);
    result.line_length = b.length;
    result.value = Impl::mean_of(b);
    result.visits = b.n;
    result.stddev = Impl::stddev_of(b);
  } else {
    game.most_probable(root, result.root_moves, result.line[0]);  // no iteration finished in time
    result.line_length = 1;
  }
  if (im.used > 0) {
    // The first joint action taken is the incumbent's (iteration 0 plays it).
    const auto& c = im.joints[im.slots[0]];
    std::copy(im.line_of(c), im.line_of(c) + c.length, result.incumbent);
    result.incumbent_length = c.length;
    result.incumbent_mean = Impl::mean_of(c);
    result.incumbent_visits = c.n;
    result.incumbent_stddev = Impl::stddev_of(c);
  }
  const auto& L = im.local[0];
  for (int a = 0; a < L.size && result.n_first_arms < NaiveMcResult<G>::kMaxArms; ++a)
    result.first_arms[result.n_first_arms++] = {L.hash[a], L.n[a], L.n[a] ? L.sum[a] / static_cast<double>(L.n[a]) : 0.0};
  result.has_move = true;
  result.joint_actions = im.used;
  result.stats.iterations = iterations;
  result.stats.playouts = iterations;
  result.stats.nodes = static_cast<std::uint64_t>(im.used);
  result.stats.worker_iterations.assign(1, iterations);
  result.stats.elapsed_us = clock.elapsed_us();
  return result;
}

}  // namespace staralgo::search
