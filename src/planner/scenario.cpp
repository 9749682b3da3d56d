#include "staralgo/planner/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "staralgo/core/checked.h"
#include "staralgo/core/error.h"
#include "staralgo/core/file_io.h"

namespace staralgo::planner {

namespace {

using nlohmann::json;

json parse_json(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e999
    throw ParseError(fmt::format("{}: malformed JSON: {}", source, e.what()));
  }
}

class Reader {
 public:
  Reader(const model::RegionGraph& g, std::string source) : graph_(g), source_(std::move(source)) {
    for (const model::Region& r : g.regions())
      for (const model::Base& b : r.bases) (b.is_start ? starts_ : bases_).push_back(r.id);
  }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw ParseError(fmt::format("{}: {}: {}", source_, path, what));
  }
  void only(const json& j, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(path, "must be an object");
    for (const auto& item : j.items()) {  // no structured binding: clang 14 cannot capture one in a lambda
      const std::string& k = item.key();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* key) { return k == key; }))
        fail(path, fmt::format("unknown field '{}'", k));
    }
  }
  long long integer(const json& j, const std::string& path, long long lo, long long hi) const {
    if (!j.is_number_integer()) fail(path, "must be an integer");
    // An unsigned beyond the signed range must not wrap into it (get<long long> would).
    if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      fail(path, fmt::format("{} is outside {}..{}", j.get<std::uint64_t>(), lo, hi));
    try {
      return checked_integer(static_cast<double>(j.get<long long>()), lo, hi, "value");
    } catch (const ParseError&) {
      fail(path, fmt::format("{} is outside {}..{}", j.get<long long>(), lo, hi));
    }
  }
  // Hit points and shields of one unit, and map positions in px: beyond these no input is
  // meaningful, and within them every later cast (fixed-point hit points) is defined.
  static constexpr double kMaxUnitPool = 100000, kMaxCoordinatePx = 1 << 20;
  double number(const json& j, const std::string& path, double lo, double hi) const {
    if (!j.is_number()) fail(path, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "must be finite");
    if (v < lo || v > hi) fail(path, fmt::format("{} is outside [{}, {}]", v, lo, hi));
    return v;
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "must be a string");
    return j.get<std::string>();
  }
  const json& array(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "must be an array");
    return j;
  }

  RegionId placement(const json& j, const std::string& path) const {
    only(j, path, {"region", "position", "start", "base", "natural", "middle"});
    if (j.size() != 1) fail(path, "needs exactly one of region, position, start, base, natural, middle");
    if (j.contains("region")) return static_cast<RegionId>(integer(j["region"], path + ".region", 0, graph_.size() - 1));
    if (j.contains("position")) {
      const json& p = j["position"];
      if (!p.is_array() || p.size() != 2) fail(path + ".position", "must be [x, y] in px");
      const Position pos{static_cast<float>(number(p[0], path + ".position[0]", -kMaxCoordinatePx, kMaxCoordinatePx)),
                         static_cast<float>(number(p[1], path + ".position[1]", -kMaxCoordinatePx, kMaxCoordinatePx))};
      return graph_.nearest_region(pos);
    }
    if (j.contains("start")) return start(integer(j["start"], path + ".start", 0, 63), path);
    if (j.contains("base")) {
      const long long i = integer(j["base"], path + ".base", 0, 1023);
      if (i >= static_cast<long long>(bases_.size()))
        throw InvalidArgument(fmt::format("{}: {}.base {}: the map has {} non-start bases", source_, path, i, bases_.size()));
      return bases_[i];
    }
    if (j.contains("natural")) {
      // The nearest other base region (by ground) to the start's region that is no nearer to
      // another start: a natural is never the other side's (on Heartbreak Ridge both starts'
      // nearest base was the same central one). When every base is as near to another start,
      // the natural lies inside the start's own region (coarse decompositions merge them).
      const RegionId s = start(integer(j["natural"], path + ".natural", 0, 63), path);
      RegionId best = kNoRegion;
      float best_d = model::kUnreachable;
      for (RegionId b : bases_) {
        const float d = graph_.ground_distance(s, b);
        if (b == s || !(d < model::kUnreachable)) continue;
        bool others_nearer = false;
        for (RegionId o : starts_) others_nearer |= o != s && graph_.ground_distance(o, b) <= d;
        if (!others_nearer && d < best_d) best_d = d, best = b;
      }
      return best == kNoRegion ? s : best;
    }
    if (!j["middle"].is_boolean() || !j["middle"].get<bool>()) fail(path + ".middle", "must be true");
    return graph_.nearest_region({graph_.map_width_px() / 2.0f, graph_.map_height_px() / 2.0f});
  }

  UnitObservation unit(const json& j, const std::string& path, const json* default_at) const {
    only(j, path, {"type", "count", "hp", "shields", "at"});
    UnitObservation u;
    if (!j.contains("type")) fail(path, "missing 'type'");
    if (j["type"].is_number_integer()) u.type_id = static_cast<int>(integer(j["type"], path + ".type", 0, 255));
    else u.type = string(j["type"], path + ".type");
    if (j.contains("count")) u.count = static_cast<int>(integer(j["count"], path + ".count", 1, 10000));
    if (j.contains("hp")) u.hit_points = static_cast<float>(number(j["hp"], path + ".hp", 0, kMaxUnitPool));
    if (j.contains("shields")) u.shields = static_cast<float>(number(j["shields"], path + ".shields", 0, kMaxUnitPool));
    if (j.contains("at")) u.region = placement(j["at"], path + ".at");
    else if (default_at) u.region = placement(*default_at, path + " (default at)");
    else fail(path, "missing 'at'");
    return u;
  }

  ScenarioSide side(const json& j, const std::string& path) const {
    only(j, path, {"name", "upgrades", "buildings", "squads", "production"});
    ScenarioSide s;
    if (j.contains("name")) s.name = string(j["name"], path + ".name");
    if (j.contains("upgrades")) {
      try {
        s.upgrades = model::parse_upgrades(string(j["upgrades"], path + ".upgrades"));
      } catch (const InvalidArgument& e) {
        fail(path + ".upgrades", e.what());
      }
    }
    if (j.contains("buildings")) {
      const json& b = array(j["buildings"], path + ".buildings");
      for (std::size_t i = 0; i < b.size(); ++i) s.buildings.push_back(unit(b[i], fmt::format("{}.buildings[{}]", path, i), nullptr));
    }
    if (j.contains("squads")) {
      const json& q = array(j["squads"], path + ".squads");
      for (std::size_t i = 0; i < q.size(); ++i) {
        const std::string p = fmt::format("{}.squads[{}]", path, i);
        only(q[i], p, {"id", "units", "at"});
        SquadObservation sq;
        sq.id = q[i].contains("id") ? static_cast<int>(integer(q[i]["id"], p + ".id", -1000000, 1000000)) : static_cast<int>(i + 1);
        if (!q[i].contains("units")) fail(p, "missing 'units'");
        const json& us = array(q[i]["units"], p + ".units");
        const json* at = q[i].contains("at") ? &q[i]["at"] : nullptr;
        for (std::size_t k = 0; k < us.size(); ++k) sq.units.push_back(unit(us[k], fmt::format("{}.units[{}]", p, k), at));
        s.squads.push_back(std::move(sq));
      }
    }
    if (j.contains("production")) {
      const json& pr = array(j["production"], path + ".production");
      for (std::size_t i = 0; i < pr.size(); ++i) {
        const std::string p = fmt::format("{}.production[{}]", path, i);
        only(pr[i], p, {"start", "every", "units", "at"});
        Production prod;
        if (!pr[i].contains("every")) fail(p, "missing 'every'");
        prod.every = static_cast<Frame>(integer(pr[i]["every"], p + ".every", 24, 24 * 3600));
        prod.start = pr[i].contains("start") ? static_cast<Frame>(integer(pr[i]["start"], p + ".start", 0, 24 * 3600 * 4)) : prod.every;
        if (!pr[i].contains("units")) fail(p, "missing 'units'");
        const json& us = array(pr[i]["units"], p + ".units");
        const json* at = pr[i].contains("at") ? &pr[i]["at"] : nullptr;
        for (std::size_t k = 0; k < us.size(); ++k) prod.units.push_back(unit(us[k], fmt::format("{}.units[{}]", p, k), at));
        s.production.push_back(std::move(prod));
      }
    }
    return s;
  }

 private:
  RegionId start(long long i, const std::string& path) const {
    if (i >= static_cast<long long>(starts_.size()))
      throw InvalidArgument(fmt::format("{}: {}: start {} does not exist (the map has {} start locations)", source_, path, i, starts_.size()));
    return starts_[i];
  }

  const model::RegionGraph& graph_;
  std::string source_;
  std::vector<RegionId> starts_, bases_;
};

