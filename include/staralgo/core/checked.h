// Numbers from outside the library (files, options, snapshots, specs) become program values
// here: finite, integral where they must be, and inside a stated range — checked before any
// cast, so an out-of-range input is a named error and never undefined behaviour or a silently
// wrapped value. Loaders raise ParseError (a malformed file), API checks InvalidArgument.
#pragma once

#include <string_view>

namespace staralgo {

enum class InputError { kParse, kInvalidArgument };

/// `v` when it is an integer in [lo, hi]; else throws "<what> = <v>: not an integer" or
/// "<what> = <v>: outside lo..hi".
long long checked_integer(double v, long long lo, long long hi, std::string_view what, InputError kind = InputError::kParse);
/// `v` when it is finite and in [lo, hi]; else throws "<what> = <v>: not finite" or
/// "<what> = <v>: outside [lo, hi]".
double checked_number(double v, double lo, double hi, std::string_view what, InputError kind = InputError::kParse);

}  // namespace staralgo
