// `staralgo bench [--data DIR] [--json] [--expect FILE] [--write FILE]`: the behaviour
// signature. A fixed set of planning problems (every bundled scenario, both sides) is solved
// under iteration caps by mctscd, negamax and simulate-retreat; the totals of iterations and
// nodes and a hash of every chosen order form a fingerprint of search behaviour. It changes only
// when behaviour changes (rules, policies, parameters, tie-breaks), not with machine speed.
// When a change is meant to alter behaviour, re-run with --write data/bench_signature.json and
// commit the new file with the change; a ctest test compares against it.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "json_output.h"
#include "map_source.h"
#include "staralgo/core/clock.h"
#include "staralgo/core/error.h"
#include "staralgo/planner/planner.h"

namespace staralgo::cli {

namespace {

struct BenchOptions {
  std::string data, expect, write;  // data empty: find_data()
  bool json = false;
};

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xFF;
      h *= 1099511628211ull;
    }
  }
  void add(const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    add(s.size());
  }
};

// The data folder when --data is not given: ./data when it holds scenarios/, else the installed
// data (share/staralgo), else the source tree this binary was built from — so `staralgo bench`
// works from any directory.
std::string find_data() {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* dir : {"data", STARALGO_INSTALLED_DATA_DIR, STARALGO_SOURCE_DATA_DIR})
    if (fs::is_directory(fs::path(dir) / "scenarios", ec)) return dir;
  throw InvalidArgument(fmt::format("no data folder: none of ./data, {}, {} holds scenarios/ (give --data DIR)", STARALGO_INSTALLED_DATA_DIR,
                                    STARALGO_SOURCE_DATA_DIR));
}

nlohmann::ordered_json signature(const std::string& data) {
  std::error_code ec;
  if (!std::filesystem::is_directory(data + "/scenarios", ec))
    throw InvalidArgument(fmt::format("--data {}: no scenarios/ folder there", data));
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(data + "/scenarios"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InvalidArgument(fmt::format("{}/scenarios: no scenario files", data));
  struct Algo {
    const char* name;
    std::uint64_t cap;
  };
  const Algo algos[] = {{"mctscd", 300}, {"negamax", 3000}, {"simulate-retreat", 1}};
  Fnv hash;
  std::uint64_t iterations = 0, nodes = 0, plans = 0;
  const std::int64_t t0 = now_ns();
  for (const std::string& f : files) {
    const MapSource map = load_map_source(planner::scenario_map(f));
    const planner::Scenario sc = planner::load_scenario(f, map.graph);
    for (int side = 0; side < 2; ++side)
      for (const Algo& a : algos) {
        planner::PlannerConfig cfg;
        cfg.algorithm = a.name;
        cfg.seed = 1;
        planner::Planner p(map.graph, cfg);
        if (map.locate) p.set_region_locator(map.locate);
        const planner::Plan plan = p.plan(sc.snapshot(side), SearchBudget::capped(a.cap));
        hash.add(sc.name);
        hash.add(static_cast<std::uint64_t>(side));
        hash.add(std::string(a.name));
        for (const auto& o : plan.orders) {
          hash.add(static_cast<std::uint64_t>(o.squad));
          hash.add(static_cast<std::uint64_t>(o.order));
          hash.add(static_cast<std::uint64_t>(o.target_region));
        }
        iterations += plan.stats.iterations;
        nodes += plan.stats.nodes;
        ++plans;
      }
  }
  nlohmann::ordered_json j = json_header("staralgo-bench");
  j["signature"] = fmt::format("{:016x}", hash.h);
  j["plans"] = plans;
  j["iterations"] = iterations;
  j["nodes"] = nodes;
  j["scenarios"] = files.size();
  j["elapsed_ms"] = (now_ns() - t0) / 1e6;
  return j;
}

int run_bench(const BenchOptions& o) {
  const nlohmann::ordered_json j = signature(o.data.empty() ? find_data() : o.data);
  if (!o.write.empty()) {
    nlohmann::ordered_json keep = j;
    keep.erase("elapsed_ms");
    std::ofstream f(o.write);
    if (!f) throw Error(fmt::format("{}: cannot write", o.write));
    f << keep.dump(2) << "\n";
  }
  if (o.json) fmt::print("{}\n", j.dump());
  else
    fmt::print("behaviour signature {} ({} plans, {} iterations, {} nodes, {} scenarios, {:.0f} ms)\n", j["signature"].get<std::string>(),
               j["plans"].get<std::uint64_t>(), j["iterations"].get<std::uint64_t>(), j["nodes"].get<std::uint64_t>(),
               j["scenarios"].get<std::size_t>(), j["elapsed_ms"].get<double>());
  if (!o.expect.empty()) {
    std::ifstream f(o.expect);
    if (!f) throw Error(fmt::format("{}: cannot read the expected signature", o.expect));
    std::stringstream ss;
    ss << f.rdbuf();
    nlohmann::ordered_json want;  // the same type as j: comparing json with ordered_json is ambiguous
    try {
      want = nlohmann::ordered_json::parse(ss.str());
    } catch (const nlohmann::json::exception& e) {
      throw ParseError(fmt::format("{}: malformed JSON: {}", o.expect, e.what()));
    }
    for (const char* k : {"signature", "plans", "iterations", "nodes"})
      if (!want.contains(k) || want[k] != j[k]) {
        std::fprintf(stderr, "staralgo bench: behaviour changed: %s is %s, %s expects %s\n", k, j[k].dump().c_str(), o.expect.c_str(),
                     want.contains(k) ? want[k].dump().c_str() : "(missing)");
        return 1;
      }
    fmt::print("matches {}\n", o.expect);
  }
  return 0;
}

}  // namespace

Command register_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand("bench", "Behaviour signature: fixed problems under iteration caps (see docs/benchmarks.md)");
  sub->add_option("--data", o->data, "The data folder holding scenarios/ (default: ./data, else the installed or source data)");
  sub->add_option("--expect", o->expect, "Compare with this signature file; exit 1 when behaviour changed");
  sub->add_option("--write", o->write, "Write the signature file");
  sub->add_flag("--json", o->json, "Print JSON");
  return {sub, [o] { return run_bench(*o); }};
}

}  // namespace staralgo::cli
