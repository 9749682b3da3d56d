// FightMemo: the combat model's answers for fights the forward model has already asked about,
// remembered per thread.
//
// Why: every search iteration starts again from the root, so the fights under way there and in
// the first decisions below it are built, predicted and stepped the same way hundreds of times
// per call: on the two benchmark states 85–88 % of the fight-length predictions of a
// 1,000-iteration search repeat an earlier one (docs/benchmarks.md, round 4). The combat model is a pure function of the
// fight as the forward model builds it and of the forward model's fixed tables and rules, so
// an answer once computed can be reused.
//
// How: two direct-mapped tables (fight lengths; fights stepped by some frames or played to the
// end), indexed by a 64-bit key of the fight as built from the state — per combatant, in build
// order: side, type, whether it shoots, count, pool, first-volley mark and the approach delay
// it has served — the step and the forward model's identity (a number unique to each
// ForwardModel instance, so models with other tables, upgrades or rules never share an entry).
// An entry keeps the whole key and the fight's size; a lookup that matches neither is a miss,
// so a key collision (about one in 2^64 per lookup) could return another fight's answer of the
// same size but never reads out of bounds. Fights of more than kMaxCombatants groups are not
// remembered; each table entry is overwritten by the next fight that maps to it.
//
// The tables are thread_local: the forward model is immutable and shared by all search threads,
// so the memo cannot live in it, and one table per thread needs no lock and shares no cache
// line. Fixed arrays, zero-initialised: nothing is allocated (256 KiB of thread-local storage
// per thread that plays fights; 2,048 entries per table: with 1,024 / 512 the memo answered 44 %
// of the lookups on the benchmark state instead of 57 %, docs/benchmarks.md).
#pragma once

#include <cstdint>

#include "staralgo/model/combat_model.h"
#include "staralgo/model/game_state.h"

namespace staralgo::model::detail {

class FightMemo {
 public:
  static constexpr int kMaxCombatants = 12;  ///< both sides together
  static constexpr int kLengthSlots = 2048;
  static constexpr int kOutcomeSlots = 2048;

  /// What a fight left of one combatant (in build order): what write_back reads.
  struct Outcome {
    float hp;
    std::uint16_t count;  ///< as write_back rounds it
    bool volley;
  };

  /// The calling thread's memo.
  static FightMemo& local() noexcept;
  /// A number no other ForwardModel of this process has.
  static std::uint64_t new_model_id() noexcept;
  /// The key of fight `in` as built from `s` (before prepare()), stepped by `frames` (<= 0: to
  /// its end; a length prediction uses its own tag). 0 when the fight is too large to remember.
  static std::uint64_t key(std::uint64_t model_id, const GameState& s, const CombatInput& in, float frames) noexcept;
  /// The tag `frames` takes in key() for a length prediction.
  static constexpr float kLengthTag = -1.0f;

  bool find_length(std::uint64_t key, float& len) const noexcept;
  void store_length(std::uint64_t key, float len) noexcept;

  /// On a hit, writes the remembered outcome into `in` (still in build order) and returns true.
  bool recall_outcome(std::uint64_t key, CombatInput& in) const noexcept;
  /// Remembers the outcome of `played` (the fight after prepare() and simulate(), in the combat
  /// model's order), `built[side][k]` being the group of the k-th combatant as built.
  void store_outcome(std::uint64_t key, const std::int16_t (&built)[2][kMaxCombatants], const CombatInput& played) noexcept;

  /// Lookups answered and missed by this thread since it started (for benches and tests).
  std::uint64_t hits() const noexcept { return hits_; }
  std::uint64_t misses() const noexcept { return misses_; }

 private:
  // No initialisers: a trivially constructible memo is zero-initialised thread-local storage,
  // with no construction guard on each access (key 0 marks an empty slot).
  struct LengthSlot {
    std::uint64_t key;
    float len;
  };
  struct OutcomeSlot {
    std::uint64_t key;
    std::uint8_t n[2];
    Outcome out[kMaxCombatants];
  };
  LengthSlot lengths_[kLengthSlots];
  OutcomeSlot outcomes_[kOutcomeSlots];
  mutable std::uint64_t hits_, misses_;
};
static_assert(sizeof(FightMemo) <= 264 * 1024, "the memo's thread-local footprint is documented above");

}  // namespace staralgo::model::detail
