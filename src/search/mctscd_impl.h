// MCTSCD implementation (see include/staralgo/search/mctscd.h). A template over the game,
// instantiated for the StarCraft model in the planner layer (src/planner/search_instances.cpp)
// and for the toy game in tests. No allocation, no locks and no exceptions inside search() once
// the arenas are warm.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "staralgo/core/clock.h"
#include "staralgo/core/rng.h"
#include "staralgo/search/game.h"
#include "staralgo/search/mctscd.h"
#include "staralgo/search/search_steps.h"
#include "staralgo/search/stopper.h"
#include "staralgo/search/node.h"

namespace staralgo::search {

namespace detail {
template <class G>
struct SummaryOf {
  struct type {};  // the game keeps no choice summary
};
template <class G>
  requires HasChoiceSummary<G>
struct SummaryOf<G> {
  using type = typename G::ChoiceSummary;
};
}  // namespace detail

template <class G>
struct Mctscd<G>::Impl {
  static constexpr int kMaxWorkers = 16;
  static constexpr int kMaxPath = 256;
  using State = typename G::State;
  using Moves = typename G::Moves;
  using Move = typename G::Move;
  using Summary = typename detail::SummaryOf<G>::type;
  static constexpr bool kSummaries = HasChoiceSummary<G>;
  static constexpr std::size_t kSummaryBytes = kSummaries ? sizeof(Summary) : 0;

  struct Worker {
    Rng rng;
    Rng playout_rng;  ///< common_random: reseeded per playout from the leaf's depth and visits
    std::uint64_t salt = 0;  ///< common_random: this search's and worker's share of the seed
    State state, scratch;
    Moves moves;
    Move move;
    Summary summary;
    std::uint32_t path[kMaxPath];
    /// simultaneous_opponent: the shared-statistics key of the opponent's choice at path[i]
    /// (0: the node is not one of the opponent's decisions at the root's frame).
    std::uint64_t sim_key[kMaxPath];
    std::uint64_t iterations = 0, playouts = 0;
    Frame limit = 0;  ///< playouts and expansions stop at this frame (the root's plus its tree's horizon)
    int max_depth = 0;
    bool capped = false, aborted = false;
  };

  const G& game;
  const MctscdParams& params;
  std::vector<std::unique_ptr<NodePool>> pools;
  std::vector<std::unique_ptr<Worker>> workers;
  // Root mode: roots[w] is worker w's tree; tree mode: roots[0] is the shared tree.
  std::uint32_t roots[kMaxWorkers];
  int tree_workers = 0;  // workers of the trees in `roots` (0: no tree)
  Frame trees_born = 0;  // the root frame the trees in `roots` were first built at
  Frame trees_frame = 0;  // the root frame their searches run from (reuse_frozen keeps it)
  // Horizon deepening, per tree (a tree of one worker in root mode, so no sharing): its horizon
  // in frames past its root, the iterations it ran at that horizon, and whether it has been
  // tested (then it keeps its horizon, also when reused by a later search).
  Frame tree_horizon[kMaxWorkers];
  std::uint64_t tree_phase[kMaxWorkers];
  bool tree_settled[kMaxWorkers];
  ParallelMode trees_mode = ParallelMode::kRoot;  // parallel mode the trees were built in

  // Per-search shared state.
  Stopper stopper;  // worker 0 keeps the time
  Frame root_frame = 0, limit_frame = 0;
  Frame quiet_limit = 0;   // quiet extension: no playout runs past this frame
  double root_value = 0;   // quiet extension: the root's undiscounted value
  int n_workers = 1;
  std::uint64_t searches = 0;  // calls so far: successive searches draw fresh random streams
  int last_trees = 0;  // trees of the last search (0: none to read)

  // simultaneous_opponent: statistics of the opponent's choices at the root's frame, shared by
  // every line of our choices there (an open-addressed table, cleared at each search; lock-free:
  // a key is claimed by compare-exchange, counts are relaxed atomics as in the nodes).
  struct SimEntry {
    std::atomic<std::uint64_t> key{0};
    std::atomic<std::uint32_t> visits{0};
    std::atomic<double> value_sum{0.0};
  };
  static constexpr int kSimBits = 12;
  std::unique_ptr<SimEntry[]> sim;

  void clear_sim() noexcept {
    for (std::size_t i = 0; i < (std::size_t{1} << kSimBits); ++i) {
      sim[i].key.store(0, std::memory_order_relaxed);
      sim[i].visits.store(0, std::memory_order_relaxed);
      sim[i].value_sum.store(0.0, std::memory_order_relaxed);
    }
  }
  static std::uint64_t sim_mix(std::uint64_t ctx, std::uint64_t h) noexcept {
    std::uint64_t x = (ctx ^ h) * 0x9E3779B97F4A7C15ull;
    return (x ^ (x >> 31)) | 1;  // 0 means "no entry"
  }
  SimEntry* sim_find(std::uint64_t key, bool insert) noexcept {
    constexpr std::uint64_t mask = (std::uint64_t{1} << kSimBits) - 1;
    std::uint64_t i = (key * 0xD6E8FEB86659FD93ull) >> (64 - kSimBits);
    for (int probe = 0; probe < 32; ++probe, i = (i + 1) & mask) {
      SimEntry& e = sim[i];
      std::uint64_t k = e.key.load(std::memory_order_acquire);
      if (k == key) return &e;
      if (k != 0) continue;
      if (!insert) return nullptr;
      if (e.key.compare_exchange_strong(k, key, std::memory_order_acq_rel) || k == key) return &e;
    }
    return nullptr;  // full around this key: the choice is made without shared statistics
  }

  Impl(const G& g, const MctscdParams& p) : game(g), params(p) {
    for (int w = 0; w < kMaxWorkers; ++w) roots[w] = kNullNode;
    reset_horizons();
  }

  void reset_horizons() noexcept {
    for (int t = 0; t < kMaxWorkers; ++t) tree_horizon[t] = params.horizon_frames, tree_phase[t] = 0, tree_settled[t] = false;
  }