// A scenario's map path: absolute, or relative to the scenario's folder.
std::string resolve_map(const std::string& map, const std::string& folder) {
  const std::filesystem::path m = map;
  return (m.is_absolute() ? m : std::filesystem::path(folder.empty() ? "." : folder) / m).lexically_normal().string();
}

}  // namespace

Snapshot Scenario::snapshot(int side) const {
  if (side != 0 && side != 1) throw InvalidArgument(fmt::format("Scenario::snapshot: side {} is not 0 or 1", side));
  const ScenarioSide& me = sides[side];
  const ScenarioSide& them = sides[1 - side];
  Snapshot s;
  s.frame = frame;
  s.squads = me.squads;
  s.own_buildings = me.buildings;
  s.own_upgrades = me.upgrades;
  s.enemy_upgrades = them.upgrades;
  for (const SquadObservation& q : them.squads) s.enemies.insert(s.enemies.end(), q.units.begin(), q.units.end());
  s.enemies.insert(s.enemies.end(), them.buildings.begin(), them.buildings.end());
  for (UnitObservation& u : s.enemies) u.last_seen = frame;
  return s;
}

std::string scenario_map(const std::string& path) {
  const json j = parse_json(read_text_file(path), path);
  if (!j.is_object() || !j.contains("map")) return {};
  if (!j["map"].is_string()) throw ParseError(fmt::format("{}: map: must be a string", path));
  return resolve_map(j["map"].get<std::string>(), std::filesystem::path(path).parent_path().string());
}

