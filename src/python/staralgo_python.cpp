// The Python module `staralgo` (pybind11): map analysis, the Planner, fights, the unit catalog,
// scenarios, matches and the match statistics, for experiments run from Python.
//
// An outer ring like the CLI: it calls only the public API. Values cross as plain Python data —
// snapshots and plans as dicts, positions as (x, y) tuples, records as lists of dicts ready for
// pandas — so nothing here needs a Python-side mirror of our structs. Dicts are read strictly:
// an unknown key is an error naming it and the known ones, as the JSON loaders do. The library's
// exceptions arrive as staralgo.Error and its subclasses (InvalidArgument, ParseError,
// CapacityError) carrying the library's message; searches and games release the GIL.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "staralgo/core/budget.h"
#include "staralgo/core/error.h"
#include "staralgo/core/version.h"
#include "staralgo/mapping/map_analyzer.h"
#include "staralgo/mapping/walk_grid.h"
#include "staralgo/model/fight.h"
#include "staralgo/model/unit_catalog.h"
#include "staralgo/model/upgrades.h"
#include "staralgo/planner/algorithm_spec.h"
#include "staralgo/planner/match.h"
#include "staralgo/planner/match_stats.h"
#include "staralgo/planner/pictures.h"
#include "staralgo/planner/planner.h"
#include "staralgo/planner/scenario.h"

namespace py = pybind11;

namespace staralgo::python {
namespace {

using model::Order;
using model::RegionGraph;
using model::UnitCatalog;

// ---- reading Python values -----------------------------------------------------------------

// Every key of `d` must be one of `known`; `what` names the object in the message.
void check_keys(const py::dict& d, std::initializer_list<const char*> known, const std::string& what) {
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw InvalidArgument(fmt::format("{}: unknown key '{}' (known: {})", what, key, list));
    }
  }
}

template <class T>
T get(const py::dict& d, const char* key, const std::string& what) {
  try {
    return d[key].cast<T>();
  } catch (const py::cast_error&) {
    throw InvalidArgument(fmt::format("{}.{}: {} is not a {}", what, key, std::string(py::repr(d[key])),
                                      std::is_same_v<T, std::string> ? "string" : std::is_floating_point_v<T> ? "number" : "integer"));
  }
}

double finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw InvalidArgument(fmt::format("{} = {} is not a finite number", what, v));
  return v;
}

int bounded_int(const py::dict& d, const char* key, const std::string& what, long long lo, long long hi) {
  const long long v = get<long long>(d, key, what);
  if (v < lo || v > hi) throw InvalidArgument(fmt::format("{}.{} = {} is outside {}..{}", what, key, v, lo, hi));
  return static_cast<int>(v);
}

Position to_position(const py::handle& h, const std::string& what) {
  try {
    if (py::isinstance<py::dict>(h)) {
      const py::dict d = py::reinterpret_borrow<py::dict>(h);
      check_keys(d, {"x", "y"}, what);
      return {static_cast<float>(finite(d["x"].cast<double>(), what + ".x")), static_cast<float>(finite(d["y"].cast<double>(), what + ".y"))};
    }
    const py::sequence s = py::reinterpret_borrow<py::sequence>(h);
    if (py::len(s) != 2) throw InvalidArgument(fmt::format("{}: a position is (x, y)", what));
    return {static_cast<float>(finite(s[0].cast<double>(), what + "[0]")), static_cast<float>(finite(s[1].cast<double>(), what + "[1]"))};
  } catch (const py::cast_error&) {
    throw InvalidArgument(fmt::format("{}: {} is not a position (x, y)", what, std::string(py::repr(h))));
  }
}

RegionId to_region(const py::dict& d, const char* key, const std::string& what) {
  return static_cast<RegionId>(bounded_int(d, key, what, 0, kMaxRegions - 1));
}

Order to_order(const std::string& name, const std::string& what) {
  if (name == "move") return Order::kMove;
  if (name == "retreat") return Order::kRetreat;
  if (name == "attack") return Order::kAttack;
  if (name == "hold" || name == "idle") return Order::kIdle;
  throw InvalidArgument(fmt::format("{}: order '{}' is not move, retreat, attack or hold", what, name));
}

planner::OrderObservation to_order_observation(const py::dict& d, const std::string& what) {
  check_keys(d, {"order", "target", "target_position", "until", "issued"}, what);
  planner::OrderObservation o;
  o.order = to_order(get<std::string>(d, "order", what), what);
  if (d.contains("target")) o.target = to_region(d, "target", what);
  if (d.contains("target_position")) o.target_position = to_position(d["target_position"], what + ".target_position");
  if (d.contains("until")) o.until = bounded_int(d, "until", what, -1, kFrameNever / 2);
  if (d.contains("issued")) o.issued = bounded_int(d, "issued", what, -1, kFrameNever / 2);
  return o;
}

// A unit's type: "type" as a BWAPI name or an id, or "type_id".
void read_type(const py::dict& d, const std::string& what, int& type_id, std::string& type) {
  if (d.contains("type_id")) type_id = bounded_int(d, "type_id", what, 0, kMaxUnitTypes - 1);
  if (d.contains("type")) {
    if (py::isinstance<py::int_>(d["type"])) type_id = bounded_int(d, "type", what, 0, kMaxUnitTypes - 1);
    else type = get<std::string>(d, "type", what);
  }
  if (type_id < 0 && type.empty()) throw InvalidArgument(fmt::format("{}: needs 'type' (a name or an id) or 'type_id'", what));
}

