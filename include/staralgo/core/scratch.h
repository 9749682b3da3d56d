// Scratch<T, N>: room for up to N values of T on the stack that is not initialised. The hot
// paths build small lists (a squad's orders, a fight's combatants) in arrays sized for the
// worst case; default member initialisers would write the whole array on every call, although
// only the entries the caller writes are ever read.
#pragma once

#include <type_traits>

#include "staralgo/core/check.h"

namespace staralgo {

template <class T, int N>
class Scratch {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "Scratch holds plain values only");

 public:
  Scratch() noexcept {}
  T* data() noexcept { return v_; }
  const T* data() const noexcept { return v_; }
  T& operator[](int i) noexcept {
    STARALGO_DCHECK(i >= 0 && i < N);
    return v_[i];
  }
  const T& operator[](int i) const noexcept {
    STARALGO_DCHECK(i >= 0 && i < N);
    return v_[i];
  }
  static constexpr int capacity() noexcept { return N; }

 private:
  union {
    T v_[N];
  };
};

}  // namespace staralgo
