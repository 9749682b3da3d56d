// STARALGO_DCHECK(cond): an invariant of a hot path, checked in debug builds only (the debug,
// asan-ubsan and tsan presets, so the sanitizer runs in .ci/run check them too) and compiled
// away under NDEBUG — release builds, which is what bots ship, contain no checks and can never
// abort their host through one. The expression must have no side effects: under NDEBUG it is
// still compiled (so it cannot rot) but never evaluated.
//
// A failed check prints the expression and its place and aborts: it is a bug in staralgo, not a
// bad input (bad input raises staralgo::Error at the API boundary).
#pragma once

#include <cstdio>
#include <cstdlib>

namespace staralgo::detail {

[[noreturn]] inline void dcheck_failed(const char* expr, const char* file, int line) noexcept {
  std::fprintf(stderr, "staralgo: invariant failed: %s (%s:%d)\n", expr, file, line);
  std::abort();
}

}  // namespace staralgo::detail

#ifdef NDEBUG
#define STARALGO_DCHECK(cond) static_cast<void>(sizeof(!(cond)))
#else
#define STARALGO_DCHECK(cond) ((cond) ? static_cast<void>(0) : ::staralgo::detail::dcheck_failed(#cond, __FILE__, __LINE__))
#endif