planner::UnitObservation to_unit(const py::handle& h, const std::string& what) {
  if (!py::isinstance<py::dict>(h)) throw InvalidArgument(fmt::format("{}: a unit is a dict, not {}", what, std::string(py::repr(h))));
  const py::dict d = py::reinterpret_borrow<py::dict>(h);
  check_keys(d, {"type", "type_id", "count", "hit_points", "shields", "region", "position", "last_seen", "order"}, what);
  planner::UnitObservation u;
  read_type(d, what, u.type_id, u.type);
  if (d.contains("count")) u.count = bounded_int(d, "count", what, 1, 10000);
  if (d.contains("hit_points")) u.hit_points = static_cast<float>(finite(get<double>(d, "hit_points", what), what + ".hit_points"));
  if (d.contains("shields")) u.shields = static_cast<float>(finite(get<double>(d, "shields", what), what + ".shields"));
  if (d.contains("region")) u.region = to_region(d, "region", what);
  if (d.contains("position")) u.position = to_position(d["position"], what + ".position");
  if (u.region == kNoRegion && !u.position) throw InvalidArgument(fmt::format("{}: needs 'region' or 'position'", what));
  if (d.contains("last_seen")) u.last_seen = bounded_int(d, "last_seen", what, -1, kFrameNever / 2);
  if (d.contains("order")) u.order = to_order_observation(get<py::dict>(d, "order", what), what + ".order");
  return u;
}

std::vector<planner::UnitObservation> to_units(const py::dict& d, const char* key, const std::string& what) {
  std::vector<planner::UnitObservation> out;
  if (!d.contains(key)) return out;
  int i = 0;
  for (const auto& h : get<py::list>(d, key, what)) out.push_back(to_unit(h, fmt::format("{}.{}[{}]", what, key, i++)));
  return out;
}

model::Upgrades to_upgrades(const py::handle& h, const std::string& what) {
  if (py::isinstance<py::str>(h)) return model::parse_upgrades(h.cast<std::string>());
  if (!py::isinstance<py::dict>(h)) throw InvalidArgument(fmt::format("{}: upgrades are a dict name -> level or a string", what));
  model::Upgrades u;
  for (const auto& item : py::reinterpret_borrow<py::dict>(h)) {
    const std::string name = py::str(item.first);
    const auto up = model::upgrade_from_name(name);
    if (!up) throw InvalidArgument(fmt::format("{}: unknown upgrade '{}'", what, name));
    const int level = item.second.cast<int>();
    if (level < 0 || level > model::upgrade_max_level(*up))
      throw InvalidArgument(fmt::format("{}.{} = {} is outside 0..{}", what, name, level, model::upgrade_max_level(*up)));
    u.level[static_cast<int>(*up)] = static_cast<std::uint8_t>(level);
  }
  return u;
}

planner::Snapshot to_snapshot(const py::dict& d) {
  const std::string what = "snapshot";
  check_keys(d, {"frame", "squads", "own_buildings", "enemies", "own_upgrades", "enemy_upgrades", "production"}, what);
  planner::Snapshot s;
  if (d.contains("frame")) s.frame = bounded_int(d, "frame", what, 0, kFrameNever / 4);
  if (d.contains("squads")) {
    int i = 0;
    for (const auto& h : get<py::list>(d, "squads", what)) {
      const std::string w = fmt::format("snapshot.squads[{}]", i++);
      if (!py::isinstance<py::dict>(h)) throw InvalidArgument(fmt::format("{}: a squad is a dict", w));
      const py::dict q = py::reinterpret_borrow<py::dict>(h);
      check_keys(q, {"id", "units", "order"}, w);
      planner::SquadObservation sq;
      sq.id = bounded_int(q, "id", w, -(1LL << 31), (1LL << 31) - 1);
      sq.units = to_units(q, "units", w);
      if (q.contains("order")) sq.order = to_order_observation(get<py::dict>(q, "order", w), w + ".order");
      s.squads.push_back(std::move(sq));
    }
  }
  s.own_buildings = to_units(d, "own_buildings", what);
  s.enemies = to_units(d, "enemies", what);
  if (d.contains("own_upgrades")) s.own_upgrades = to_upgrades(d["own_upgrades"], "snapshot.own_upgrades");
  if (d.contains("enemy_upgrades")) s.enemy_upgrades = to_upgrades(d["enemy_upgrades"], "snapshot.enemy_upgrades");
  if (d.contains("production")) {
    int i = 0;
    for (const auto& h : get<py::list>(d, "production", what)) {
      const std::string w = fmt::format("snapshot.production[{}]", i++);
      const py::dict p = h.cast<py::dict>();
      check_keys(p, {"enemy", "type", "type_id", "count", "region", "position", "start", "every"}, w);
      planner::ProductionObservation po;
      read_type(p, w, po.type_id, po.type);
      if (p.contains("enemy")) po.enemy = get<bool>(p, "enemy", w);
      if (p.contains("count")) po.count = bounded_int(p, "count", w, 1, 1000);
      if (p.contains("region")) po.region = to_region(p, "region", w);
      if (p.contains("position")) po.position = to_position(p["position"], w + ".position");
      po.start = bounded_int(p, "start", w, 0, kFrameNever / 4);
      po.every = bounded_int(p, "every", w, 24, 86400);
      s.production.push_back(std::move(po));
    }
  }
  return s;
}

