// The algorithm registry, the planner keys every algorithm takes, and the spec parser that checks
// "name[:key=value,...]" against the schemas. Adding an algorithm: its own file (settings,
// schema, factory, an Algorithm entry) and one line in algorithm_registry() below.
#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "param_schema.h"
#include "staralgo/core/error.h"
#include "strategy.h"

namespace staralgo::planner {

// Each algorithm's file defines its entry.
const Algorithm& mctscd_algorithm();
const Algorithm& negamax_algorithm();
const Algorithm& negamax_classic_algorithm();
const Algorithm& random_algorithm();
const Algorithm& hold_algorithm();
const Algorithm& attack_nearest_algorithm();
const Algorithm& simulate_retreat_algorithm();

const std::vector<const Algorithm*>& algorithm_registry() {
  static const std::vector<const Algorithm*> registry = {
      &mctscd_algorithm(),     &negamax_algorithm(),        &negamax_classic_algorithm(), &random_algorithm(),
      &hold_algorithm(),       &attack_nearest_algorithm(), &simulate_retreat_algorithm(),
  };
  return registry;
}

const Algorithm* find_registered(std::string_view name) noexcept {
  for (const Algorithm* a : algorithm_registry())
    if (a->info.name == name) return a;
  return nullptr;
}

namespace {

const ParamSchema<PlannerConfig>& planner_schema() {
  static const ParamSchema<PlannerConfig> s = [] {
    ParamSchema<PlannerConfig> t;
    t.number("threads", 1, 16, "search workers (MCTSCD; the other algorithms use one)", [](PlannerConfig& c) -> auto& { return c.threads; });
    t.number("seed", 0, 9.2e18, "seed of every randomised choice", [](PlannerConfig& c) -> auto& { return c.seed; });
    t.choice<model::CombatModelKind>("combat", "the combat model of the planner's forward model",
                                     {{"decreased", model::CombatModelKind::kDecreased},
                                      {"sustained", model::CombatModelKind::kSustained},
                                      {"lanchester", model::CombatModelKind::kLanchester}},
                                     [](PlannerConfig& c) -> auto& { return c.model.combat; });
    t.flag("retreat", "groups in contact may retreat (0: the original's forced attack)",
           [](PlannerConfig& c) -> auto& { return c.model.allow_retreat; });
    t.flag("convoy", "groups sent together travel at the slowest one's pace", [](PlannerConfig& c) -> auto& { return c.model.convoy; });
    t.flag("siege", "Siege Tanks in tank mode are assumed to siege when they fight",
           [](PlannerConfig& c) -> auto& { return c.model.damage.tanks_fight_sieged; });
    t.flag("memo", "the forward model reuses fight answers already computed on this thread (0: simulate every fight; same plans)",
           [](PlannerConfig& c) -> auto& { return c.model.memo_fights; });
    t.flag("quiet_exits", "a group leaving a region with no enemy ends its exposure there without a step of its own (0: a step at every exposure's end)",
           [](PlannerConfig& c) -> auto& { return c.model.skip_quiet_exits; });
    t.number("concentration", 0, 1, "weight of the army-concentration term in the evaluation (0: material only)",
             [](PlannerConfig& c) -> auto& { return c.evaluation.concentration; });
    t.number("threat", 0, 1, "weight of the threat term: buildings a stronger enemy army can reach count as partly lost (0: off)",
             [](PlannerConfig& c) -> auto& { return c.evaluation.threat; });
    t.number("threat_frames", 0, 86400, "how far ahead (travel frames) the threat term looks",
             [](PlannerConfig& c) -> auto& { return c.evaluation.threat_frames; });
    return t;
  }();
  return s;
}

std::string join_keys(const std::vector<ParamInfo>& params) {
  std::string out;
  for (const ParamInfo& p : params) out += (out.empty() ? "" : ", ") + p.key;
  return out.empty() ? "none" : out;
}

std::string known_algorithms() {
  std::string out;
  for (const Algorithm* a : algorithm_registry()) out += (out.empty() ? "" : ", ") + a->info.name;
  return out;
}

// Checks `value` against `p` and fills `out`; throws InvalidArgument naming the key.
void convert(std::string_view spec, const ParamInfo& p, std::string_view value, SpecSetting& out) {
  const auto fail = [&](const std::string& why) {
    throw InvalidArgument(fmt::format("spec '{}': key '{}' = '{}': {} (expected {})", spec, p.key, value, why, p.describe_type()));
  };
  out.text = std::string(value);
  const char* end = value.data() + value.size();
  switch (p.type) {
    case ParamType::kInt: {
      long long v = 0;
      const auto r = std::from_chars(value.data(), end, v);
      if (value.empty() || r.ec == std::errc::result_out_of_range) fail("not an integer in range");
      if (r.ec != std::errc() || r.ptr != end) fail("not an integer");
      if (static_cast<double>(v) < p.min || static_cast<double>(v) > p.max) fail("out of range");
      out.integer = v;
      out.number = static_cast<double>(v);
      return;
    }
    case ParamType::kReal: {
      double v = 0;
      const auto r = std::from_chars(value.data(), end, v);
      if (value.empty() || r.ec != std::errc() || r.ptr != end) fail("not a number");
      if (!std::isfinite(v)) fail("not finite");
      if (v < p.min || v > p.max) fail("out of range");
      out.number = v;
      return;
    }
    case ParamType::kBool:
      if (value == "1" || value == "true" || value == "on" || value == "yes") out.number = 1;
      else if (value == "0" || value == "false" || value == "off" || value == "no") out.number = 0;
      else fail("not a boolean");
      return;
    case ParamType::kChoice:
      for (std::size_t k = 0; k < p.choices.size(); ++k)
        if (p.choices[k] == value) {
          out.number = static_cast<double>(k);
          return;
        }
      fail("not a choice");
      return;
    case ParamType::kList: {
      std::string_view rest = value;
      for (;;) {
        const auto plus = rest.find('+');
        const std::string_view item = rest.substr(0, plus);
        if (item.empty()) fail("empty member");
        int found = -1;
        for (std::size_t k = 0; k < p.choices.size(); ++k)
          if (p.choices[k] == item) found = static_cast<int>(k);
        if (found < 0) fail(fmt::format("'{}' is not a member", item));
        out.members.push_back(found);
        if (plus == std::string_view::npos) return;
        rest = rest.substr(plus + 1);
      }
    }
  }
}

}  // namespace

std::string ParamInfo::describe_type() const {
  const auto join = [&] {
    std::string out;
    for (const std::string& c : choices) out += (out.empty() ? "" : ", ") + c;
    return out;
  };
  switch (type) {
    case ParamType::kInt:
      return fmt::format("an integer in {}..{}", schema_detail::show_number(min), schema_detail::show_number(max));
    case ParamType::kReal:
      return fmt::format("a number in [{}, {}]", schema_detail::show_number(min), schema_detail::show_number(max));
    case ParamType::kBool: return "0 or 1";
    case ParamType::kChoice: return "one of " + join();
    case ParamType::kList: return "'+'-separated members of " + join();
  }
  return {};
}

const SpecSetting* AlgorithmSpec::find(std::string_view key) const noexcept {
  const SpecSetting* hit = nullptr;
  for (const SpecSetting& s : settings)
    if (s.key == key) hit = &s;
  return hit;
}

std::string AlgorithmSpec::to_string() const {
  std::string out = algorithm;
  for (std::size_t i = 0; i < settings.size(); ++i) out += fmt::format("{}{}={}", i == 0 ? ":" : ",", settings[i].key, settings[i].text);
  return out;
}

AlgorithmSpec parse_algorithm_spec(std::string_view text) {
  AlgorithmSpec spec;
  const auto colon = text.find(':');
  const std::string_view name = text.substr(0, colon);
  const Algorithm* algo = find_registered(name);
  if (!algo) throw InvalidArgument(fmt::format("spec '{}': unknown algorithm '{}' (known: {})", text, name, known_algorithms()));
  spec.algorithm = algo->info.name;
  if (colon == std::string_view::npos) return spec;
  std::string_view rest = text.substr(colon + 1);
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw InvalidArgument(fmt::format("spec '{}': '{}' is not key=value", text, item));
    const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    const ParamInfo* info = nullptr;
    for (const ParamInfo& p : algo->info.params)
      if (p.key == key) info = &p;
    for (const ParamInfo& p : planner_params())
      if (!info && p.key == key) info = &p;
    if (!info)
      throw InvalidArgument(fmt::format("spec '{}': {} has no key '{}' (its keys: {}; every algorithm's: {})", text, spec.algorithm, key,
                                        join_keys(algo->info.params), join_keys(planner_params())));
    SpecSetting s;
    s.key = std::string(key);
    convert(text, *info, value, s);
    spec.settings.push_back(std::move(s));
    if (comma != std::string_view::npos && rest.empty()) throw InvalidArgument(fmt::format("spec '{}': ends with ','", text));
  }
  return spec;
}

