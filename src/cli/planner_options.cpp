#include "planner_options.h"

#include <fmt/format.h>

#include <charconv>
#include <string_view>

#include "staralgo/core/error.h"

namespace staralgo::cli {

namespace {

double to_number(std::string_view key, std::string_view v) {
  double out = 0;
  const auto* end = v.data() + v.size();
  const auto r = std::from_chars(v.data(), end, out);
  if (r.ec != std::errc() || r.ptr != end) throw InvalidArgument(fmt::format("spec key '{}': '{}' is not a number", key, v));
  return out;
}

int to_int(std::string_view key, std::string_view v) {
  const double d = to_number(key, v);
  if (d != static_cast<int>(d)) throw InvalidArgument(fmt::format("spec key '{}': '{}' is not an integer", key, v));
  return static_cast<int>(d);
}

}  // namespace

search::ParallelMode parse_parallel(const std::string& text) {
  if (text == "root") return search::ParallelMode::kRoot;
  if (text == "tree") return search::ParallelMode::kTree;
  throw InvalidArgument(fmt::format("parallel mode '{}': expected root or tree", text));
}

void apply_spec(const std::string& spec, planner::PlannerConfig& c) {
  const auto colon = spec.find(':');
  c.algorithm = spec.substr(0, colon);
  if (colon == std::string::npos) return;
  std::string_view rest(spec);
  rest.remove_prefix(colon + 1);
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos) throw InvalidArgument(fmt::format("spec '{}': '{}' is not key=value", spec, item));
    const std::string_view k = item.substr(0, eq), v = item.substr(eq + 1);
    if (k == "threads") c.threads = to_int(k, v);
    else if (k == "seed") c.seed = static_cast<std::uint64_t>(to_int(k, v));
    else if (k == "c") c.mctscd.exploration_c = to_number(k, v);
    else if (k == "eps") c.mctscd.epsilon = to_number(k, v);
    else if (k == "horizon") c.horizon = c.mctscd.horizon_frames = c.negamax.horizon_frames = to_int(k, v);
    else if (k == "max_depth") c.mctscd.max_depth = to_int(k, v);
    else if (k == "parallel") c.mctscd.parallel = parse_parallel(std::string(v));
    else if (k == "policy") {
      if (v == "ucb1") c.tree_policy = search::TreePolicy::kUcb1;
      else if (v == "egreedy") c.tree_policy = search::TreePolicy::kEpsilonGreedy;
      else if (v == "informed") c.tree_policy = search::TreePolicy::kInformedEpsilonGreedy;
      else throw InvalidArgument(fmt::format("spec key 'policy': '{}' is not ucb1, egreedy or informed", v));
    } else if (k == "playouts") {
      if (v == "informed") c.mctscd.informed_playouts = true;
      else if (v == "uniform") c.mctscd.informed_playouts = false;
      else throw InvalidArgument(fmt::format("spec key 'playouts': '{}' is not informed or uniform", v));
    } else if (k == "final") {
      if (v == "visits") c.mctscd.final_choice = search::FinalChoice::kMostVisited;
      else if (v == "mean") c.mctscd.final_choice = search::FinalChoice::kBestMean;
      else throw InvalidArgument(fmt::format("spec key 'final': '{}' is not visits or mean", v));
    } else if (k == "depth") {
      // negamax-classic has its own (small) fixed depth; negamax its deepest iteration.
      (c.algorithm == "negamax-classic" ? c.classic_depth : c.negamax.max_depth) = to_int(k, v);
    } else if (k == "children") c.negamax.max_children = to_int(k, v);
    else if (k == "tt_bits") c.negamax.tt_bits = to_int(k, v);
    else if (k == "playout_frames") c.leaf_playout = c.negamax.playout_frames = to_int(k, v);
    else if (k == "combat") {
      if (v == "sustained") c.model.combat = model::CombatModelKind::kSustained;
      else if (v == "decreased") c.model.combat = model::CombatModelKind::kDecreased;
      else if (v == "lanchester") c.model.combat = model::CombatModelKind::kLanchester;
      else throw InvalidArgument(fmt::format("spec key 'combat': '{}' is not sustained, decreased or lanchester", v));
    } else if (k == "retreat") c.model.allow_retreat = to_int(k, v) != 0;
    else if (k == "actions") {
      if (v == "scripts") c.actions = planner::ActionSpace::kScripts;
      else if (v == "orders") c.actions = planner::ActionSpace::kOrders;
      else throw InvalidArgument(fmt::format("spec key 'actions': '{}' is not scripts or orders", v));
    } else if (k == "keep") c.portfolio.keep = to_number(k, v);
    else if (k == "keep_opponent") c.portfolio.keep_opponent = to_number(k, v);
    else if (k == "stability") c.portfolio.stability = to_number(k, v);
    else if (k == "infer") c.portfolio.infer_opponent = to_int(k, v) != 0;
    else if (k == "per_squad") c.portfolio.per_squad = to_int(k, v) != 0;
    else if (k == "raid_margin") c.portfolio.scripts.raid_margin = to_number(k, v);
    else if (k == "engage_margin") c.portfolio.scripts.engage_margin = to_number(k, v);
    else if (k == "scripts") {
      // A '+'-separated subset of the portfolio, e.g. scripts=hold+advance+fall-back.
      std::uint8_t mask = 0;
      std::string_view list = v;
      while (!list.empty()) {
        const auto plus = list.find('+');
        const std::string name(list.substr(0, plus));
        list = plus == std::string_view::npos ? std::string_view() : list.substr(plus + 1);
        const model::Script sc = model::script_from_string(name.c_str());
        if (sc == model::Script::kNone)
          throw InvalidArgument(fmt::format("spec key 'scripts': '{}' is not a script (hold, advance, fall-back, gather, raid, defend, engage)", name));
        mask = static_cast<std::uint8_t>(mask | (1u << static_cast<int>(sc)));
      }
      c.portfolio.scripts.enabled = mask;
    }
    else
      throw InvalidArgument(fmt::format("spec '{}': unknown key '{}' (threads, seed, c, eps, horizon, max_depth, parallel, "
                                        "policy, playouts, final, depth, children, tt_bits, playout_frames, combat, retreat, actions, keep, scripts, "
                                        "raid_margin, engage_margin, stability, infer, per_squad, keep_opponent)",
                                        spec, k));
  }
}

}  // namespace staralgo::cli
