#include "staralgo/core/checked.h"

#include <fmt/format.h>

#include <cmath>

#include "staralgo/core/error.h"

namespace staralgo {

namespace {
[[noreturn]] void fail(InputError kind, const std::string& message) {
  if (kind == InputError::kParse) throw ParseError(message);
  throw InvalidArgument(message);
}
}  // namespace

long long checked_integer(double v, long long lo, long long hi, std::string_view what, InputError kind) {
  if (!std::isfinite(v) || v != std::floor(v)) fail(kind, fmt::format("{} = {}: not an integer", what, v));
  // Compare as doubles first: a value beyond the long long range must not reach the cast.
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) fail(kind, fmt::format("{} = {}: outside {}..{}", what, v, lo, hi));
  const long long i = static_cast<long long>(v);
  if (i < lo || i > hi) fail(kind, fmt::format("{} = {}: outside {}..{}", what, i, lo, hi));
  return i;
}

double checked_number(double v, double lo, double hi, std::string_view what, InputError kind) {
  if (!std::isfinite(v)) fail(kind, fmt::format("{} = {}: not finite", what, v));
  if (v < lo || v > hi) fail(kind, fmt::format("{} = {}: outside [{}, {}]", what, v, lo, hi));
  return v;
}

}  // namespace staralgo
