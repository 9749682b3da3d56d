// Planner options shared by `plan`, `arena` and `bench`: the algorithm spec "algo[:key=value,...]"
// and the command-line flags that map onto PlannerConfig.
#pragma once

#include <string>

#include "staralgo/planner/planner.h"

namespace staralgo::cli {

/// Applies "algo[:key=value,...]" to `config` (keys in docs/formats.md, e.g. threads, c, eps,
/// parallel, policy, horizon, depth, children, seed, combat). Throws InvalidArgument naming the
/// bad key or value.
void apply_spec(const std::string& spec, planner::PlannerConfig& config);
/// "root" / "tree".
search::ParallelMode parse_parallel(const std::string& text);

}  // namespace staralgo::cli