// ---- writing Python values -----------------------------------------------------------------

py::tuple pos(Position p) { return py::make_tuple(p.x, p.y); }

py::dict order_dict(const planner::OrderObservation& o) {
  py::dict d;
  d["order"] = model::to_string(o.order);
  if (o.target != kNoRegion) d["target"] = o.target;
  if (o.target_position) d["target_position"] = pos(*o.target_position);
  if (o.until >= 0) d["until"] = o.until;
  if (o.issued >= 0) d["issued"] = o.issued;
  return d;
}

// An observed type as a dict shows it: its BWAPI name when the id is known, else what was given.
py::object type_of(int type_id, const std::string& type) {
  const UnitCatalog& cat = UnitCatalog::standard();
  if (type_id < 0) return py::cast(type);
  return cat.contains(type_id) ? py::cast(cat.type(static_cast<UnitTypeId>(type_id)).name) : py::cast(type_id);
}

py::dict unit_dict(const planner::UnitObservation& u) {
  py::dict d;
  d["type"] = type_of(u.type_id, u.type);
  d["count"] = u.count;
  if (u.hit_points) d["hit_points"] = *u.hit_points;
  if (u.shields) d["shields"] = *u.shields;
  if (u.region != kNoRegion) d["region"] = u.region;
  if (u.position) d["position"] = pos(*u.position);
  if (u.last_seen >= 0) d["last_seen"] = u.last_seen;
  if (u.order) d["order"] = order_dict(*u.order);
  return d;
}

py::list units_list(const std::vector<planner::UnitObservation>& v) {
  py::list l;
  for (const auto& u : v) l.append(unit_dict(u));
  return l;
}

py::dict upgrades_dict(const model::Upgrades& u) {
  py::dict d;
  for (int i = 0; i < model::kUpgradeCount; ++i)
    if (u.level[i]) d[py::str(std::string(model::upgrade_name(static_cast<model::Upgrade>(i))))] = u.level[i];
  return d;
}

py::dict snapshot_dict(const planner::Snapshot& s) {
  py::dict d;
  d["frame"] = s.frame;
  py::list squads;
  for (const auto& q : s.squads) {
    py::dict sq;
    sq["id"] = q.id;
    sq["units"] = units_list(q.units);
    if (q.order) sq["order"] = order_dict(*q.order);
    squads.append(sq);
  }
  d["squads"] = squads;
  d["own_buildings"] = units_list(s.own_buildings);
  d["enemies"] = units_list(s.enemies);
  d["own_upgrades"] = upgrades_dict(s.own_upgrades);
  d["enemy_upgrades"] = upgrades_dict(s.enemy_upgrades);
  py::list prod;
  for (const auto& p : s.production) {
    py::dict e;
    e["enemy"] = p.enemy;
    e["type"] = type_of(p.type_id, p.type);
    e["count"] = p.count;
    if (p.region != kNoRegion) e["region"] = p.region;
    if (p.position) e["position"] = pos(*p.position);
    e["start"] = p.start;
    e["every"] = p.every;
    prod.append(e);
  }
  d["production"] = prod;
  return d;
}

py::dict stats_dict(const search::SearchStats& st) {
  py::dict d;
  d["iterations"] = st.iterations;
  d["playouts"] = st.playouts;
  d["nodes"] = st.nodes;
  d["reused_nodes"] = st.reused_nodes;
  d["arena_bytes"] = st.arena_bytes;
  d["tt_hits"] = st.tt_hits;
  d["max_depth"] = st.max_depth;
  d["elapsed_us"] = st.elapsed_us;
  d["workers"] = st.workers;
  d["worker_iterations"] = st.worker_iterations;
  d["memory_capped"] = st.memory_capped;
  return d;
}

py::dict plan_dict(const planner::Plan& p) {
  py::dict d;
  d["algorithm"] = p.algorithm;
  d["value"] = p.value;
  d["ignored_units"] = p.ignored_units;
  d["groups"] = p.groups;
  py::list orders;
  for (const auto& o : p.orders) {
    py::dict e;
    e["squad"] = o.squad;
    e["order"] = model::to_string(o.order);
    e["region"] = o.region == kNoRegion ? py::none() : py::cast(o.region);
    e["target_region"] = o.target_region == kNoRegion ? py::none() : py::cast(o.target_region);
    e["target_position"] = pos(o.target_position);
    e["via"] = pos(o.via);
    e["expected_arrival"] = o.expected_arrival;
    e["script"] = o.script;
    orders.append(e);
  }
  d["orders"] = orders;
  py::list options;
  for (const auto& o : p.options) {
    py::dict e;
    e["script"] = o.script;
    e["goal"] = o.goal == kNoRegion ? py::none() : py::cast(o.goal);
    e["fight"] = o.fight;
    e["visits"] = o.visits;
    e["mean"] = o.mean;
    e["chosen"] = o.chosen;
    options.append(e);
  }
  d["options"] = options;
  d["stats"] = stats_dict(p.stats);
  return d;
}

py::dict graph_region(const model::Region& r) {
  py::dict d;
  d["id"] = r.id;
  d["center"] = pos(r.center);
  d["size_px2"] = r.size_px2;
  d["component"] = r.component;
  py::list bases;
  for (const auto& b : r.bases) bases.append(py::dict(py::arg("position") = pos(b.position), py::arg("is_start") = b.is_start));
  d["bases"] = bases;
  return d;
}

