// Hit points in fixed point, 1/256 of a point: the unit Brood War itself keeps hit points and
// shields in. Integer arithmetic keeps states comparable and hashable bit for bit.
#pragma once

#include <cmath>
#include <cstdint>

namespace staralgo {

/// Hit points (plus shields) in 1/256 points.
using HitPoints = std::int32_t;
inline constexpr HitPoints kHpOne = 256;

constexpr HitPoints hp_from_points(double points) noexcept {
  return static_cast<HitPoints>(points * kHpOne + (points >= 0 ? 0.5 : -0.5));
}
constexpr double hp_to_points(HitPoints hp) noexcept { return static_cast<double>(hp) / kHpOne; }

}  // namespace staralgo
