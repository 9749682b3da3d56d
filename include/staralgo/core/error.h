// Errors thrown at the API boundary (loading data, validating inputs and parameters).
//
// The search hot path never throws. Everything the library throws derives from staralgo::Error,
// so a bot can catch one type; the library itself never calls abort() or exit().
#pragma once

#include <stdexcept>
#include <string>

namespace staralgo {

/// Base of every staralgo exception.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Malformed input data: a file, a JSON document, a CSV table. The message names the source,
/// the line (when there is one) and the field.
class ParseError : public Error {
 public:
  using Error::Error;
};

/// An input that is well formed but inconsistent or out of range (a dangling id, a negative
/// width, NaN hit points, an unknown unit type, a parameter outside its range).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// A fixed capacity of the model was exceeded (too many groups, regions...).
class CapacityError : public Error {
 public:
  using Error::Error;
};

}  // namespace staralgo
