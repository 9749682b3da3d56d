// Algorithm specs: "name[:key=value,...]" names a planning algorithm and sets its parameters,
// e.g. "mctscd:c=0.7,parallel=tree" or "negamax:depth=8". Every algorithm describes itself — a
// one-line description and a schema of its keys (type, default, range, help) — and specs are
// checked against that schema, so a key the algorithm does not have, a value of the wrong type
// or one out of range is an error naming the key (with the valid keys listed). `staralgo
// algorithms` prints the catalogue from the same schema.
//
// Keys every algorithm takes (planner keys, applied to the PlannerConfig around the spec):
// threads, seed, combat, retreat, convoy, siege. They override the config's own fields.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace staralgo::planner {

enum class ParamType : unsigned char {
  kInt,     ///< an integer in [min, max]
  kReal,    ///< a finite number in [min, max]
  kBool,    ///< 0/1, true/false, on/off
  kChoice,  ///< one of `choices`
  kList,    ///< '+'-separated members of `choices`, e.g. hold+advance
};

/// One key of an algorithm's schema.
struct ParamInfo {
  std::string key;
  ParamType type = ParamType::kInt;
  std::string default_value;         ///< as it would be written in a spec ("auto": chosen by other keys)
  double min = 0, max = 0;           ///< kInt, kReal
  std::vector<std::string> choices;  ///< kChoice, kList
  std::string help;
  /// "int in 1..16", "one of ucb1, egreedy, informed", ...
  std::string describe_type() const;
};

struct AlgorithmInfo {
  std::string name;
  std::string description;
  std::vector<ParamInfo> params;  ///< the algorithm's own keys (planner keys: planner_params())
};

/// One checked key=value of a spec.
struct SpecSetting {
  std::string key;
  std::string text;                ///< as written
  double number = 0;               ///< kInt, kReal, kBool (0 or 1), kChoice (index)
  long long integer = 0;           ///< kInt (exact, also beyond 2^53)
  std::vector<int> members;        ///< kList: indices into the key's choices
};

/// A parsed and checked spec.
struct AlgorithmSpec {
  std::string algorithm;           ///< a registered name
  std::vector<SpecSetting> settings;  ///< in the order written (a repeated key: the last wins)
  /// The last setting of `key`, or nullptr.
  const SpecSetting* find(std::string_view key) const noexcept;
  /// The spec written back ("name:key=value,...").
  std::string to_string() const;
};

/// Parses and checks "name[:key=value,...]". Throws InvalidArgument naming the bad part: an
/// unknown algorithm (listing the known ones), an item that is not key=value, a key the
/// algorithm does not take (listing its keys), a value of the wrong type or out of range.
AlgorithmSpec parse_algorithm_spec(std::string_view text);

/// Every registered algorithm, in a fixed order.
const std::vector<AlgorithmInfo>& algorithm_catalog();
/// nullptr when the name is unknown.
const AlgorithmInfo* find_algorithm(std::string_view name) noexcept;
/// The keys every algorithm takes (threads, seed, combat, retreat, convoy, siege).
const std::vector<ParamInfo>& planner_params();
/// The catalogue as text: each algorithm with its description and keys (type, default, help).
std::string algorithms_help();

}  // namespace staralgo::planner