py::dict graph_choke(const model::Chokepoint& c) {
  return py::dict(py::arg("id") = c.id, py::arg("a") = c.a, py::arg("b") = c.b, py::arg("center") = pos(c.center),
                  py::arg("ends") = py::make_tuple(pos(c.end1), pos(c.end2)), py::arg("width_px") = c.width_px);
}

py::dict weapon_dict(const model::Weapon& w) {
  if (!w.present()) return py::dict();
  return py::dict(py::arg("damage") = w.damage, py::arg("hits") = w.hits, py::arg("cooldown_frames") = w.cooldown_frames,
                  py::arg("max_range_px") = w.max_range_px, py::arg("damage_type") = model::to_string(w.damage_type));
}

py::dict unit_type_dict(const model::UnitType& t) {
  py::dict d;
  d["id"] = t.id;
  d["name"] = t.name;
  d["race"] = model::to_string(t.race);
  d["category"] = t.category;
  d["hit_points"] = t.hit_points;
  d["shields"] = t.shields;
  d["armor"] = t.armor;
  d["size"] = model::to_string(t.size);
  d["ground_weapon"] = weapon_dict(t.ground);
  d["air_weapon"] = weapon_dict(t.air);
  d["top_speed_px_per_frame"] = t.top_speed_px_per_frame;
  d["destroy_score"] = t.destroy_score;
  d["mineral_price"] = t.mineral_price;
  d["gas_price"] = t.gas_price;
  d["supply"] = t.supply_half / 2.0;
  d["is_building"] = t.is_building;
  d["is_flyer"] = t.is_flyer;
  d["is_worker"] = t.is_worker;
  d["can_attack"] = t.can_attack;
  d["is_plannable"] = t.is_plannable;
  return d;
}

const model::UnitType& unit_by(const py::handle& h) {
  const UnitCatalog& cat = UnitCatalog::standard();
  if (py::isinstance<py::int_>(h)) {
    const int id = h.cast<int>();
    if (!cat.contains(id)) throw InvalidArgument(fmt::format("unknown unit type id {}", id));
    return cat.type(static_cast<UnitTypeId>(id));
  }
  return cat.by_name(h.cast<std::string>());
}

// An army: "12 Terran_Marine, 4 Terran_Medic", {name: count}, or [(name, count[, hp]), ...].
model::Army to_army(const py::handle& h, const std::string& what) {
  const UnitCatalog& cat = UnitCatalog::standard();
  if (py::isinstance<py::str>(h)) return model::parse_army(cat, h.cast<std::string>());
  model::Army army;
  auto add = [&](const py::handle& type, const py::handle& count, double hp) {
    const model::UnitType& t = unit_by(type);
    const long long n = count.cast<long long>();
    if (n < 1 || n > 10000) throw InvalidArgument(fmt::format("{}: {} count {} is outside 1..10000", what, t.name, n));
    if (!std::isfinite(hp) || hp < 0) throw InvalidArgument(fmt::format("{}: {} hit points {} must be finite and >= 0", what, t.name, hp));
    army.push_back({t.id, static_cast<int>(n), static_cast<float>(hp)});
  };
  if (py::isinstance<py::dict>(h)) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(h)) add(item.first, item.second, 0);
  } else {
    for (const auto& e : py::reinterpret_borrow<py::sequence>(h)) {
      const py::sequence t = py::reinterpret_borrow<py::sequence>(e);
      if (py::len(t) < 2 || py::len(t) > 3) throw InvalidArgument(fmt::format("{}: an entry is (type, count[, hit_points])", what));
      add(t[0], t[1], py::len(t) == 3 ? t[2].cast<double>() : 0.0);
    }
  }
  if (army.empty()) throw InvalidArgument(fmt::format("{} is empty", what));
  return army;
}

py::dict record_dict(const planner::GameRecord& g, int index) {
  py::dict d;
  d["game"] = index;
  d["scenario"] = g.scenario;
  d["seed"] = g.seed;
  d["a_side"] = g.a_side;
  d["winner"] = g.winner == 0 ? "A" : g.winner == 1 ? "B" : "draw";
  d["score_a"] = g.winner == 0 ? 1.0 : g.winner == 1 ? 0.0 : 0.5;
  d["frames"] = g.frames;
  d["by_limit"] = g.by_limit;
  d["production_capped"] = g.production_capped;
  d["balance_a"] = g.balance_a;
  d["decisions"] = g.decisions;
  d["a_iterations"] = g.a_iterations;
  d["b_iterations"] = g.b_iterations;
  d["a_max_us"] = g.a_max_us;
  d["b_max_us"] = g.b_max_us;
  for (int k = 0; k < 2; ++k) {
    const planner::LatencySummary& l = g.latency_summary[static_cast<std::size_t>(k)];
    d[k == 0 ? "a_latency_ms" : "b_latency_ms"] = py::dict(py::arg("calls") = l.calls, py::arg("p50") = l.p50, py::arg("p99") = l.p99,
                                                            py::arg("p999") = l.p999, py::arg("max") = l.max,
                                                            py::arg("over_twice_budget") = l.over_twice_budget);
  }
  return d;
}

// ---- objects -------------------------------------------------------------------------------

// A map analysed from its grid: the graph plus what only the analysis knows (cells, picture).
struct MapAnalysisObject {
  mapping::WalkGrid grid;
  mapping::MapAnalysis analysis;
};