  static constexpr std::uint32_t kIndexMask = (1u << NodePool::kWorkerShift) - 1;
  NodePool& pool_of(std::uint32_t h) noexcept { return *pools[h >> NodePool::kWorkerShift]; }
  Node& node(std::uint32_t h) noexcept { return pool_of(h).node(h & kIndexMask); }
  NodeData& data(std::uint32_t h) noexcept { return pool_of(h).data(h & kIndexMask); }

  void ensure_workers(int n) {
    while (static_cast<int>(pools.size()) < n) pools.push_back(std::make_unique<NodePool>(static_cast<int>(pools.size())));
    while (static_cast<int>(workers.size()) < n) workers.push_back(std::make_unique<Worker>());
  }

  void reset_trees() noexcept {
    for (auto& p : pools) p->reset();
    for (int w = 0; w < kMaxWorkers; ++w) roots[w] = kNullNode;
    reset_horizons();
    tree_workers = 0;
  }

  std::uint32_t make_node(int w, const State& s, const Move* mv, Player player, int depth) noexcept {
    const std::size_t ms = mv ? game.move_bytes(*mv) : 0, ss = game.state_bytes(s);
    NodeData* d = nullptr;
    const std::uint32_t h = pools[w]->allocate(ms + ss + kSummaryBytes, d);
    if (h == kNullNode) return kNullNode;
    auto* bytes = const_cast<unsigned char*>(d->bytes);
    if (mv) {
      game.store_move(*mv, bytes);
      d->move_hash = game.move_hash(*mv);
    }
    game.store_state(s, bytes + ms);
    d->move_size = static_cast<std::uint16_t>(ms);
    d->state_size = static_cast<std::uint32_t>(ss);
    Node& n = node(h);
    n.player = player;
    n.depth = static_cast<std::uint8_t>(std::min(depth, 255));
    return h;
  }

  std::uint32_t find_child(std::uint32_t parent, std::uint64_t hash) noexcept {
    for (std::uint32_t c = node(parent).first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling)
      if (data(c).move_hash == hash) return c;
    return kNullNode;
  }

  // Creates the child for ws.move (the parent's state is in ws.state, its choices in ws.moves)
  // and publishes it without duplicates; returns the child (existing or new), or kNullNode when
  // the arena is full.
  std::uint32_t expand(int w, std::uint32_t parent, Worker& ws) noexcept {
    const std::uint64_t hash = game.move_hash(ws.move);
    Node& parent_node = node(parent);
    // The list as scanned here is the one the publication below must find unchanged: another
    // worker may publish the same move while this one builds its state, and a head read after
    // that would let both children stand (duplicates split the move's visits between them).
    std::uint32_t head = parent_node.first_child.load(std::memory_order_acquire);
    for (std::uint32_t c = head; c != kNullNode; c = node(c).next_sibling)
      if (data(c).move_hash == hash) return c;
    ws.scratch = ws.state;
    game.apply(ws.scratch, ws.moves, ws.move);
    const Move keep = ws.move;
    const Player p = search::settle(game, ws.scratch, ws.moves, ws.move, ws.limit);  // the parent's choices are not needed again
    ws.move = keep;
    const std::uint32_t h = make_node(w, ws.scratch, &keep, p, node(parent).depth + 1);
    if (h == kNullNode) {
      ws.capped = true;
      return kNullNode;
    }
    for (;;) {
      node(h).next_sibling = head;
      if (parent_node.first_child.compare_exchange_weak(head, h, std::memory_order_release, std::memory_order_acquire)) break;
      // Someone published first: use theirs if it is the same move (our arena slot is wasted).
      for (std::uint32_t c = head; c != kNullNode; c = node(c).next_sibling)
        if (data(c).move_hash == hash) return c;
    }
    parent_node.n_children.fetch_add(1, std::memory_order_relaxed);
    return h;
  }

  // Mean for the player deciding at the parent; in-flight virtual losses count as losses. With
  // minimax backups, blended with the child's minimax.
  double mean_for(const Node& c, Player mover) const noexcept {
    const double n = c.visits.load(std::memory_order_relaxed), vl = c.vloss.load(std::memory_order_relaxed);
    if (n + vl <= 0) return 0.0;
    double v = c.value_sum.load(std::memory_order_relaxed);
    if (mover == Player::kMin) v = -v;
    const double mean = (v - vl) / (n + vl);
    if (params.minimax_weight <= 0 || n <= 0) return mean;
    double mm = static_cast<double>(c.minimax.load(std::memory_order_relaxed));
    if (mover == Player::kMin) mm = -mm;
    return (1 - params.minimax_weight) * mean + params.minimax_weight * mm;
  }

  // Minimax backups: node `h` (just backed up) takes the max (kMax decides) or min (kMin) of
  // its children's minimax over those with minimax_visits, else its own mean; with
  // minimax_min_only a kMax node takes their visit-weighted mean.
  // `mean_node`: the opponent decides here without seeing our choices (simultaneous_opponent), so
  // its children count by their visits, not by the best of them for it.
  void back_up_minimax(std::uint32_t h, bool mean_node = false) noexcept {
    Node& n = node(h);
    const double visits = n.visits.load(std::memory_order_relaxed);
    double mm = visits > 0 ? n.value_sum.load(std::memory_order_relaxed) / visits : 0.0;
    if (mean_node || (n.player == Player::kMax && params.minimax_min_only)) {
      double sum = 0, weight = 0;
      for (std::uint32_t c = n.first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling) {
        const Node& cn = node(c);
        const double cv = cn.visits.load(std::memory_order_relaxed);
        sum += cv * static_cast<double>(cn.minimax.load(std::memory_order_relaxed));
        weight += cv;
      }
      if (weight > 0) mm = sum / weight;
    } else if (n.player != Player::kNone) {
      const bool maximise = n.player == Player::kMax;
      bool any = false;
      double best = 0;
      for (std::uint32_t c = n.first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling) {
        const Node& cn = node(c);
        if (cn.visits.load(std::memory_order_relaxed) < static_cast<std::uint32_t>(params.minimax_visits)) continue;
        const double v = static_cast<double>(cn.minimax.load(std::memory_order_relaxed));
        if (!any || (maximise ? v > best : v < best)) best = v;
        any = true;
      }
      if (any) mm = best;
    }
    n.minimax.store(static_cast<float>(mm), std::memory_order_relaxed);
  }

