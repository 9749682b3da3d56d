// RtsGame: the abstract StarCraft game as a search game — ForwardModel, ChoiceSet, JointAction
// and BiasPolicy behind the shape that search/game.h's DurativeGame concept names. The model
// layer does not include the search layer: this class only has the right members.
//
// The playout and prior policy is the learned Naive-Bayes bias policy; a joint action whose
// mover has a single option is applied automatically by the search. Stateless (it holds
// references), thread-safe, allocation-free.
#pragma once

#include <cstring>

#include "staralgo/model/action_generator.h"
#include "staralgo/model/bias_policy.h"
#include "staralgo/model/evaluation.h"
#include "staralgo/model/forward_model.h"

namespace staralgo::model {

class RtsGame {
 public:
  using State = GameState;
  using Moves = ChoiceSet;
  using Move = JointAction;

  RtsGame(const ForwardModel& model, const Evaluation& eval) noexcept : model_(&model), eval_(&eval) {}

  const ForwardModel& model() const noexcept { return *model_; }

  Player to_move(const State& s) const noexcept { return model_->to_move(s); }
  bool terminal(const State& s) const noexcept { return model_->terminal(s); }
  Frame frame(const State& s) const noexcept { return s.frame(); }
  void advance(State& s, Frame limit) const noexcept { model_->advance(s, limit); }
  void moves(const State& s, Player p, Moves& out) const noexcept { collect_choices(*model_, s, p, out); }
  std::uint64_t move_count(const Moves& m) const noexcept { return m.joint_count(); }
  void decode(const Moves& m, std::uint64_t i, Move& out) const noexcept { decode_joint(m, i, out); }
  void sample_uniform(const Moves& m, Rng& rng, Move& out) const noexcept { model::sample_uniform(m, rng, out); }
  void sample_policy(const State& s, const Moves& m, Rng& rng, Move& out) const noexcept {
    BiasPolicy::Context ctx;
    BiasPolicy::make_context(*model_, s, m.player, ctx);
    BiasPolicy::sample(ctx, m, rng, out);
  }
  void most_probable(const State& s, const Moves& m, Move& out) const noexcept {
    BiasPolicy::Context ctx;
    BiasPolicy::make_context(*model_, s, m.player, ctx);
    BiasPolicy::most_probable(ctx, m, out);
  }
  void apply(State& s, const Moves& m, const Move& mv) const noexcept { apply_joint(*model_, s, m, mv); }
  double value(const State& s) const noexcept { return eval_->value(*model_, s); }
  std::uint64_t move_hash(const Move& m) const noexcept { return m.hash(); }

  // Compact storage: a header (frame, size, first mover) and the groups in use.
  std::size_t state_bytes(const State& s) const noexcept { return 8 + sizeof(Group) * static_cast<std::size_t>(s.size()); }
  void store_state(const State& s, void* out) const noexcept {
    auto* p = static_cast<unsigned char*>(out);
    const Frame f = s.frame();
    const std::uint16_t n = static_cast<std::uint16_t>(s.size());
    const std::uint8_t fm = static_cast<std::uint8_t>(s.first_mover());
    std::memcpy(p, &f, 4);
    std::memcpy(p + 4, &n, 2);
    std::memcpy(p + 6, &fm, 1);
    if (n) std::memcpy(p + 8, s.groups().data(), sizeof(Group) * n);
  }
  void load_state(const void* in, State& s) const noexcept {
    const auto* p = static_cast<const unsigned char*>(in);
    Frame f;
    std::uint16_t n;
    std::uint8_t fm;
    std::memcpy(&f, p, 4);
    std::memcpy(&n, p + 4, 2);
    std::memcpy(&fm, p + 6, 1);
    s.clear();
    s.set_frame(f);
    s.set_first_mover(static_cast<Player>(fm));
    for (int i = 0; i < n; ++i) {
      Group g;
      std::memcpy(&g, p + 8 + sizeof(Group) * i, sizeof(Group));
      s.add(g);
    }
  }
  std::size_t move_bytes(const Move& m) const noexcept { return 1 + static_cast<std::size_t>(m.n); }
  void store_move(const Move& m, void* out) const noexcept {
    auto* p = static_cast<unsigned char*>(out);
    p[0] = static_cast<unsigned char>(m.n);
    std::memcpy(p + 1, m.pick, static_cast<std::size_t>(m.n));
  }
  void load_move(const void* in, Move& m) const noexcept {
    const auto* p = static_cast<const unsigned char*>(in);
    m.n = p[0];
    std::memcpy(m.pick, p + 1, static_cast<std::size_t>(m.n));
  }
  /// Exact content hash of a canonical copy (group order does not matter).
  std::uint64_t state_hash(const State& s) const noexcept {
    State c = s;
    c.canonicalize();
    return c.hash();
  }
  /// What must match for an observed state to reuse a searched node: frame-independent
  /// composition (player, type, count, region) of every group, order-independent.
  std::uint64_t state_key(const State& s) const noexcept {
    std::uint64_t k = 0x51ED5EEDull;
    for (const Group& g : s.groups()) {
      std::uint64_t h = (static_cast<std::uint64_t>(g.player) << 56) ^ (static_cast<std::uint64_t>(g.type) << 40) ^
                        (static_cast<std::uint64_t>(g.region) << 20) ^ g.count;
      h *= 0x9E3779B97F4A7C15ull;
      h ^= h >> 31;
      k += h;  // commutative: group order does not matter
    }
    return k;
  }

 private:
  const ForwardModel* model_;
  const Evaluation* eval_;
};

}  // namespace staralgo::model