// A scenario with the graph it was resolved on.
struct ScenarioObject {
  std::shared_ptr<RegionGraph> graph;
  planner::Scenario scenario;
};

std::shared_ptr<RegionGraph> graph_for_scenario(const std::string& path, const std::shared_ptr<RegionGraph>& given) {
  if (given) return given;
  const std::string map = planner::scenario_map(path);
  if (map.empty()) throw InvalidArgument(fmt::format("{}: the scenario names no map; pass graph=", path));
  return std::make_shared<RegionGraph>(mapping::load_graph(map));
}

class PlannerObject {
 public:
  PlannerObject(const RegionGraph& graph, const std::string& algorithm, int threads, std::uint64_t seed) {
    planner::PlannerConfig cfg;
    cfg.algorithm = algorithm;
    cfg.threads = threads;
    cfg.seed = seed;
    planner_ = std::make_unique<planner::Planner>(graph, cfg);
  }
  py::dict plan(const py::dict& snapshot, double budget_ms, std::uint64_t iterations, bool svg) {
    if (!std::isfinite(budget_ms) || budget_ms < 0 || budget_ms > 60000)
      throw InvalidArgument(fmt::format("budget_ms = {} is outside [0, 60000]", budget_ms));
    if (budget_ms == 0 && iterations == 0) throw InvalidArgument("budget_ms = 0 needs an iteration cap (iterations=)");
    if (iterations > 1000000000) throw InvalidArgument(fmt::format("iterations = {} is above 1e9", iterations));
    const planner::Snapshot s = to_snapshot(snapshot);
    planner::Plan p;
    {
      py::gil_scoped_release unlocked;
      SearchBudget b = budget_ms > 0 ? SearchBudget::millis(budget_ms) : SearchBudget{};
      b.iterations = iterations;
      p = planner_->plan(s, b);
    }
    py::dict d = plan_dict(p);
    if (svg) d["svg"] = planner::render_plan_svg(planner_->graph(), s, p);
    return d;
  }
  void prepare(const py::dict& snapshot) {
    const planner::Snapshot s = to_snapshot(snapshot);
    py::gil_scoped_release unlocked;
    planner_->prepare(s);
  }
  const planner::PlannerConfig& config() const { return planner_->config(); }

 private:
  std::unique_ptr<planner::Planner> planner_;
};

py::dict match(const std::vector<std::string>& scenarios, const std::string& a, const std::string& b, int games, double budget_ms,
               std::uint64_t iterations, std::uint64_t seed, int jobs, double combat_noise, double travel_noise, int interval,
               const std::shared_ptr<RegionGraph>& graph, const planner::SprtParams& sprt_params, bool svg) {
  if (scenarios.empty()) throw InvalidArgument("match: give at least one scenario");
  std::vector<std::shared_ptr<RegionGraph>> graphs;
  planner::MatchPlan plan;
  std::vector<std::pair<std::string, std::shared_ptr<RegionGraph>>> by_map;
  for (const std::string& path : scenarios) {
    std::shared_ptr<RegionGraph> g = graph;
    if (!g) {
      const std::string map = planner::scenario_map(path);
      for (const auto& [m, have] : by_map)
        if (m == map) g = have;
      if (!g) {
        g = graph_for_scenario(path, nullptr);
        by_map.emplace_back(map, g);
      }
    }
    graphs.push_back(g);
    plan.scenarios.push_back(planner::load_scenario(path, *g));
    plan.graphs.push_back(g.get());
  }
  plan.games = games;
  plan.jobs = jobs;
  planner::PlannerConfig pa, pb;
  pa.algorithm = a;
  pb.algorithm = b;
  planner::MatchConfig cfg;
  cfg.budget_ms = budget_ms;
  cfg.iterations = iterations;
  cfg.seed = seed;
  cfg.combat_noise = combat_noise;
  cfg.travel_noise = travel_noise;
  cfg.decision_interval = interval;
  cfg.sprt = sprt_params;
  cfg.timeline = svg;
  planner::MatchResult r;
  {
    py::gil_scoped_release unlocked;
    r = planner::play_match(plan, pa, pb, cfg);
  }
  py::dict d;
  d["a"] = a;
  d["b"] = b;
  d["games"] = r.games;
  d["a_wins"] = r.a_wins;
  d["b_wins"] = r.b_wins;
  d["draws"] = r.draws;
  d["score_a"] = r.score_a;
  d["ci95"] = py::make_tuple(r.ci95_low, r.ci95_high);
  d["elo"] = r.elo;
  d["elo_ci95"] = py::make_tuple(r.elo_low, r.elo_high);
  d["pairs"] = py::dict(py::arg("pairs") = r.paired.pairs, py::arg("counts") = std::vector<int>(r.paired.counts, r.paired.counts + 5),
                        py::arg("score") = r.paired.mean, py::arg("ci95") = py::make_tuple(r.paired.ci95.low, r.paired.ci95.high));
  d["sprt"] = py::dict(py::arg("elo0") = sprt_params.elo0, py::arg("elo1") = sprt_params.elo1, py::arg("alpha") = sprt_params.alpha,
                       py::arg("beta") = sprt_params.beta, py::arg("llr") = r.sprt.llr, py::arg("lower") = r.sprt.lower,
                       py::arg("upper") = r.sprt.upper, py::arg("verdict") = r.sprt.verdict);
  py::list per_scenario;
  for (const planner::ScenarioScore& s : r.per_scenario)
    per_scenario.append(py::dict(py::arg("games") = s.games, py::arg("a_wins") = s.a_wins, py::arg("b_wins") = s.b_wins,
                                 py::arg("draws") = s.draws, py::arg("score_a") = s.score_a));
  d["per_scenario"] = per_scenario;
  py::list records;
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    py::dict rec = record_dict(r.records[i], static_cast<int>(i));
    if (svg) rec["svg"] = planner::render_game_svg(*plan.graphs[static_cast<std::size_t>(r.records[i].scenario_index)], r.records[i], a, b);
    records.append(rec);
  }
  d["records"] = records;
  if (svg) d["svg"] = planner::render_match_svg(r, a, b);
  return d;
}

}  // namespace
}  // namespace staralgo::python

