// Strong scalar types shared by every layer: players, frames, unit type and region ids.
//
// Everything here is a plain integer underneath, sized so that data layouts are identical on
// 32-bit Windows bot DLLs and 64-bit research builds (no pointer-sized fields anywhere).
#pragma once

#include <cstdint>
#include <limits>

namespace staralgo {

/// A game frame (about 1/24 s at "Fastest"). Signed so differences are natural.
using Frame = std::int32_t;

/// A frame that never comes: the end frame of orders that do not end (buildings). Kept well
/// below INT32_MAX so that `kFrameNever + duration` cannot overflow.
inline constexpr Frame kFrameNever = std::numeric_limits<Frame>::max() / 4;

/// Adds a duration to a frame, saturating at kFrameNever (the original overflowed here).
constexpr Frame frame_add(Frame a, Frame b) noexcept {
  const std::int64_t s = static_cast<std::int64_t>(a) + b;
  return s >= kFrameNever ? kFrameNever : static_cast<Frame>(s);
}

/// BWAPI UnitType id (0..233). The numeric ids equal BWAPI's.
using UnitTypeId = std::uint8_t;
inline constexpr int kMaxUnitTypes = 256;

/// A region of the region graph (0..kMaxRegions-1).
using RegionId = std::uint16_t;
inline constexpr RegionId kNoRegion = 0xFFFF;
inline constexpr int kMaxRegions = 1024;

/// A chokepoint of the region graph.
using ChokeId = std::uint16_t;

/// The two sides. Max is the searching player ("friendly"), Min its opponent.
enum class Player : std::uint8_t { kMax = 0, kMin = 1, kNone = 2 };

constexpr Player opponent(Player p) noexcept {
  return p == Player::kMax ? Player::kMin : (p == Player::kMin ? Player::kMax : Player::kNone);
}
constexpr int index_of(Player p) noexcept { return static_cast<int>(p); }

/// A point in pixels on the map.
struct Position {
  float x = 0.0f;
  float y = 0.0f;
  friend bool operator==(const Position&, const Position&) = default;
};

}  // namespace staralgo
