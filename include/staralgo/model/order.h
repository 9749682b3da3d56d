// Abstract orders a group can carry, and an action (order + target region).
#pragma once

#include <cstdint>

#include "staralgo/core/types.h"

namespace staralgo::model {

/// What a group is doing. The search generates all but kNothing for mobile groups.
enum class Order : std::uint8_t {
  kNothing = 0,  ///< buildings: never end, never move
  kIdle = 1,     ///< hold the region for `idle_frames` (fights back if attacked)
  kMove = 2,     ///< travel to an adjacent region (air neighbour for flyers)
  kAttack = 3,   ///< fight in the own region until the combat is decided
  kRetreat = 4,  ///< leave a fight for the nearest friendly-held region (ground path)
};
inline constexpr int kOrderCount = 5;

const char* to_string(Order o) noexcept;

/// An order with its target region (the own region for Idle, Attack and Nothing).
struct Action {
  Order order = Order::kIdle;
  RegionId target = 0;
  friend bool operator==(const Action&, const Action&) = default;
};

}  // namespace staralgo::model