  std::uint32_t best_child(std::uint32_t parent, bool ucb) noexcept {
    const Node& p = node(parent);
    const double n_parent =
        std::max(1.0, static_cast<double>(p.visits.load(std::memory_order_relaxed)) + p.vloss.load(std::memory_order_relaxed));
    const double log_n = std::log(n_parent);
    double c_explore = p.depth == 0 && params.root_exploration_c >= 0 ? params.root_exploration_c : params.exploration_c;
    if (params.exploration_growth > 0 && n_parent > params.exploration_base)
      c_explore *= 1 + params.exploration_growth * std::log(n_parent / params.exploration_base);
    std::uint32_t best = kNullNode;
    double best_score = -1e300;
    for (std::uint32_t c = p.first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling) {
      const Node& cn = node(c);
      const double n = static_cast<double>(cn.visits.load(std::memory_order_relaxed)) + cn.vloss.load(std::memory_order_relaxed);
      double score = mean_for(cn, p.player);
      if (ucb) score = n <= 0 ? 1e9 : score + c_explore * std::sqrt(log_n / n);
      if (score > best_score) {
        best_score = score;
        best = c;
      }
    }
    return best;
  }

  // The choice summary of node `h` into `out` when one is stored (lock-free: the first worker to
  // compute the node's moves writes it once; readers see it only when complete).
  // (Member templates, so that an explicit instantiation for a game without summaries does not
  // instantiate them; clang 14 does not skip constrained non-template members there.)
  template <class Game = G>
    requires HasChoiceSummary<Game>
  bool load_summary(std::uint32_t h, Summary& out) noexcept {
    NodeData& d = data(h);
    if (d.summary_state.load(std::memory_order_acquire) != NodeData::kSummaryReady) return false;
    std::memcpy(&out, d.summary(), sizeof(Summary));
    return true;
  }
  // Stores the summary of ws.moves (the choices at `h`, whose state is ws.state) unless another
  // worker has or is.
  template <class Game = G>
    requires HasChoiceSummary<Game>
  void store_summary(std::uint32_t h, Worker& ws) noexcept {
    NodeData& d = data(h);
    std::uint8_t expected = NodeData::kSummaryEmpty;
    if (!d.summary_state.compare_exchange_strong(expected, NodeData::kSummaryWriting, std::memory_order_acquire)) return;
    game.summarize(ws.state, ws.moves, ws.summary);
    std::memcpy(const_cast<unsigned char*>(d.summary()), &ws.summary, sizeof(Summary));
    d.summary_state.store(NodeData::kSummaryReady, std::memory_order_release);
  }

  // The choices at `h` (its state in ws.state) for the tree policy: true when they come from
  // the node's summary (ws.summary; ws.moves not computed), false when computed into ws.moves
  // (and summarized into the node for later visits).
  bool choices_at(std::uint32_t h, Player p, Worker& ws) noexcept {
    if constexpr (kSummaries)
      if (load_summary(h, ws.summary)) return true;
    game.moves(ws.state, p, ws.moves);
    if constexpr (kSummaries) store_summary(h, ws);
    return false;
  }
  std::uint64_t choice_count(const Worker& ws, bool summarized) const noexcept {
    if constexpr (kSummaries)
      if (summarized) return game.move_count(ws.summary);
    return game.move_count(ws.moves);
  }
  enum class Draw { kMostProbable, kPolicy, kUniform };
  // Draws ws.move from the choices choices_at() gave (the same draw either way).
  void draw(Worker& ws, bool summarized, Draw d) noexcept {
    if constexpr (kSummaries)
      if (summarized) {
        if (d == Draw::kMostProbable) game.most_probable(ws.summary, ws.move);
        else if (d == Draw::kPolicy) game.sample_policy(ws.summary, ws.rng, ws.move);
        else game.sample_uniform(ws.summary, ws.rng, ws.move);
        return;
      }
    if (d == Draw::kMostProbable) game.most_probable(ws.state, ws.moves, ws.move);
    else if (d == Draw::kPolicy) game.sample_policy(ws.state, ws.moves, ws.rng, ws.move);
    else game.sample_uniform(ws.moves, ws.rng, ws.move);
  }
  // Expands ws.move at `h` unless it is a child already; a move drawn from a summary needs the
  // node's moves computed first (expand applies them).
  std::uint32_t expand_drawn(int w, std::uint32_t h, Worker& ws, bool summarized) noexcept {
    if (summarized) {
      if (const std::uint32_t c = find_child(h, game.move_hash(ws.move)); c != kNullNode) return c;
      game.moves(ws.state, node(h).player, ws.moves);
    }
    return expand(w, h, ws);
  }

  // The choice i of the choices choices_at() gave, into ws.move. A game whose summaries cannot
  // be decoded by index has its moves computed instead, and `summarized` is cleared.
  void decode_choice(std::uint32_t h, Worker& ws, bool& summarized, std::uint64_t i) noexcept {
    if constexpr (kSummaries) {
      if (summarized) {
        if constexpr (requires { game.decode(ws.summary, i, ws.move); }) {
          game.decode(ws.summary, i, ws.move);
          return;
        } else {
          game.moves(ws.state, node(h).player, ws.moves);
          summarized = false;
        }
      }
    }
    game.decode(ws.moves, i, ws.move);
  }