Scenario load_scenario(const std::string& path, const model::RegionGraph& graph) {
  return parse_scenario(read_text_file(path), graph, path, std::filesystem::path(path).parent_path().string());
}

Scenario parse_scenario(const std::string& text, const model::RegionGraph& graph, const std::string& source,
                        const std::string& folder) {
  const json j = parse_json(text, source);
  const Reader r(graph, source);
  r.only(j, "scenario", {"name", "description", "map", "frame", "frame_limit", "sides"});
  Scenario s;
  if (j.contains("name")) s.name = r.string(j["name"], "name");
  if (j.contains("description")) s.description = r.string(j["description"], "description");
  if (j.contains("map")) s.map = resolve_map(r.string(j["map"], "map"), folder);
  if (j.contains("frame")) s.frame = static_cast<Frame>(r.integer(j["frame"], "frame", 0, 24 * 3600 * 4));
  // Games last ten minutes from the start unless the file says otherwise; a limit at or before
  // the start would end every game before its first decision, as a silent draw.
  s.frame_limit = s.frame + kDefaultGameFrames;
  if (j.contains("frame_limit")) {
    s.frame_limit = static_cast<Frame>(r.integer(j["frame_limit"], "frame_limit", 24, 24 * 3600 * 4));
    if (s.frame_limit <= s.frame)
      r.fail("frame_limit", fmt::format("{} is not after the scenario's start frame {}: no game would be played", s.frame_limit, s.frame));
  }
  if (!j.contains("sides")) r.fail("scenario", "missing 'sides'");
  const json& sides = r.array(j["sides"], "sides");
  if (sides.size() != 2) r.fail("sides", fmt::format("needs exactly 2 sides, has {}", sides.size()));
  for (int i = 0; i < 2; ++i) s.sides[i] = r.side(sides[i], fmt::format("sides[{}]", i));
  if (s.name.empty()) s.name = std::filesystem::path(source).stem().string();
  return s;
}

}  // namespace staralgo::planner