const std::vector<AlgorithmInfo>& algorithm_catalog() {
  static const std::vector<AlgorithmInfo> catalog = [] {
    std::vector<AlgorithmInfo> out;
    for (const Algorithm* a : algorithm_registry()) out.push_back(a->info);
    return out;
  }();
  return catalog;
}

const AlgorithmInfo* find_algorithm(std::string_view name) noexcept {
  const Algorithm* a = find_registered(name);
  return a ? &a->info : nullptr;
}

const std::vector<ParamInfo>& planner_params() { return planner_schema().infos(); }

void apply_planner_keys(const AlgorithmSpec& spec, PlannerConfig& config) { planner_schema().apply(spec, config); }

std::string algorithms_help() {
  const auto keys = [](const std::vector<ParamInfo>& params) {
    std::string out;
    for (const ParamInfo& p : params) out += fmt::format("    {}={}  ({})\n        {}\n", p.key, p.default_value, p.describe_type(), p.help);
    return out;
  };
  std::string out = "Algorithm specs: name[:key=value,...], e.g. mctscd:c=0.7,parallel=tree\n";
  for (const AlgorithmInfo& a : algorithm_catalog()) {
    out += fmt::format("\n{} — {}\n", a.name, a.description);
    out += a.params.empty() ? "    (no keys of its own)\n" : keys(a.params);
  }
  out += "\nKeys every algorithm takes (they override the planner's own settings):\n" + keys(planner_params());
  return out;
}

}  // namespace staralgo::planner