  // simultaneous_opponent at one of the opponent's decisions at the root's frame: UCB1 over the
  // statistics its choices share across our choices (`ctx` names the opponent's own earlier
  // choices at this frame), then that choice's child here. Sets `key` to the statistics' key.
  std::uint32_t select_simultaneous(int w, std::uint32_t h, Worker& ws, std::uint64_t ctx, std::uint64_t& key) noexcept {
    key = 0;
    bool summarized = choices_at(h, Player::kMin, ws);
    constexpr int kMaxSimChoices = 64;
    const int count = static_cast<int>(std::min<std::uint64_t>(choice_count(ws, summarized), kMaxSimChoices));
    if (count == 0) return kNullNode;
    std::uint32_t visits[kMaxSimChoices];
    double sums[kMaxSimChoices];
    double total = 0;
    for (int i = 0; i < count; ++i) {
      decode_choice(h, ws, summarized, static_cast<std::uint64_t>(i));
      const SimEntry* e = sim_find(sim_mix(ctx, game.move_hash(ws.move)), false);
      visits[i] = e ? e->visits.load(std::memory_order_relaxed) : 0;
      sums[i] = e ? e->value_sum.load(std::memory_order_relaxed) : 0.0;
      total += visits[i];
    }
    int pick = -1;
    double best = -1e300;
    const double log_n = std::log(std::max(1.0, total));
    for (int i = 0; i < count && (pick < 0 || visits[pick] > 0); ++i) {
      const double score = visits[i] == 0 ? 1e9 : -sums[i] / visits[i] + params.exploration_c * std::sqrt(log_n / visits[i]);
      if (score > best) best = score, pick = i;
    }
    decode_choice(h, ws, summarized, static_cast<std::uint64_t>(pick));
    const std::uint64_t hash = game.move_hash(ws.move);
    std::uint32_t c = find_child(h, hash);
    if (c == kNullNode) c = expand_drawn(w, h, ws, summarized);
    if (c == kNullNode) return node(h).first_child.load(std::memory_order_acquire) == kNullNode ? kNullNode : best_child(h, true);  // the arena is full
    key = sim_mix(ctx, hash);
    return c;
  }

  // blind_opponent at one of the opponent's decisions at the root's frame: its policy's move
  // (its own script, for a game of scripts), not its best answer to ours.
  std::uint32_t select_by_policy(int w, std::uint32_t h, Worker& ws) noexcept {
    const bool summarized = choices_at(h, Player::kMin, ws);
    draw(ws, summarized, Draw::kPolicy);
    if (const std::uint32_t c = find_child(h, game.move_hash(ws.move)); c != kNullNode) return c;
    if (const std::uint32_t c = expand_drawn(w, h, ws, summarized); c != kNullNode) return c;
    return node(h).first_child.load(std::memory_order_acquire) == kNullNode ? kNullNode : best_child(h, true);  // the arena is full
  }

  // The tree policy at `h` (its state in ws.state): an existing or new child, or kNullNode.
  std::uint32_t select(int w, std::uint32_t h, Worker& ws) noexcept {
    Node& n = node(h);
    const std::uint32_t first = n.first_child.load(std::memory_order_acquire);
    switch (params.tree_policy) {
      case TreePolicy::kInformedEpsilonGreedy:
      case TreePolicy::kEpsilonGreedy: {
        const bool informed = params.tree_policy == TreePolicy::kInformedEpsilonGreedy;
        if (first == kNullNode || ws.rng.uniform() < params.epsilon) {
          const bool summarized = choices_at(h, n.player, ws);
          draw(ws, summarized, first == kNullNode && informed ? Draw::kMostProbable : informed ? Draw::kPolicy : Draw::kUniform);
          if (const std::uint32_t c = expand_drawn(w, h, ws, summarized); c != kNullNode) return c;
        }
        return best_child(h, false);
      }
      case TreePolicy::kUcb1: {
        const double visits = n.visits.load(std::memory_order_relaxed) + 1.0;
        const double allowed = std::ceil(params.pw_c * std::pow(visits, params.pw_alpha));
        const int children = n.n_children.load(std::memory_order_relaxed);
        if (children < allowed) {
          const bool summarized = choices_at(h, n.player, ws);
          if (static_cast<std::uint64_t>(children) < choice_count(ws, summarized)) {
            // A move not tried yet: prior samples first, then uniform ones.
            for (int attempt = 0; attempt < 8; ++attempt) {
              draw(ws, summarized, attempt < 4 ? Draw::kPolicy : Draw::kUniform);
              if (find_child(h, game.move_hash(ws.move)) == kNullNode) {
                const std::uint32_t c = expand_drawn(w, h, ws, summarized);
                if (c != kNullNode) return c;
                break;
              }
            }
          }
        }
        return best_child(h, true);
      }
    }
    return kNullNode;
  }

  // Default-policy playout from ws.state; false when the deadline cut it short.
  bool playout(int w, std::uint32_t leaf, Worker& ws, double& value) noexcept {
    State& s = ws.state;
    Rng* rng = &ws.rng;
    if (params.common_random) {
      // The k-th playout below any node at this depth: siblings draw the same numbers.
      const Node& n = node(leaf);
      ws.playout_rng.reseed(ws.salt, (static_cast<std::uint64_t>(n.depth) << 32) | n.visits.load(std::memory_order_relaxed));
      rng = &ws.playout_rng;
    }
    const Frame end = params.leaf_playout_frames > 0 ? frame_add(game.frame(s), params.leaf_playout_frames) : ws.limit;
    // The stopper decides when the clock is actually read (worker 0 keeps the time).
    if (!play_out(game, s, ws.moves, ws.move, *rng, end, params.informed_playouts, [&] { return stopper.check(w == 0); }))
      return false;
    // Quiet extension: nothing happened by the horizon; play on until something does.
    for (Frame limit = end; params.quiet_extension_frames > 0 && limit < quiet_limit && game.frame(s) >= limit &&
                                    std::abs(game.value(s) - root_value) <= params.quiet_epsilon;) {
      limit = std::min(quiet_limit, frame_add(limit, params.quiet_extension_frames));
      if (!play_out(game, s, ws.moves, ws.move, *rng, limit, params.informed_playouts, [&] { return stopper.check(w == 0); }))
        return false;
    }
    value = discounted_value(game, s, root_frame, params.discount_per_10_frames);
    ++ws.playouts;
    return true;
  }

