// GameState: the abstract game — groups of same-type units in regions, with their orders and
// when those orders end — and the current frame.
//
// A small value type: a fixed-capacity array of 24-byte groups plus a header; copying copies only
// the groups in use and never allocates. Player kMax is the searching side. A group is *ready*
// (its owner may give it a new order) when its end frame is <= the state's frame.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "staralgo/core/check.h"
#include "staralgo/core/fixed_point.h"
#include "staralgo/core/types.h"
#include "staralgo/model/order.h"

namespace staralgo::model {

inline constexpr int kMaxGroups = 128;

/// n units of one type in one region doing one order until `end`, each with `hp` (average hit
/// points plus shields, 1/256 points).
struct Group {
  UnitTypeId type = 0;
  Player player = Player::kMax;
  Order order = Order::kIdle;
  std::uint8_t flags = 0;       ///< kFlagBuilding | kFlagFlyer, cached from the catalog
  RegionId region = 0;          ///< where it is (a moving group: its source until it arrives)
  RegionId target = 0;          ///< destination of Move/Retreat, else == region
  std::uint16_t count = 0;
  std::uint8_t script = 0;      ///< the squad script it follows (portfolio search; 0: none)
  /// Frames (in steps of 2, saturating) the group has spent in its current fight, so a fight
  /// advanced in steps keeps the approach delay it has already served (0: not fighting).
  std::uint8_t engaged = 0;
  HitPoints hp = 0;             ///< average per unit, hit points + shields, 1/256
  Frame start = 0;              ///< frame the order was issued
  Frame end = 0;                ///< frame the order completes

  static constexpr std::uint8_t kFlagBuilding = 1;
  static constexpr std::uint8_t kFlagFlyer = 2;
  /// In a fight, the group has fired its first volley (a fight advanced in steps must not fire
  /// it again); cleared when the group leaves the fight.
  static constexpr std::uint8_t kFlagFired = 4;
  bool is_building() const noexcept { return flags & kFlagBuilding; }
  bool is_flyer() const noexcept { return flags & kFlagFlyer; }
  friend bool operator==(const Group&, const Group&) = default;
};
static_assert(sizeof(Group) == 24, "Group layout is part of the memory budget");

class GameState {
 public:
  GameState() noexcept : frame_(0), size_(0), first_mover_(Player::kMax) {}
  GameState(const GameState& o) noexcept { copy_from(o); }
  GameState& operator=(const GameState& o) noexcept {
    if (this != &o) copy_from(o);
    return *this;
  }

  Frame frame() const noexcept { return frame_; }
  void set_frame(Frame f) noexcept { frame_ = f; }

  int size() const noexcept { return size_; }
  bool full() const noexcept { return size_ >= kMaxGroups; }
  Group& group(int i) noexcept {
    STARALGO_DCHECK(i >= 0 && i < size_);
    return groups_[i];
  }
  const Group& group(int i) const noexcept {
    STARALGO_DCHECK(i >= 0 && i < size_);
    return groups_[i];
  }
  std::span<Group> groups() noexcept { return {groups_.data(), size_}; }
  std::span<const Group> groups() const noexcept { return {groups_.data(), size_}; }

  /// Appends a group; false when the state is full (the API boundary turns that into an error).
  bool add(const Group& g) noexcept {
    // Per-player tables of two (ForwardModel, evaluation) are indexed by index_of(player): a
    // group of neither side would read past them. The root builder, the match world and
    // production add groups, and each names a side (ForwardModel rejects a production entry
    // without one when it is built).
    STARALGO_DCHECK(g.player == Player::kMax || g.player == Player::kMin);
    if (size_ >= kMaxGroups) return false;
    groups_[size_++] = g;
    return true;
  }
  /// Removes group i (order of the others is kept).
  void remove(int i) noexcept {
    for (int k = i + 1; k < size_; ++k) groups_[k - 1] = groups_[k];
    --size_;
  }
  void clear() noexcept { size_ = 0; }

  /// Who moves first at the next point where both players have ready groups (the per-path
  /// alternation of durative simultaneous moves).
  Player first_mover() const noexcept { return first_mover_; }
  void set_first_mover(Player p) noexcept { first_mover_ = p; }

  bool has_ready(Player p) const noexcept;
  int unit_count(Player p) const noexcept;
  /// Merges groups of equal player, type, region, order and target that are both ready (or end
  /// on the same frame); hit points are re-averaged by count. Keeps the first group's index.
  /// `buildings_may_merge` false: the caller knows no building was added since the last merge
  /// (buildings never move or change order, so two of them can only become mergeable when one
  /// is added), and buildings are left out of the quick test for candidates.
  void merge_groups(bool buildings_may_merge = true) noexcept;
  /// Sorts groups into a canonical order (player, type, region, order, target, end, hp) so equal
  /// states compare and hash equal regardless of how they were built.
  void canonicalize() noexcept;
  /// 64-bit hash of the canonical content (call canonicalize() first for order independence).
  std::uint64_t hash() const noexcept;

  friend bool operator==(const GameState& a, const GameState& b) noexcept;

 private:
  void copy_from(const GameState& o) noexcept {
    frame_ = o.frame_;
    size_ = o.size_;
    first_mover_ = o.first_mover_;
    for (int i = 0; i < o.size_; ++i) groups_[i] = o.groups_[i];
  }

  Frame frame_;
  std::uint16_t size_;
  Player first_mover_;
  std::array<Group, kMaxGroups> groups_;
};

}  // namespace staralgo::model
