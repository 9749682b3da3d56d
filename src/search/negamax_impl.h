// Negamax / ABCD implementation (see include/staralgo/search/negamax.h). A template over the
// game, instantiated for the StarCraft model in the planner layer and for the toy game in tests.
// Per-depth frames (state, choices, candidates) are allocated once per search object, so the
// recursion allocates nothing and needs little stack.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "staralgo/core/clock.h"
#include "staralgo/core/rng.h"
#include "staralgo/search/game.h"
#include "staralgo/search/negamax.h"
#include "staralgo/search/search_steps.h"
#include "staralgo/search/stopper.h"

namespace staralgo::search {

/// A transposition-table entry: 16 bytes.
struct TtEntry {
  std::uint64_t key = 0;
  float value = 0;
  std::int8_t depth = -1;
  std::uint8_t bound = 0;  // 0 exact, 1 lower, 2 upper
  std::uint8_t move = 0xFF;
  std::uint8_t generation = 0;
};
static_assert(sizeof(TtEntry) == 16, "TT entries must stay 16 bytes");

template <class G>
struct Negamax<G>::Impl {
  static constexpr int kMaxChildren = 32;
  using State = typename G::State;
  using Moves = typename G::Moves;
  using Move = typename G::Move;

  struct Level {
    State state;
    Moves moves;
    Move cand[kMaxChildren];
    std::uint64_t cand_hash[kMaxChildren];
    int n = 0;
  };

  const G& game;
  const NegamaxParams& p;
  std::vector<std::unique_ptr<Level>> levels;
  std::vector<TtEntry> tt;
  std::uint8_t generation = 0;
  Move scratch_move{};

  // Per search.
  Stopper stopper;
  Frame root_frame = 0, limit = 0;
  std::uint64_t nodes = 0, tt_hits = 0;
  bool cut_by_depth = false;

  Impl(const G& g, const NegamaxParams& params) : game(g), p(params) {
    levels.resize(static_cast<std::size_t>(p.max_depth) + 2);
    for (auto& l : levels) l = std::make_unique<Level>();
    if (p.use_tt) tt.resize(std::size_t{1} << p.tt_bits);
  }

  // One search thread: it keeps the time itself; the node cap counts visited nodes.
  bool out_of_budget() noexcept {
    if (Stopper::reached(nodes, stopper.budget().iterations)) stopper.stop();
    return stopper.poll();
  }

  double leaf_value(State& s, Level& scratch) noexcept {
    if (p.playout_frames > 0 && !game.terminal(s)) {
      const Frame end = std::min(limit, frame_add(game.frame(s), p.playout_frames));
      for (int guard = 0; guard < 100000 && !game.terminal(s) && game.frame(s) < end; ++guard) {
        const Player q = game.to_move(s);
        if (q == Player::kNone) {
          game.advance(s, end);
          continue;
        }
        game.moves(s, q, scratch.moves);
        game.most_probable(s, scratch.moves, scratch_move);
        game.apply(s, scratch.moves, scratch_move);
      }
    }
    return discounted_value(game, s, root_frame, p.discount_per_10_frames);
  }

  // blind_opponent: the opponent decides at the root's frame (its policy's move only).
  bool blind_node(const State& s, Player q) const noexcept {
    return p.blind_opponent && q == Player::kMin && game.frame(s) == root_frame;
  }

  // The deterministic candidate list of level `l`'s state (mover q).
  void candidates(Level& L, Player q) noexcept {
    game.moves(L.state, q, L.moves);
    if (blind_node(L.state, q) && game.move_count(L.moves) > 0) {
      Rng rng(p.seed ^ game.state_hash(L.state));
      game.sample_policy(L.state, L.moves, rng, L.cand[0]);
      L.cand_hash[0] = game.move_hash(L.cand[0]);
      L.n = 1;
      return;
    }
    const std::uint64_t total = game.move_count(L.moves);
    const int k = std::min(p.max_children, kMaxChildren);
    L.n = 0;
    if (total <= static_cast<std::uint64_t>(k)) {
      // The most probable move first (for a squad, the script it follows): a tie goes to the
      // first candidate searched, so where no option is better the plan is kept rather than
      // switched to whichever option happens to come first.
      game.most_probable(L.state, L.moves, L.cand[0]);
      L.cand_hash[0] = game.move_hash(L.cand[0]);
      L.n = 1;
      for (std::uint64_t i = 0; i < total && L.n < kMaxChildren; ++i) {
        game.decode(L.moves, i, L.cand[L.n]);
        L.cand_hash[L.n] = game.move_hash(L.cand[L.n]);
        if (L.cand_hash[L.n] != L.cand_hash[0]) ++L.n;
      }
      return;
    }
    Rng rng(p.seed ^ game.state_hash(L.state));
    game.most_probable(L.state, L.moves, L.cand[0]);
    L.cand_hash[0] = game.move_hash(L.cand[0]);
    L.n = 1;
    for (int attempt = 0; attempt < 8 * k && L.n < k; ++attempt) {
      Move& m = L.cand[L.n];
      if (attempt < 6 * k) game.sample_policy(L.state, L.moves, rng, m);
      else game.sample_uniform(L.moves, rng, m);
      const std::uint64_t h = game.move_hash(m);
      bool dup = false;
      for (int i = 0; i < L.n && !dup; ++i) dup = L.cand_hash[i] == h;
      if (!dup) L.cand_hash[L.n++] = h;
    }
  }

  TtEntry* probe(std::uint64_t key) noexcept { return tt.empty() ? nullptr : &tt[key & (tt.size() - 1)]; }