  // One iteration in the tree rooted at `root`; false when the deadline cut it short.
  bool iterate(int w, std::uint32_t root, Worker& ws, bool tree_mode) noexcept {
    int len = 0;
    std::uint32_t h = root;
    game.load_state(data(h).state(), ws.state);
    const int vl = tree_mode ? params.virtual_loss : 0;
    std::uint64_t sim_ctx = 0x243F6A8885A308D3ull * (static_cast<std::uint64_t>(tree_mode ? 0 : w) + 1);
    for (;;) {
      ws.sim_key[len] = 0;
      ws.path[len++] = h;
      Node& n = node(h);
      if (vl) n.vloss.fetch_add(vl, std::memory_order_relaxed);
      if (n.player == Player::kNone || len >= kMaxPath) break;
      if (params.max_depth > 0 && n.depth >= params.max_depth) break;
      if (h != root && n.visits.load(std::memory_order_relaxed) == 0) break;
      // The opponent's decisions at the root's frame come after ours only because the tree
      // takes turns; in the game both are made at once, and the opponent does not see ours
      // (blind_opponent and simultaneous_opponent, which exclude each other).
      const bool opponent_at_root_frame = (params.blind_opponent || params.simultaneous_opponent) && h != root &&
                                          n.player == Player::kMin && game.frame(ws.state) == root_frame;
      std::uint32_t c;
      if (opponent_at_root_frame && params.simultaneous_opponent) {
        c = select_simultaneous(w, h, ws, sim_ctx, ws.sim_key[len - 1]);
        if (ws.sim_key[len - 1] != 0) sim_ctx = ws.sim_key[len - 1];
      } else if (opponent_at_root_frame) {
        c = select_by_policy(w, h, ws);
      } else {
        c = select(w, h, ws);
      }
      if (c == kNullNode) break;
      h = c;
      game.load_state(data(h).state(), ws.state);
    }
    ws.max_depth = std::max(ws.max_depth, static_cast<int>(node(h).depth));
    double value = 0;
    const bool done = playout(w, h, ws, value);
    for (int i = 0; i < len; ++i) {
      Node& n = node(ws.path[i]);
      if (done) {
        n.value_sum.fetch_add(value, std::memory_order_relaxed);
        if (i >= 1) data(ws.path[i]).value_sq_sum.fetch_add(value * value, std::memory_order_relaxed);  // spread of a choice
        n.visits.fetch_add(1, std::memory_order_relaxed);
      }
      if (vl) n.vloss.fetch_sub(vl, std::memory_order_relaxed);
    }
    if (done && params.simultaneous_opponent)
      for (int i = 0; i < len; ++i)
        if (ws.sim_key[i] != 0)
          if (SimEntry* e = sim_find(ws.sim_key[i], true)) {
            e->visits.fetch_add(1, std::memory_order_relaxed);
            e->value_sum.fetch_add(value, std::memory_order_relaxed);
          }
    if (done && params.minimax_weight > 0)
      for (int i = len - 1; i >= 0; --i) back_up_minimax(ws.path[i], ws.sim_key[i] != 0);
    return done;
  }

  void run_worker(int w) noexcept {
    Worker& ws = *workers[w];
    const bool tree_mode = params.parallel == ParallelMode::kTree && n_workers > 1;
    const int tree = tree_mode ? 0 : w;
    std::uint32_t root = roots[tree];
    ws.limit = frame_add(root_frame, tree_horizon[tree]);
    const bool deepening = !tree_mode && params.deepen_after > 0;  // a shared tree keeps its horizon
    // Root mode: each worker runs its share of a cap (deterministic); tree mode: one counter.
    const std::uint64_t share = tree_mode ? 0 : stopper.share(w, n_workers);
    while (!stopper.check(w == 0)) {
      if (tree_mode ? !stopper.claim() : Stopper::reached(ws.iterations, share)) break;
      if (!iterate(w, root, ws, tree_mode)) {
        ws.aborted = true;
        break;
      }
      ++ws.iterations;
      if (deepening && !tree_settled[w] && ++tree_phase[w] >= params.deepen_after && !deepen(w, root, ws)) break;
    }
  }

  // Horizon deepening, once tree `w` (root `root`, its own pool) has run deepen_after
  // iterations: when its root's options are still worth the same, a fresh tree with twice the
  // horizon replaces it (`root` then names the new root); otherwise the tree keeps its horizon
  // for the rest of the search. False when the arena cannot hold the new root.
  bool deepen(int w, std::uint32_t& root, Worker& ws) noexcept {
    const Node& r = node(root);
    double lo = 1e300, hi = -1e300;
    int visited = 0;
    for (std::uint32_t c = r.first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling) {
      if (node(c).visits.load(std::memory_order_relaxed) == 0) continue;
      const double m = mean_for(node(c), r.player);
      lo = std::min(lo, m), hi = std::max(hi, m);
      ++visited;
    }
    const Frame horizon = tree_horizon[w];
    if (visited < 2 || hi - lo > params.quiet_epsilon || horizon >= params.deepen_max_frames) {
      tree_settled[w] = true;
      return true;
    }
    const Player player = r.player;
    const int depth = r.depth;
    game.load_state(data(root).state(), ws.scratch);  // the root's state, before its pool is cleared
    pools[w]->reset();
    tree_horizon[w] = horizon > params.deepen_max_frames / 2 ? params.deepen_max_frames : 2 * horizon;  // (no overflow)
    ws.limit = frame_add(root_frame, tree_horizon[w]);
    tree_phase[w] = 0;
    root = roots[w] = make_node(w, ws.scratch, nullptr, player, depth);
    if (root == kNullNode) {
      ws.capped = true;
      return false;
    }
    return true;
  }

