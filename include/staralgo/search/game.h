// The game interface the search algorithms are written against: a two-player, zero-sum game
// with durative moves, in OpenSpiel's shape (player to move, legal moves, apply, terminal,
// value) but resolved statically through a C++20 concept.
//
// Durations: after a move time may not advance at once; `to_move` answers Player::kNone when
// nobody may act (always in a terminal state: a player to move means the game goes on), and
// `advance` moves time to the next decision point (or a frame limit). `advance` leaves a
// terminal state unchanged: a playout asks `terminal` only after an `advance` that moved no time.
// Simultaneous decisions are sequentialised by the game itself (its to_move already applies the
// first-mover rule), so the algorithms see alternating-or-repeating movers and must not assume
// strict alternation. A joint action is one `Move`; `Moves` is the caller-owned buffer of the
// choices of one player at one state. Values are for Player::kMax, in [-1, 1].
//
// Storage: nodes keep states and moves in arenas as raw bytes, so a game tells how many bytes a
// state or move needs and copies it in and out (trivially destructible storage, no pointers).
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "staralgo/core/rng.h"
#include "staralgo/core/types.h"

namespace staralgo::search {

template <class G>
concept DurativeGame = requires(const G& g, typename G::State& s, const typename G::State& cs, typename G::Moves& ms,
                                const typename G::Moves& cms, typename G::Move& m, const typename G::Move& cm, Rng& rng,
                                Frame f, std::uint64_t i, void* out, const void* in) {
  { g.to_move(cs) } -> std::same_as<Player>;
  { g.terminal(cs) } -> std::same_as<bool>;
  { g.frame(cs) } -> std::same_as<Frame>;
  g.advance(s, f);
  g.moves(cs, Player::kMax, ms);
  { g.move_count(cms) } -> std::same_as<std::uint64_t>;
  g.decode(cms, i, m);
  g.sample_uniform(cms, rng, m);
  g.sample_policy(cs, cms, rng, m);   // the informed (prior) policy
  g.most_probable(cs, cms, m);
  g.apply(s, cms, cm);
  { g.value(cs) } -> std::same_as<double>;
  { g.move_hash(cm) } -> std::same_as<std::uint64_t>;
  { g.state_bytes(cs) } -> std::same_as<std::size_t>;
  g.store_state(cs, out);
  g.load_state(in, s);
  { g.move_bytes(cm) } -> std::same_as<std::size_t>;
  g.store_move(cm, out);
  g.load_move(in, m);
  { g.state_key(cs) } -> std::same_as<std::uint64_t>;   // for matching observed states (tree reuse)
  { g.state_hash(cs) } -> std::same_as<std::uint64_t>;  // exact content hash (transposition table)
};

/// Optional fast path of the default policy: one playout decision of player `p` applied in
/// place, drawn from the same distribution as moves() + sample_policy() + apply(), but free to
/// evaluate only what the draw needs. Searches use it when the game has it.
template <class G>
concept HasPlayoutStep = requires(const G& g, typename G::State& s, typename G::Moves& ms, Rng& rng) {
  g.playout_step(s, Player::kMax, ms, rng);
};

/// Optional cache of one node's choices for the tree policy: a small trivially copyable
/// `G::ChoiceSummary` made from a node's moves(), from which a move is drawn with the same
/// distribution and the same random numbers as from the moves themselves. The search keeps it
/// in the node the first time it computes the node's moves, so a descent that draws a move
/// already expanded does not compute them again (moves() is only needed to expand a new child).
template <class G>
concept HasChoiceSummary = std::is_trivially_copyable_v<typename G::ChoiceSummary> &&
                           requires(const G& g, const typename G::State& cs, const typename G::Moves& cms,
                                    typename G::ChoiceSummary& c, const typename G::ChoiceSummary& cc, Rng& rng,
                                    typename G::Move& m) {
                             g.summarize(cs, cms, c);
                             { g.move_count(cc) } -> std::same_as<std::uint64_t>;
                             g.sample_policy(cc, rng, m);
                             g.sample_uniform(cc, rng, m);
                             g.most_probable(cc, m);
                           };

}  // namespace staralgo::search
