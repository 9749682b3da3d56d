// A small, fast, seedable random generator (xoshiro128++ style state, splitmix seeding).
//
// One per worker, seeded from (root seed, worker index): runs with a seed and an iteration cap
// are reproducible. Not thread-safe: never share an instance between threads.
#pragma once

#include <cstdint>

namespace staralgo {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0x5EED, std::uint64_t stream = 0) noexcept { reseed(seed, stream); }

  void reseed(std::uint64_t seed, std::uint64_t stream = 0) noexcept {
    std::uint64_t z = seed ^ (stream * 0x9E3779B97F4A7C15ull);
    for (auto& w : s_) w = static_cast<std::uint32_t>(splitmix(z) >> 16);
    if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;
  }

  /// Next 32 random bits.
  std::uint32_t next() noexcept {
    const std::uint32_t result = rotl(s_[0] + s_[3], 7) + s_[0];
    const std::uint32_t t = s_[1] << 9;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 11);
    return result;
  }

  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias below 2^-32 * n).
  std::uint32_t below(std::uint32_t n) noexcept {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(next()) * n) >> 32);
  }

  /// Uniform double in [0, 1).
  double uniform() noexcept { return (next() >> 8) * (1.0 / 16777216.0); }

 private:
  static std::uint32_t rotl(std::uint32_t x, int k) noexcept { return (x << k) | (x >> (32 - k)); }
  static std::uint64_t splitmix(std::uint64_t& z) noexcept {
    std::uint64_t r = (z += 0x9E3779B97F4A7C15ull);
    r = (r ^ (r >> 30)) * 0xBF58476D1CE4E5B9ull;
    r = (r ^ (r >> 27)) * 0x94D049BB133111EBull;
    return r ^ (r >> 31);
  }
  std::uint32_t s_[4];
};

}  // namespace staralgo