  // Minimax value (kMax's view) of levels[level].state, searched `depth` more decisions.
  // `best_index` receives the best candidate's index at this level (root use).
  double alphabeta(int level, int depth, double alpha, double beta, int* best_index) noexcept {
    ++nodes;
    Level& L = *levels[level];
    State& s = L.state;
    if (game.terminal(s) || game.frame(s) >= limit) return leaf_value(s, *levels[level + 1]);
    if (depth == 0) {
      cut_by_depth = true;
      return leaf_value(s, *levels[level + 1]);
    }
    if (out_of_budget()) return 0;
    const Player q = game.to_move(s);
    const double alpha0 = alpha, beta0 = beta;
    std::uint64_t key = 0;
    int tt_move = -1;
    if (p.use_tt) {
      // A blind node has other children than the same state searched in full (a later
      // search, whose root is past this frame): its own key.
      key = game.state_hash(s) ^ (static_cast<std::uint64_t>(q) << 62) ^ (blind_node(s, q) ? 0x5bd1e995u : 0u);
      TtEntry* e = probe(key);
      if (e && e->key == key && e->depth >= 0) {
        tt_move = e->move == 0xFF ? -1 : e->move;
        // Cutoffs only from the same remaining depth: the value stays the fixed-depth value.
        if (e->depth == depth && level > 0) {
          const double v = static_cast<double>(e->value);  // the table stores floats
          if (e->bound == 0 || (e->bound == 1 && v >= beta) || (e->bound == 2 && v <= alpha)) {
            ++tt_hits;
            if (e->bound == 0 || p.alpha_beta) return v;
          }
        }
      }
    }
    candidates(L, q);
    int order[kMaxChildren] = {0};
    int no = 0;
    if (tt_move >= 0 && tt_move < L.n) order[no++] = tt_move;
    for (int i = 0; i < L.n; ++i)
      if (i != tt_move) order[no++] = i;
    const bool maxing = q == Player::kMax;
    double best = maxing ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    int best_i = order[0];
    Level& C = *levels[level + 1];
    for (int k = 0; k < no; ++k) {
      const int i = order[k];
      C.state = s;
      game.apply(C.state, L.moves, L.cand[i]);
      search::settle(game, C.state, C.moves, scratch_move, limit);
      const double v = alphabeta(level + 1, depth - 1, alpha, beta, nullptr);
      if (stopper.stopped()) {
        if (best_index && k > 0) *best_index = best_i;  // the partial result, for the root
        return best;
      }
      if (maxing ? v > best : v < best) {
        best = v;
        best_i = i;
        if (best_index) *best_index = best_i;
      }
      if (maxing) alpha = std::max(alpha, v);
      else beta = std::min(beta, v);
      if (p.alpha_beta && alpha >= beta) break;
    }
    if (best_index) *best_index = best_i;
    if (p.use_tt) {
      TtEntry* e = probe(key);
      if (e && (e->generation != generation || depth >= e->depth || e->key == key)) {
        e->key = key;
        e->value = static_cast<float>(best);
        e->depth = static_cast<std::int8_t>(std::min(depth, 127));
        e->bound = best <= alpha0 ? 2 : (best >= beta0 ? 1 : 0);
        e->move = static_cast<std::uint8_t>(best_i);
        e->generation = generation;
      }
    }
    return best;
  }
};

template <class G>
Negamax<G>::Negamax(const G& game, NegamaxParams params) : game_(&game), params_(params) {
  params_.validate();
  impl_ = std::make_unique<Impl>(*game_, params_);
}

template <class G>
Negamax<G>::~Negamax() = default;

template <class G>
void Negamax<G>::set_blind_opponent(bool on) noexcept {
  params_.blind_opponent = on;
}

template <class G>
NegamaxResult<G> Negamax<G>::search(const typename G::State& root, const SearchBudget& budget) noexcept {
  Impl& im = *impl_;
  const G& game = *game_;
  const Stopwatch clock;
  NegamaxResult<G> result;
  im.stopper.start(budget);
  im.nodes = im.tt_hits = 0;
  ++im.generation;
  im.root_frame = game.frame(root);
  im.limit = frame_add(im.root_frame, params_.horizon_frames);
  auto& L0 = *im.levels[0];
  L0.state = root;
  bool forced = false;
  const Player q = prepare_root(game, L0.state, result.root_moves, result.move, im.limit, forced);
  result.has_move = forced;
  if (q != Player::kNone && !forced) {
    const int first = params_.iterative_deepening ? 1 : params_.max_depth;
    for (int d = first; d <= params_.max_depth; ++d) {
      im.cut_by_depth = false;
      int best = -1;
      L0.state = root;
      if (game.to_move(L0.state) == Player::kNone) game.advance(L0.state, im.limit);
      const double v = im.alphabeta(0, d, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), &best);
      if (im.stopper.stopped()) {
        // The depth in progress counts once its principal move was searched and beaten.
        if (best >= 0 && result.has_move && im.levels[0]->cand_hash[best] != game.move_hash(result.move)) {
          result.move = im.levels[0]->cand[best];
        } else if (!result.has_move && best >= 0) {
          result.move = im.levels[0]->cand[best];
          result.has_move = true;
        }
        break;
      }
      result.move = im.levels[0]->cand[best];
      result.has_move = true;
      result.value = v;
      result.depth = d;
      if (!im.cut_by_depth) break;  // the whole tree fits: deeper iterations change nothing
    }
    if (!result.has_move) {
      game.most_probable(L0.state, result.root_moves, result.move);  // stopped before depth 1 ended
      result.has_move = true;
    }
  }
  result.stats.iterations = im.nodes;
  result.stats.nodes = im.nodes;
  result.stats.tt_hits = im.tt_hits;
  result.stats.max_depth = result.depth;
  result.stats.elapsed_us = clock.elapsed_us();
  result.stats.arena_bytes = im.tt.size() * sizeof(TtEntry);
  return result;
}

}  // namespace staralgo::search