  // Finds `old_root` itself (an unchanged observation: the same units in the same regions, as
  // between async slices or quiet frames) or below it (depth <= 4) a kMax decision whose state
  // matches `key`.
  std::uint32_t match(std::uint32_t old_root, std::uint64_t key, State& tmp) noexcept {
    if (node(old_root).player == Player::kMax) {
      game.load_state(data(old_root).state(), tmp);
      if (game.state_key(tmp) == key) return old_root;
    }
    std::uint32_t stack[1024];
    int sp = 0;
    for (std::uint32_t c = node(old_root).first_child.load(std::memory_order_acquire); c != kNullNode && sp < 1024; c = node(c).next_sibling)
      stack[sp++] = c;
    std::uint32_t best = kNullNode, best_visits = 0;
    const int root_depth = node(old_root).depth;
    while (sp > 0) {
      const std::uint32_t h = stack[--sp];
      Node& n = node(h);
      const std::uint32_t v = n.visits.load(std::memory_order_relaxed);
      if (n.player == Player::kMax && v > best_visits) {
        game.load_state(data(h).state(), tmp);
        if (game.state_key(tmp) == key) {
          best = h;
          best_visits = v;
        }
      }
      if (n.depth - root_depth < 4)
        for (std::uint32_t c = n.first_child.load(std::memory_order_acquire); c != kNullNode && sp < 1024; c = node(c).next_sibling)
          stack[sp++] = c;
    }
    return best;
  }

  std::uint64_t total_nodes() const noexcept {
    std::uint64_t n = 0;
    for (const auto& p : pools) n += p->count();
    return n;
  }

  // Nodes in the subtree of `root`, counting at most `limit`.
  std::uint64_t subtree_size(std::uint32_t root, std::uint64_t limit) noexcept {
    std::uint64_t count = 0;
    std::uint32_t stack[1024];
    int sp = 0;
    stack[sp++] = root;
    while (sp > 0 && count < limit) {
      const std::uint32_t h = stack[--sp];
      ++count;
      for (std::uint32_t c = node(h).first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling) {
        if (sp < 1024) stack[sp++] = c;
        else ++count;  // very wide trees: count without descending
      }
    }
    return count;
  }
  // ---- the steps of one search (Mctscd::search) ----------------------------------------------

  // Step 2: reuses the subtree matching `root` when the tree layout is unchanged (same workers,
  // same parallel mode, the arenas less than half full), else starts fresh trees. Reseeds the
  // workers. Returns the nodes reused.
  std::uint64_t prepare_trees(const State& root, Player root_player, int trees, bool tree_mode) noexcept {
    const int n = n_workers;
    // The cap is for all workers together; each needs at least one arena block (256 KiB), so
    // only a cap below 256 KiB per worker is exceeded (docs/formats.md, bounds).
    const std::size_t cap_per_worker = std::max<std::size_t>(params.memory_cap_bytes / n, NodePool::kBlockBytes);
    std::size_t used = 0;
    for (auto& p : pools) used += p->bytes_used();  // spare blocks kept by resets do not count
    const Frame now = game.frame(root);
    const bool fresh_enough = params.reuse_max_age <= 0 || (now >= trees_born && now - trees_born <= params.reuse_max_age);
    // Past the age bound, reuse_unchanged still keeps a tree whose old root is the observation.
    const bool only_unchanged = !fresh_enough && params.reuse_unchanged;
    const bool can_reuse = params.reuse_tree && tree_workers == n && trees_mode == params.parallel &&
                           used < params.memory_cap_bytes / 2 && (fresh_enough || only_unchanged);
    const std::uint64_t key = game.state_key(root);
    std::uint32_t new_roots[kMaxWorkers];
    bool reuse = can_reuse;
    State& tmp = workers[0]->scratch;
    for (int t = 0; t < trees && reuse; ++t) {
      new_roots[t] = roots[t] == kNullNode ? kNullNode : match(roots[t], key, tmp);
      reuse = new_roots[t] != kNullNode && (!only_unchanged || new_roots[t] == roots[t]);
    }
    for (int w = 0; w < n; ++w) {
      pools[w]->set_cap(cap_per_worker);
      auto& ws = *workers[w];
      ws.rng.reseed(params.seed + searches * 0x9E3779B97F4A7C15ull, static_cast<std::uint64_t>(w));
      ws.salt = (params.seed + searches * 0x9E3779B97F4A7C15ull) ^ (static_cast<std::uint64_t>(w) + 1) * 0xD1B54A32D192ED03ull;
      ws.iterations = ws.playouts = 0;
      ws.max_depth = 0;
      ws.capped = ws.aborted = false;
    }
    std::uint64_t reused = 0;
    // reuse_frozen: an observation every tree matched at its old root is searched from that
    // root's state and frame, so the tree's stored states keep one time base (their playouts
    // end at the horizon they were expanded for).
    bool frozen = reuse && params.reuse_frozen;
    for (int t = 0; t < trees && frozen; ++t) frozen = new_roots[t] == roots[t];
    for (int t = 0; t < trees && reuse; ++t) {
      const bool same_root = roots[t] == new_roots[t];
      roots[t] = new_roots[t];
      // Reused nodes: the whole pool when the old root itself matched (the usual case between
      // frames and async slices); else the matched subtree, counted up to a bound so that a
      // huge tree cannot eat the budget (the count is then a lower bound).
      const std::uint64_t kept = same_root ? (tree_mode ? total_nodes() : pools[t]->count()) - 1 : subtree_size(new_roots[t], 4096) - 1;
      if (frozen) {
        reused += kept;
        continue;
      }
      // The matched node takes the observed state; its children stay, as approximations.
      NodeData& d = data(new_roots[t]);
      const std::size_t ss = game.state_bytes(root);
      unsigned char* bytes = pool_of(new_roots[t]).bytes(d.move_size + ss + kSummaryBytes);
      if (!bytes) {
        reuse = false;
        break;
      }
      std::copy(d.bytes, d.bytes + d.move_size, bytes);
      game.store_state(root, bytes + d.move_size);
      d.bytes = bytes;
      d.state_size = static_cast<std::uint32_t>(ss);
      d.summary_state.store(NodeData::kSummaryEmpty, std::memory_order_relaxed);  // new state, new choices
      reused += kept;
    }
    if (reuse && frozen) {
      root_frame = trees_frame;
      limit_frame = frame_add(root_frame, params.horizon_frames);
      quiet_limit = std::max(limit_frame, frame_add(root_frame, params.quiet_max_frames));
    } else if (reuse) {
      // A root that took the observed state is the tree's time base from now on (a later frozen
      // reuse of it must not search from the frame the tree was first built at).
      trees_frame = root_frame;
    }
    if (!reuse) {
      reset_trees();
      reused = 0;
      for (int t = 0; t < trees; ++t) roots[t] = make_node(t, root, nullptr, root_player, 0);
      trees_born = now;
      trees_frame = root_frame;
    }
    tree_workers = n;
    trees_mode = params.parallel;
    ++searches;
    return reused;
  }

