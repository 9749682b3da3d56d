// Algorithm spec strings ("mctscd:c=0.7,parallel=tree") and upgrade strings: parsed, validated
// as a planner configuration, and an accepted spec printed and re-parsed to the same spec.
#include "fuzz_input.h"
#include "staralgo/model/upgrades.h"
#include "staralgo/planner/algorithm_spec.h"
#include "staralgo/planner/planner.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace staralgo;
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_clean([&] {
    const planner::AlgorithmSpec spec = planner::parse_algorithm_spec(text);
    if (planner::parse_algorithm_spec(spec.to_string()).to_string() != spec.to_string()) __builtin_trap();
    planner::PlannerConfig cfg;
    cfg.algorithm = text;
    cfg.validate();
  });
  fuzz::expect_clean([&] { (void)model::parse_upgrades(text); });
  return 0;
}
