#include "fight_memo.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace staralgo::model::detail {

namespace {

std::uint64_t mix(std::uint64_t k, std::uint64_t v) noexcept {
  k ^= v + 0x9E3779B97F4A7C15ull + (k << 6) + (k >> 2);
  k *= 0xBF58476D1CE4E5B9ull;
  return k ^ (k >> 31);
}

std::uint32_t bits(float f) noexcept {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

}  // namespace

FightMemo& FightMemo::local() noexcept {
  static_assert(std::is_trivially_default_constructible_v<FightMemo>, "zero-initialised thread-local storage, no guard");
  thread_local FightMemo memo;
  return memo;
}

std::uint64_t FightMemo::new_model_id() noexcept {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

std::uint64_t FightMemo::key(std::uint64_t model_id, const GameState& s, const CombatInput& in, float frames) noexcept {
  if (in.n[0] + in.n[1] > kMaxCombatants) return 0;
  std::uint64_t k = mix(model_id, (static_cast<std::uint64_t>(bits(frames)) << 16) | static_cast<std::uint64_t>(in.n[0]) << 8 |
                                      static_cast<std::uint64_t>(in.n[1]));
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < in.n[side]; ++i) {
      const Combatant& c = in.side[side][i];
      const Group& g = s.group(c.group);
      k = mix(k, static_cast<std::uint64_t>(c.type) << 32 | static_cast<std::uint64_t>(g.engaged) << 16 |
                     static_cast<std::uint64_t>(c.shoots) << 1 | static_cast<std::uint64_t>(c.volley));
      k = mix(k, static_cast<std::uint64_t>(bits(c.count)) << 32 | bits(c.hp));
    }
  return k == 0 ? 1 : k;
}

bool FightMemo::find_length(std::uint64_t key, float& len) const noexcept {
  const LengthSlot& slot = lengths_[key & (kLengthSlots - 1)];
  if (key == 0 || slot.key != key) {
    ++misses_;
    return false;
  }
  ++hits_;
  len = slot.len;
  return true;
}

void FightMemo::store_length(std::uint64_t key, float len) noexcept {
  if (key == 0) return;
  lengths_[key & (kLengthSlots - 1)] = {key, len};
}

bool FightMemo::recall_outcome(std::uint64_t key, CombatInput& in) const noexcept {
  const OutcomeSlot& slot = outcomes_[key & (kOutcomeSlots - 1)];
  if (key == 0 || slot.key != key || slot.n[0] != in.n[0] || slot.n[1] != in.n[1]) {
    ++misses_;
    return false;
  }
  ++hits_;
  int at = 0;
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < in.n[side]; ++i, ++at) {
      Combatant& c = in.side[side][i];
      c.count = static_cast<float>(slot.out[at].count);
      c.hp = slot.out[at].hp;
      c.volley = slot.out[at].volley;
    }
  return true;
}

void FightMemo::store_outcome(std::uint64_t key, const std::int16_t (&built)[2][kMaxCombatants], const CombatInput& played) noexcept {
  if (key == 0) return;
  OutcomeSlot& slot = outcomes_[key & (kOutcomeSlots - 1)];
  int at = 0;
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < played.n[side]; ++i, ++at) {
      // The combat model reorders each side (target order); find the combatant built i-th.
      const Combatant* c = nullptr;
      for (int j = 0; j < played.n[side] && !c; ++j)
        if (played.side[side][j].group == built[side][i]) c = &played.side[side][j];
      if (!c) {
        slot.key = 0;  // cannot happen for a fight built by the forward model; remember nothing
        return;
      }
      slot.out[at] = {c->hp, static_cast<std::uint16_t>(std::clamp(std::round(c->count), 0.0f, 65535.0f)), c->volley};
    }
  slot.key = key;
  slot.n[0] = static_cast<std::uint8_t>(played.n[0]);
  slot.n[1] = static_cast<std::uint8_t>(played.n[1]);
}

}  // namespace staralgo::model::detail