  // Step 3: worker 0 on the calling thread, the others on the executor.
  void run_workers(int trees, Executor& executor) noexcept {
    struct Body final : Executor::Task {
      Impl* impl = nullptr;
      void run(int index) noexcept override { impl->run_worker(index); }
    } body;
    body.impl = this;
    for (int t = 0; t < trees; ++t)
      if (roots[t] == kNullNode) return;  // the arena could not hold a root
    if (n_workers == 1) body.run(0);
    else executor.run(n_workers, body);
  }

  // Step 4a: the root children of every tree merged by move (visits and values summed) into
  // result.children; returns the chosen child's node in the tree that visited it most, or
  // kNullNode when no child has a visit. Sets result.move, value and move_visits.
  std::uint32_t merge_root_children(int trees, MctscdResult<G>& result) noexcept {
    struct Entry {
      std::uint64_t hash;
      std::uint64_t visits;
      double sum, sq_sum, minimax_sum;  // minimax_sum: each tree's minimax times its visits
      std::uint32_t handle;
      std::uint64_t handle_visits;
    };
    Entry entries[512];
    int ne = 0;
    for (int t = 0; t < trees; ++t) {
      if (roots[t] == kNullNode) return kNullNode;
      for (std::uint32_t c = node(roots[t]).first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling) {
        const std::uint64_t hsh = data(c).move_hash;
        int k = 0;
        while (k < ne && entries[k].hash != hsh) ++k;
        const std::uint64_t v = node(c).visits.load(std::memory_order_relaxed);
        if (k == ne) {
          if (ne == 512) continue;
          entries[ne++] = Entry{hsh, 0, 0.0, 0.0, 0.0, c, v};
        } else if (v > entries[k].handle_visits) {
          entries[k].handle = c;  // the tree that visited this move most continues the line
          entries[k].handle_visits = v;
        }
        entries[k].visits += v;
        entries[k].sum += node(c).value_sum.load(std::memory_order_relaxed);
        entries[k].sq_sum += data(c).value_sq_sum.load(std::memory_order_relaxed);
        entries[k].minimax_sum += static_cast<double>(v) * static_cast<double>(node(c).minimax.load(std::memory_order_relaxed));
      }
    }
    // The value of a move (kMax's view): its mean, blended with its minimax when backed up.
    auto value_of = [&](const Entry& e) {
      const double nk = static_cast<double>(e.visits);
      if (nk <= 0) return 0.0;
      const double mean = e.sum / nk;
      return params.minimax_weight > 0 ? (1 - params.minimax_weight) * mean + params.minimax_weight * e.minimax_sum / nk : mean;
    };
    for (int k = 0; k < ne && result.n_children < MctscdResult<G>::kMaxChildren; ++k)
      result.children[result.n_children++] = {entries[k].hash, entries[k].visits, value_of(entries[k]),
                                              spread(entries[k].sum, entries[k].sq_sum, static_cast<double>(entries[k].visits))};
    int best = -1;
    for (int k = 0; k < ne; ++k) {
      if (entries[k].visits == 0) continue;
      if (best < 0) {
        best = k;
        continue;
      }
      const double mean = value_of(entries[k]), best_mean = value_of(entries[best]);
      const bool better = params.final_choice == FinalChoice::kMostVisited
                              ? (entries[k].visits > entries[best].visits || (entries[k].visits == entries[best].visits && mean > best_mean))
                              : mean > best_mean;
      if (better) best = k;
    }
    if (best < 0) return kNullNode;
    game.load_move(data(entries[best].handle).move(), result.move);
    result.value = value_of(entries[best]);
    result.move_visits = entries[best].visits;
    return entries[best].handle;
  }

  // Standard deviation of n values from their sum and sum of squares (1 with fewer than two).
  static double spread(double sum, double sq_sum, double n) noexcept {
    if (n <= 1) return 1.0;
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, (sq_sum - n * mean * mean) / (n - 1)));
  }

  // A child's statistics for the line, in kMax's view (`mover` decides at its parent).
  typename MctscdResult<G>::LineStat line_stat(std::uint32_t c, Player mover) noexcept {
    typename MctscdResult<G>::LineStat st;
    const Node& cn = node(c);
    const double n = cn.visits.load(std::memory_order_relaxed);
    st.visits = static_cast<std::uint64_t>(n);
    if (n <= 0) return st;
    st.mean = mover == Player::kMin ? -mean_for(cn, mover) : mean_for(cn, mover);
    st.stddev = spread(cn.value_sum.load(std::memory_order_relaxed), data(c).value_sq_sum.load(std::memory_order_relaxed), n);
    return st;
  }

  // Step 4b: the chosen move, then the most visited children while the root's mover decides
  // again at the root frame.
  void principal_line(std::uint32_t chosen, Player root_player, State& tmp, MctscdResult<G>& result) noexcept {
    result.line[0] = result.move;
    result.line_visits[0] = result.move_visits;
    result.line_length = 1;
    extend_line(chosen, root_player, tmp, result);
  }

  // The line below `h` (a root child whose move is result.line[0]): appended to result.line.
  void extend_line(std::uint32_t h, Player root_player, State& tmp, MctscdResult<G>& result) noexcept {
    while (result.line_length < MctscdResult<G>::kMaxLine) {
      const Node& hn = node(h);
      if (hn.player != root_player) break;
      game.load_state(data(h).state(), tmp);
      if (game.frame(tmp) != root_frame) break;
      std::uint32_t next = kNullNode;
      std::uint32_t next_visits = 0;
      for (std::uint32_t c = hn.first_child.load(std::memory_order_acquire); c != kNullNode; c = node(c).next_sibling) {
        const std::uint32_t v = node(c).visits.load(std::memory_order_relaxed);
        if (v > next_visits) next = c, next_visits = v;
      }
      if (next == kNullNode) break;
      // The default move at h (what the mover would do unsearched) beside the line's.
      typename MctscdResult<G>::LineStat& ls = result.line_move_stat[result.line_length];
      typename MctscdResult<G>::LineStat& ds = result.line_default_stat[result.line_length];
      ls = line_stat(next, hn.player);
      ds = {};
      Worker& w0 = *workers[0];  // idle once the search is over: its buffers are free
      game.moves(tmp, hn.player, w0.moves);
      game.most_probable(tmp, w0.moves, w0.move);
      if (const std::uint32_t d = find_child(h, game.move_hash(w0.move)); d != kNullNode) {
        ds = line_stat(d, hn.player);
        ds.same = d == next;
      }
      result.line_visits[result.line_length] = next_visits;
      game.load_move(data(next).move(), result.line[result.line_length++]);
      h = next;
    }
  }

  // Step 5: the workers' counters and the arenas' sizes.
  void collect_stats(int depth_base, SearchStats& st) const noexcept {
    st.worker_iterations.assign(static_cast<std::size_t>(n_workers), 0);
    for (int w = 0; w < n_workers; ++w) {
      const auto& ws = *workers[w];
      st.iterations += ws.iterations;
      st.playouts += ws.playouts;
      st.worker_iterations[w] = ws.iterations;
      st.max_depth = std::max(st.max_depth, ws.max_depth - depth_base);
      if (ws.iterations > 0) st.horizon_frames = std::max<std::int64_t>(st.horizon_frames, ws.limit - root_frame);
      st.memory_capped |= ws.capped;
      st.aborted_iteration |= ws.aborted;
    }
    for (const auto& p : pools) {
      st.nodes += p->count();
      st.arena_bytes += p->bytes_reserved();
    }
  }
};

