// Every JSON the CLI prints starts with its format name and the library version, so a reader can
// tell what it holds and which build wrote it; docs/schemas/<format>.schema.json describes each
// (a ctest case validates real output against them).
#pragma once

#include <nlohmann/json.hpp>

#include "staralgo/core/version.h"

namespace staralgo::cli {

inline nlohmann::ordered_json json_header(const char* format) {
  return nlohmann::ordered_json{{"format", format}, {"version", staralgo::version()}};
}

}  // namespace staralgo::cli