PYBIND11_MODULE(staralgo, m) {
  using namespace staralgo;
  using namespace staralgo::python;
  m.doc() = "staralgo: squad movement planning for StarCraft: Brood War (MCTSCD and Negamax over an abstract game)";
  m.attr("__version__") = staralgo::version();

  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<InvalidArgument> invalid(m, "InvalidArgument", error.ptr());
  static py::exception<ParseError> parse(m, "ParseError", error.ptr());
  static py::exception<CapacityError> capacity(m, "CapacityError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidArgument& e) {
      invalid(e.what());
    } catch (const ParseError& e) {
      parse(e.what());
    } catch (const CapacityError& e) {
      capacity(e.what());
    } catch (const Error& e) {
      error(e.what());
    }
  });

  // ---- region graphs and maps ----
  py::class_<model::RegionGraph, std::shared_ptr<model::RegionGraph>>(m, "RegionGraph",
      "The regions and chokepoints a plan moves between, with shortest ground and air distances.")
      .def_property_readonly("size", &RegionGraph::size, "number of regions")
      .def("__len__", &RegionGraph::size)
      .def_property_readonly("map_name", &RegionGraph::map_name)
      .def_property_readonly("map_size_px", [](const RegionGraph& g) { return py::make_tuple(g.map_width_px(), g.map_height_px()); })
      .def_property_readonly("regions", [](const RegionGraph& g) {
        py::list l;
        for (const auto& r : g.regions()) l.append(graph_region(r));
        return l;
      }, "list of dicts: id, center (x, y) px, size_px2, component, bases")
      .def_property_readonly("chokepoints", [](const RegionGraph& g) {
        py::list l;
        for (const auto& c : g.chokepoints()) l.append(graph_choke(c));
        return l;
      }, "list of dicts: id, a, b (the regions), center, ends, width_px")
      .def("neighbours", [](const RegionGraph& g, int r) {
        if (r < 0 || r >= g.size()) throw InvalidArgument(fmt::format("region {} is outside 0..{}", r, g.size() - 1));
        const auto nb = g.neighbours(static_cast<RegionId>(r));
        return std::vector<int>(nb.begin(), nb.end());
      }, py::arg("region"))
      .def("ground_distance", [](const RegionGraph& g, int a, int b) {
        if (a < 0 || b < 0 || a >= g.size() || b >= g.size()) throw InvalidArgument(fmt::format("regions {}, {}: outside 0..{}", a, b, g.size() - 1));
        return g.ground_distance(static_cast<RegionId>(a), static_cast<RegionId>(b));
      }, py::arg("a"), py::arg("b"), "px along chokepoints; inf when unreachable")
      .def("air_distance", [](const RegionGraph& g, int a, int b) {
        if (a < 0 || b < 0 || a >= g.size() || b >= g.size()) throw InvalidArgument(fmt::format("regions {}, {}: outside 0..{}", a, b, g.size() - 1));
        return g.air_distance(static_cast<RegionId>(a), static_cast<RegionId>(b));
      }, py::arg("a"), py::arg("b"))
      .def("nearest_region", [](const RegionGraph& g, const py::object& p) { return g.nearest_region(to_position(p, "position")); }, py::arg("position"))
      .def("to_json", &RegionGraph::to_json)
      .def("save", &RegionGraph::save, py::arg("path"))
      .def("__repr__", [](const RegionGraph& g) {
        return fmt::format("<staralgo.RegionGraph '{}': {} regions, {} chokepoints>", g.map_name(), g.size(), g.chokepoints().size());
      });

  m.def("load_graph", [](const std::string& path) { return std::make_shared<RegionGraph>(mapping::load_graph(path)); }, py::arg("path"),
        "A region graph from a .map file (analysed with the default parameters) or a saved graph .json.");
  m.def("graph_from_json", [](const std::string& text) { return std::make_shared<RegionGraph>(RegionGraph::from_json(text)); }, py::arg("text"));

  py::class_<MapAnalysisObject, std::shared_ptr<MapAnalysisObject>>(m, "MapAnalysis", "A map decomposed into regions and chokepoints.")
      .def_property_readonly("graph", [](const MapAnalysisObject& a) { return std::make_shared<RegionGraph>(a.analysis.graph); })
      .def_property_readonly("regions", [](const MapAnalysisObject& a) {
        py::list l;
        for (const auto& r : a.analysis.graph.regions()) l.append(graph_region(r));
        return l;
      })
      .def_property_readonly("chokepoints", [](const MapAnalysisObject& a) {
        py::list l;
        for (const auto& c : a.analysis.graph.chokepoints()) l.append(graph_choke(c));
        return l;
      })
      .def_property_readonly("bases", [](const MapAnalysisObject& a) {
        py::list l;
        for (const auto& r : a.analysis.graph.regions())
          for (const auto& b : r.bases) l.append(py::dict(py::arg("region") = r.id, py::arg("position") = pos(b.position), py::arg("is_start") = b.is_start));
        return l;
      })
      .def_property_readonly("size_cells", [](const MapAnalysisObject& a) { return py::make_tuple(a.analysis.width, a.analysis.height); })
      .def_property_readonly("elapsed_ms", [](const MapAnalysisObject& a) { return a.analysis.elapsed_ms; })
      .def("region_at", [](const MapAnalysisObject& a, const py::object& p) -> py::object {
        const RegionId r = a.analysis.region_at(to_position(p, "position"));
        return r == kNoRegion ? py::none() : py::cast(r);
      }, py::arg("position"), "the region at a pixel position, or None")
      .def("svg", [](const MapAnalysisObject& a) { return mapping::render_svg(a.grid, a.analysis); }, "the decomposition as an SVG picture")
      .def("__repr__", [](const MapAnalysisObject& a) {
        return fmt::format("<staralgo.MapAnalysis '{}': {} regions, {} chokepoints>", a.analysis.graph.map_name(), a.analysis.graph.size(),
                           a.analysis.graph.chokepoints().size());
      });

  m.def("analyze_map", [](const std::string& path, const py::kwargs& kw) {
    mapping::AnalyzerParams p;
    for (const auto& item : kw) {
      const std::string k = py::str(item.first);
      if (k == "min_region_cells") p.min_region_cells = item.second.cast<int>();
      else if (k == "min_island_cells") p.min_island_cells = item.second.cast<int>();
      else if (k == "max_speck_cells") p.max_speck_cells = item.second.cast<int>();
      else if (k == "min_peak_altitude") p.min_peak_altitude = item.second.cast<int>();
      else if (k == "merge_altitude_ratio") p.merge_altitude_ratio = item.second.cast<float>();
      else if (k == "max_choke_width_px") p.max_choke_width_px = item.second.cast<float>();
      else if (k == "split_on_height") p.split_on_height = item.second.cast<bool>();
      else if (k == "choke_merge_cells") p.choke_merge_cells = item.second.cast<int>();
      else if (k == "min_choke_width_px") p.min_choke_width_px = item.second.cast<float>();
      else
        throw InvalidArgument(fmt::format("analyze_map: unknown parameter '{}' (known: min_region_cells, min_island_cells, max_speck_cells, "
                                          "min_peak_altitude, merge_altitude_ratio, max_choke_width_px, split_on_height, choke_merge_cells, "
                                          "min_choke_width_px)", k));
    }
    p.validate();
    auto out = std::make_shared<MapAnalysisObject>();
    {
      py::gil_scoped_release unlocked;
      out->grid = mapping::load_map(path);
      out->analysis = mapping::analyze(out->grid, p);
    }
    return out;
  }, py::arg("path"), "Analyses a map (.map walkability grid with its sidecars); keyword arguments are the analyser's parameters.");

  // ---- units and fights ----
  m.def("units", [](bool plannable_only) {
    py::list l;
    const UnitCatalog& cat = UnitCatalog::standard();
    for (UnitTypeId id : cat.ids())
      if (!plannable_only || cat.type(id).is_plannable) l.append(unit_type_dict(cat.type(id)));
    return l;
  }, py::arg("plannable_only") = true, "The unit catalog as a list of dicts (BWAPI ids and names).");
  m.def("unit", [](const py::object& name_or_id) { return unit_type_dict(unit_by(name_or_id)); }, py::arg("type"),
        "One unit type by BWAPI name (\"Terran_Marine\"; close misspellings are suggested) or id.");

  m.def("fight", [](const py::object& a, const py::object& b, const std::string& model, bool tanks_sieged) {
    model::FightOptions o;
    o.model = model::parse_combat_model(model);
    o.damage.tanks_fight_sieged = tanks_sieged;
    const model::Army aa = to_army(a, "army a"), bb = to_army(b, "army b");
    model::FightOutcome r;
    {
      py::gil_scoped_release unlocked;
      r = model::simulate_fight(UnitCatalog::standard(), aa, bb, o);
    }
    py::dict d;
    d["winner"] = r.winner == Player::kMax ? "a" : r.winner == Player::kMin ? "b" : "draw";
    d["frames"] = r.frames;
    const char* side[2] = {"a", "b"};
    py::dict surv;
    for (int s = 0; s < 2; ++s) {
      py::list l;
      for (const auto& e : r.survivors[s])
        l.append(py::dict(py::arg("type") = UnitCatalog::standard().type(e.type).name, py::arg("count") = e.count, py::arg("hit_points") = e.hp));
      surv[side[s]] = l;
    }
    d["survivors"] = surv;
    return d;
  }, py::arg("a"), py::arg("b"), py::arg("model") = "decreased", py::arg("tanks_sieged") = false,
     "Plays a fight to the end: armies as \"12 Terran_Marine, 4 Terran_Medic\", {name: count} or [(name, count[, hp])].");

  // ---- scenarios ----
  py::class_<ScenarioObject, std::shared_ptr<ScenarioObject>>(m, "Scenario", "A reproducible planning problem on a map (docs/formats.md).")
      .def_property_readonly("name", [](const ScenarioObject& s) { return s.scenario.name; })
      .def_property_readonly("description", [](const ScenarioObject& s) { return s.scenario.description; })
      .def_property_readonly("map", [](const ScenarioObject& s) { return s.scenario.map; })
      .def_property_readonly("frame", [](const ScenarioObject& s) { return s.scenario.frame; })
      .def_property_readonly("frame_limit", [](const ScenarioObject& s) { return s.scenario.frame_limit; })
      .def_property_readonly("graph", [](const ScenarioObject& s) { return s.graph; })
      .def_property_readonly("sides", [](const ScenarioObject& s) { return py::make_tuple(s.scenario.sides[0].name, s.scenario.sides[1].name); })
      .def("snapshot", [](const ScenarioObject& s, int side) {
        if (side != 0 && side != 1) throw InvalidArgument(fmt::format("side {} is not 0 or 1", side));
        return snapshot_dict(s.scenario.snapshot(side));
      }, py::arg("side") = 0, "What side 0 or 1 observes, as a snapshot dict for Planner.plan.")
      .def("__repr__", [](const ScenarioObject& s) { return fmt::format("<staralgo.Scenario '{}' on '{}'>", s.scenario.name, s.scenario.map); });
  m.def("load_scenario", [](const std::string& path, const std::shared_ptr<RegionGraph>& graph) {
    auto out = std::make_shared<ScenarioObject>();
    out->graph = graph_for_scenario(path, graph);
    out->scenario = planner::load_scenario(path, *out->graph);
    return out;
  }, py::arg("path"), py::arg("graph") = nullptr, "Reads a scenario; its map is analysed unless a graph is given.");

  // ---- the planner ----
  py::class_<PlannerObject>(m, "Planner", "Plans one order per squad within a budget (the bot-facing API).")
      .def(py::init<const RegionGraph&, const std::string&, int, std::uint64_t>(), py::arg("graph"), py::arg("algorithm") = "mctscd",
           py::arg("threads") = 1, py::arg("seed") = 1)
      .def("plan", &PlannerObject::plan, py::arg("snapshot"), py::arg("budget_ms") = 5.0, py::arg("iterations") = 0, py::arg("svg") = false,
           "Plans for a snapshot dict (frame, squads, own_buildings, enemies, upgrades, production); returns the plan as a dict "
           "(with svg=True also 'svg': the plan drawn on the region map).")
      .def("prepare", &PlannerObject::prepare, py::arg("snapshot"),
           "Gets ready for a game observed as this snapshot dict (call once, untimed, before the first plan): builds the "
           "model for its upgrades and production and warms the search, so the first timed plan searches its whole budget. "
           "Changes no capped plan.")
      .def_property_readonly("algorithm", [](const PlannerObject& p) { return p.config().algorithm; })
      .def_property_readonly("threads", [](const PlannerObject& p) { return p.config().threads; });
  m.def("algorithms", [] {
    py::list l;
    for (const auto& a : planner::algorithm_catalog()) {
      py::list params;
      for (const auto& p : a.params)
        params.append(py::dict(py::arg("key") = p.key, py::arg("type") = p.describe_type(), py::arg("default") = p.default_value, py::arg("help") = p.help));
      l.append(py::dict(py::arg("name") = a.name, py::arg("description") = a.description, py::arg("params") = params));
    }
    return l;
  }, "Every algorithm with its spec keys and defaults.");

  // ---- matches and statistics ----
  m.def("match", [](const std::vector<std::string>& scenarios, const std::string& a, const std::string& b, int games, double budget_ms,
                    std::uint64_t iterations, std::uint64_t seed, int jobs, double combat_noise, double travel_noise, int interval,
                    const std::shared_ptr<RegionGraph>& graph, double sprt_elo0, double sprt_elo1, bool svg) {
    planner::SprtParams sp;
    sp.elo0 = sprt_elo0;
    sp.elo1 = sprt_elo1;
    sp.validate();
    return match(scenarios, a, b, games, budget_ms, iterations, seed, jobs, combat_noise, travel_noise, interval, graph, sp, svg);
  }, py::arg("scenarios"), py::arg("a") = "mctscd", py::arg("b") = "attack-nearest", py::arg("games") = 10, py::arg("budget_ms") = 5.0,
     py::arg("iterations") = 0, py::arg("seed") = 1, py::arg("jobs") = 1, py::arg("combat_noise") = 0.0, py::arg("travel_noise") = 0.0,
     py::arg("interval") = 24, py::arg("graph") = nullptr, py::arg("sprt_elo0") = 0.0, py::arg("sprt_elo1") = 50.0, py::arg("svg") = false,
     "Plays games between two algorithm specs (sides alternate; pairs share a seed). Returns the summary with its intervals, "
     "the SPRT verdict and 'records': one dict per game, ready for pandas.DataFrame. svg=True adds the pictures: "
     "'svg' (the running score) and each record's 'svg' (its timeline and last frame).");
  m.def("wilson_interval", [](double points, double n) {
    const planner::Interval i = planner::wilson_interval(points, n);
    return py::make_tuple(i.low, i.high);
  }, py::arg("points"), py::arg("n"), "Wilson 95 % score interval of points out of n (draws count half).");
  m.def("elo_from_score", &planner::elo_from_score, py::arg("score"));
  m.def("score_from_elo", &planner::score_from_elo, py::arg("elo"));
}