template <class G>
Mctscd<G>::Mctscd(const G& game, MctscdParams params) : game_(&game), params_(params) {
  params_.validate();
  impl_ = std::make_unique<Impl>(*game_, params_);
  impl_->ensure_workers(std::min(params_.threads, Impl::kMaxWorkers));
  if (params_.simultaneous_opponent) impl_->sim = std::make_unique<typename Impl::SimEntry[]>(std::size_t{1} << Impl::kSimBits);
}

template <class G>
Mctscd<G>::~Mctscd() = default;

template <class G>
void Mctscd<G>::clear() noexcept {
  impl_->reset_trees();
  impl_->last_trees = 0;
}

template <class G>
bool Mctscd<G>::line_from(const typename G::Move& first, MctscdResult<G>& result) noexcept {
  Impl& im = *impl_;
  if (im.last_trees <= 0) return false;
  const std::uint64_t hash = game_->move_hash(first);
  // The tree that visited `first` most continues the line, as for the chosen move.
  std::uint32_t best = kNullNode;
  std::uint64_t best_visits = 0, total = 0;
  for (int t = 0; t < im.last_trees; ++t) {
    if (im.roots[t] == kNullNode) return false;
    const std::uint32_t c = im.find_child(im.roots[t], hash);
    if (c == kNullNode) continue;
    const std::uint64_t v = im.node(c).visits.load(std::memory_order_relaxed);
    total += v;
    if (v > best_visits) best = c, best_visits = v;
  }
  if (best == kNullNode) return false;
  result.line[0] = first;
  result.line_visits[0] = total;
  result.line_length = 1;
  // Every tree's root is the searched root, so each root node's mover is the root's mover.
  im.extend_line(best, im.node(im.roots[0]).player, im.workers[0]->scratch, result);
  return true;
}

template <class G>
MctscdResult<G> Mctscd<G>::search(const typename G::State& root_state, const SearchBudget& budget, Executor& executor) noexcept {
  Impl& im = *impl_;
  const G& game = *game_;
  const Stopwatch clock;
  MctscdResult<G> result;
  const int n = std::max(1, std::min({params_.threads, executor.concurrency(), Impl::kMaxWorkers, static_cast<int>(im.workers.size())}));
  const bool tree_mode = params_.parallel == ParallelMode::kTree && n > 1;
  im.n_workers = n;
  im.last_trees = 0;  // until this search's trees stand
  im.stopper.start(budget);
  im.root_frame = game.frame(root_state);
  im.limit_frame = frame_add(im.root_frame, params_.horizon_frames);
  im.quiet_limit = std::max(im.limit_frame, frame_add(im.root_frame, params_.quiet_max_frames));
  im.root_value = game.value(root_state);
  result.stats.workers = n;

  // 1. The root: answer at once when the game is over or there is nothing to choose.
  typename Impl::Worker& w0 = *im.workers[0];
  w0.state = root_state;
  bool forced = false;
  const Player root_player = prepare_root(game, w0.state, result.root_moves, result.move, im.limit_frame, forced);
  if (root_player == Player::kNone || forced) {
    result.has_move = forced;
    result.stats.elapsed_us = clock.elapsed_us();
    return result;
  }
  // 2. The trees: the subtree matching the new root, or fresh ones.
  const int trees = tree_mode ? 1 : n;
  result.stats.reused_nodes = im.prepare_trees(w0.state, root_player, trees, tree_mode);
  const int depth_base = im.roots[0] != kNullNode ? im.node(im.roots[0]).depth : 0;  // depth counts from the root
  if (params_.simultaneous_opponent) im.clear_sim();  // allocated with the engine (no allocation here)
  // 3. The iterations, on every worker until the stopper says stop.
  im.run_workers(trees, executor);
  // 4. The root children merged over the trees; the chosen move and its principal line.
  const std::uint32_t chosen = im.merge_root_children(trees, result);
  if (chosen != kNullNode) im.principal_line(chosen, root_player, w0.scratch, result);
  else game.most_probable(w0.state, result.root_moves, result.move);  // no iteration finished in time
  im.last_trees = trees;
  result.has_move = true;
  // 5. Statistics.
  im.collect_stats(depth_base, result.stats);
  result.stats.elapsed_us = clock.elapsed_us();
  return result;
}

}  // namespace staralgo::search
