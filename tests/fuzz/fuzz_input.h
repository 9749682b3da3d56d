// What every fuzz target shares: the input as text, and the rule that only the library's own
// errors (staralgo::Error and its subclasses, each naming the problem) may leave a loader. Any
// other exception escapes the target, so libFuzzer reports it as a crash, as do the sanitizers'
// findings.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "staralgo/core/error.h"

namespace staralgo::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) { return {reinterpret_cast<const char*>(data), size}; }

/// Runs `f`; a staralgo::Error is the expected answer to bad input (its message must say
/// something), anything else propagates.
/// With STARALGO_FUZZ_VERBOSE set, each outcome is printed (to see what a corpus exercises).
template <class F>
void expect_clean(F&& f) {
  static const bool verbose = std::getenv("STARALGO_FUZZ_VERBOSE") != nullptr;
  try {
    f();
    if (verbose) std::fprintf(stderr, "  accepted\n");
  } catch (const Error& e) {
    if (std::string_view(e.what()).empty()) __builtin_trap();  // an error must name the problem
    if (verbose) std::fprintf(stderr, "  error: %.200s\n", e.what());
  }
}

/// The two parts of an input split at the first `sep` (all of it and "" when absent).
inline std::pair<std::string, std::string> split(const std::string& s, std::string_view sep) {
  const std::size_t k = s.find(sep);
  if (k == std::string::npos) return {s, ""};
  return {s.substr(0, k), s.substr(k + sep.size())};
}

}  // namespace staralgo::fuzz
