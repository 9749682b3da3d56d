#include "staralgo/model/game_state.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstring>
#include <tuple>

namespace staralgo::model {

const char* to_string(Order o) noexcept {
  switch (o) {
    case Order::kNothing: return "nothing";
    case Order::kIdle: return "hold";
    case Order::kMove: return "move";
    case Order::kAttack: return "attack";
    case Order::kRetreat: return "retreat";
  }
  return "?";
}

bool GameState::has_ready(Player p) const noexcept {
  for (int i = 0; i < size_; ++i) {
    const Group& g = groups_[i];
    if (g.player == p && !g.is_building() && g.end <= frame_) return true;
  }
  return false;
}

int GameState::unit_count(Player p) const noexcept {
  int n = 0;
  for (int i = 0; i < size_; ++i)
    if (groups_[i].player == p) n += groups_[i].count;
  return n;
}

namespace {
// What two groups must share to merge — type, player, order, region, target — as one word:
// the group's first eight bytes hold exactly these and the flags, so the key is that word
// with the flags' byte masked out (one load, not five fields shifted together). Keys are only
// compared for equality and hashed for the filter below, so the byte order does not matter.
static_assert(offsetof(Group, type) < 8 && offsetof(Group, player) < 8 && offsetof(Group, order) < 8 &&
                  offsetof(Group, flags) < 8 && offsetof(Group, region) < 8 && offsetof(Group, target) < 8 &&
                  offsetof(Group, count) == 8,
              "merge_key reads these fields, and only these, as the group's first word");
struct GroupWords {
  std::uint64_t word[3];
};
static_assert(sizeof(GroupWords) == sizeof(Group));
constexpr std::uint64_t flags_mask() noexcept {
  Group g{};  // every field 0 by default but the order (Idle)
  g.order = static_cast<Order>(0);
  g.flags = 0xFF;
  return std::bit_cast<GroupWords>(g).word[0];
}
constexpr std::uint64_t kKeyMask = ~flags_mask();

std::uint64_t merge_key(const Group& g) noexcept {
  std::uint64_t w;
  std::memcpy(&w, &g, sizeof w);
  return w & kKeyMask;
}
}  // namespace

void GameState::merge_groups(bool buildings_may_merge) noexcept {
  // Two groups merge only when their keys match and both are ready or both end together; a
  // 1,024-bit filter over (key, end-or-ready) finds in one pass that no two groups can merge —
  // the usual case (33,600 calls for 418 merges per 500 iterations on the benchmark state), where
  // the quadratic pass below would find nothing. Buildings (all ending never) stay out of it when
  // they cannot merge: a building whose bit met a mobile group's ran the quadratic pass for
  // nothing in two of three calls that ran it on fightingspirit-mid.
  std::uint64_t keys[kMaxGroups];
  std::uint64_t seen[16] = {};
  bool candidates = false;
  for (int i = 0; i < size_; ++i) {
    keys[i] = merge_key(groups_[i]);
    if (!buildings_may_merge && groups_[i].is_building()) continue;
    const std::uint64_t end = groups_[i].end <= frame_ ? 0xFFFFFFFFull : static_cast<std::uint32_t>(groups_[i].end);
    std::uint64_t x = keys[i] ^ end << 7;
    x ^= x >> 29;  // the region and target sit in the top half: fold them down before the multiply
    const std::uint64_t h = (x * 0x9E3779B97F4A7C15ull) >> 54;  // 10 bits
    std::uint64_t& word = seen[h >> 6];
    const std::uint64_t bit = 1ull << (h & 63);
    candidates |= (word & bit) != 0;
    word |= bit;
  }
  if (!candidates) return;
  for (int i = 0; i < size_; ++i) {
    Group& a = groups_[i];
    for (int j = i + 1; j < size_;) {
      if (keys[j] != keys[i]) {
        ++j;
        continue;
      }
      const Group& b = groups_[j];
      const bool same = (a.end <= frame_ && b.end <= frame_) || a.end == b.end;
      if (same && a.count + b.count <= 0xFFFF) {
        const std::int64_t total = static_cast<std::int64_t>(a.hp) * a.count + static_cast<std::int64_t>(b.hp) * b.count;
        a.count = static_cast<std::uint16_t>(a.count + b.count);
        a.hp = static_cast<HitPoints>(total / a.count);
        a.start = std::min(a.start, b.start);
        a.end = std::min(a.end, b.end);
        remove(j);
        for (int k = j; k < size_; ++k) keys[k] = keys[k + 1];
      } else {
        ++j;
      }
    }
  }
}

namespace {
auto key(const Group& g) {
  return std::make_tuple(g.player, g.type, g.region, g.order, g.target, g.end, g.hp, g.count, g.start);
}
}  // namespace

void GameState::canonicalize() noexcept {
  std::sort(groups_.begin(), groups_.begin() + size_, [](const Group& a, const Group& b) { return key(a) < key(b); });
}

std::uint64_t GameState::hash() const noexcept {
  // FNV-1a over the fields (not the padding), then a final avalanche.
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&h](std::uint64_t v) {
    for (int k = 0; k < 8; ++k) {
      h ^= (v >> (8 * k)) & 0xFF;
      h *= 0x100000001b3ull;
    }
  };
  mix(static_cast<std::uint64_t>(frame_));
  mix(static_cast<std::uint64_t>(first_mover_));
  for (int i = 0; i < size_; ++i) {
    const Group& g = groups_[i];
    mix(static_cast<std::uint64_t>(g.type) | static_cast<std::uint64_t>(g.player) << 8 |
        static_cast<std::uint64_t>(g.order) << 16 | static_cast<std::uint64_t>(g.region) << 24 |
        static_cast<std::uint64_t>(g.target) << 40 | static_cast<std::uint64_t>(g.count) << 56);
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(g.hp)) | static_cast<std::uint64_t>(static_cast<std::uint32_t>(g.end)) << 32);
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(g.start)) | static_cast<std::uint64_t>(g.count >> 8) << 32 |
        static_cast<std::uint64_t>(g.script) << 48);
  }
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return h;
}

bool operator==(const GameState& a, const GameState& b) noexcept {
  if (a.frame_ != b.frame_ || a.size_ != b.size_ || a.first_mover_ != b.first_mover_) return false;
  for (int i = 0; i < a.size_; ++i)
    if (!(a.groups_[i] == b.groups_[i])) return false;
  return true;
}

}  // namespace staralgo::model
