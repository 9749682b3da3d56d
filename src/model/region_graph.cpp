#include "staralgo/model/region_graph.h"
#include "staralgo/core/file_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <queue>
#include <sstream>

#include "staralgo/core/checked.h"
#include "staralgo/core/error.h"

namespace staralgo::model {

namespace {
float dist(Position a, Position b) { return std::hypot(a.x - b.x, a.y - b.y); }
bool finite(Position p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

RegionGraph::RegionGraph() = default;
RegionGraph::RegionGraph(const RegionGraph&) = default;
RegionGraph& RegionGraph::operator=(const RegionGraph&) = default;
RegionGraph::RegionGraph(RegionGraph&&) noexcept = default;
RegionGraph& RegionGraph::operator=(RegionGraph&&) noexcept = default;
RegionGraph::~RegionGraph() = default;

RegionGraph::Builder& RegionGraph::Builder::set_map(std::string name, int width_px, int height_px) {
  if (width_px < 0 || height_px < 0) throw InvalidArgument(fmt::format("map size {}x{} is negative", width_px, height_px));
  map_name_ = std::move(name);
  width_px_ = width_px;
  height_px_ = height_px;
  return *this;
}

RegionId RegionGraph::Builder::add_region(Position center, float size_px2, std::vector<Base> bases) {
  if (regions_.size() >= static_cast<std::size_t>(kMaxRegions))
    throw CapacityError(fmt::format("more than {} regions", kMaxRegions));
  const auto id = static_cast<RegionId>(regions_.size());
  if (!finite(center)) throw InvalidArgument(fmt::format("region {}: centre is not finite", id));
  if (!(size_px2 >= 0)) throw InvalidArgument(fmt::format("region {}: size {} is negative or NaN", id, size_px2));
  for (auto& b : bases)
    if (!finite(b.position)) throw InvalidArgument(fmt::format("region {}: a base position is not finite", id));
  Region r;
  r.id = id;
  r.center = center;
  r.size_px2 = size_px2;
  r.bases = std::move(bases);
  regions_.push_back(std::move(r));
  return id;
}

ChokeId RegionGraph::Builder::add_chokepoint(RegionId a, RegionId b, Position center, float width_px,
                                             Position end1, Position end2) {
  const auto id = static_cast<ChokeId>(chokes_.size());
  if (chokes_.size() >= 0xFFFF) throw CapacityError("more than 65535 chokepoints");
  if (a >= regions_.size() || b >= regions_.size())
    throw InvalidArgument(fmt::format("chokepoint {}: region {} does not exist ({} regions)", id,
                                      a >= regions_.size() ? a : b, regions_.size()));
  if (a == b) throw InvalidArgument(fmt::format("chokepoint {}: joins region {} to itself", id, a));
  if (!(width_px >= 0) || !std::isfinite(width_px))
    throw InvalidArgument(fmt::format("chokepoint {}: width {} is negative or not finite", id, width_px));
  if (!finite(center) || !finite(end1) || !finite(end2))
    throw InvalidArgument(fmt::format("chokepoint {}: a position is not finite", id));
  chokes_.push_back(Chokepoint{id, a, b, center, end1, end2, width_px});
  return id;
}

RegionGraph::Builder& RegionGraph::Builder::set_air_neighbour_radius(float px) {
  if (!(px >= 0) || !std::isfinite(px)) throw InvalidArgument("air neighbour radius must be finite and >= 0");
  air_radius_ = px;
  return *this;
}

RegionGraph RegionGraph::Builder::build() && {
  RegionGraph g;
  g.map_name_ = std::move(map_name_);
  g.width_px_ = width_px_;
  g.height_px_ = height_px_;
  g.air_radius_ = air_radius_;
  g.regions_ = std::move(regions_);
  g.chokes_ = std::move(chokes_);
  const int n = g.size();

  // Ground adjacency (CSR, deduplicated) and edge weights through the widest/shortest choke.
  std::vector<std::vector<std::pair<RegionId, float>>> edges(n);
  for (const auto& c : g.chokes_) {
    const float w = dist(g.regions_[c.a].center, c.center) + dist(c.center, g.regions_[c.b].center);
    edges[c.a].push_back({c.b, w});
    edges[c.b].push_back({c.a, w});
  }
  g.adj_start_.assign(n + 1, 0);
  for (int r = 0; r < n; ++r) {
    auto& e = edges[r];
    std::sort(e.begin(), e.end());
    std::vector<std::pair<RegionId, float>> dedup;
    for (auto& p : e) {
      if (!dedup.empty() && dedup.back().first == p.first) dedup.back().second = std::min(dedup.back().second, p.second);
      else dedup.push_back(p);
    }
    e = std::move(dedup);
    for (auto& p : e) g.adj_.push_back(p.first);
    g.adj_start_[r + 1] = static_cast<std::uint32_t>(g.adj_.size());
  }

  // Components by BFS.
  std::vector<int> comp(n, -1);
  int nc = 0;
  for (int s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    std::queue<int> q;
    q.push(s);
    comp[s] = nc;
    while (!q.empty()) {
      int u = q.front();
      q.pop();
      for (auto& p : edges[u])
        if (comp[p.first] < 0) {
          comp[p.first] = nc;
          q.push(p.first);
        }
    }
    ++nc;
  }
  g.components_ = nc;
  for (int r = 0; r < n; ++r) g.regions_[r].component = comp[r];

  // All-pairs ground distances: Dijkstra from each region (graphs are sparse, n <= 1024).
  g.ground_.assign(static_cast<std::size_t>(n) * n, kUnreachable);
  g.air_.assign(static_cast<std::size_t>(n) * n, 0.0f);
  using Item = std::pair<float, int>;
  for (int s = 0; s < n; ++s) {
    float* d = &g.ground_[static_cast<std::size_t>(s) * n];
    std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
    d[s] = 0;
    pq.push({0.0f, s});
    while (!pq.empty()) {
      auto [du, u] = pq.top();
      pq.pop();
      if (du > d[u]) continue;
      for (auto& [v, w] : edges[u])
        if (du + w < d[v]) {
          d[v] = du + w;
          pq.push({d[v], v});
        }
    }
    for (int t = 0; t < n; ++t) g.air_[static_cast<std::size_t>(s) * n + t] = dist(g.regions_[s].center, g.regions_[t].center);
  }
  // Symmetrise against float rounding so d(a,b) == d(b,a) exactly.
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      float m = std::min(g.ground_[a * n + b], g.ground_[b * n + a]);
      g.ground_[a * n + b] = g.ground_[b * n + a] = m;
    }

  // Air neighbours: ground neighbours plus nearest regions within the radius.
  g.air_start_.assign(n + 1, 0);
  for (int r = 0; r < n; ++r) {
    std::vector<std::pair<float, RegionId>> cand;
    for (int t = 0; t < n; ++t) {
      if (t == r) continue;
      const float d = g.air_[r * n + t];
      const bool ground_adj = std::binary_search(g.adj_.begin() + g.adj_start_[r], g.adj_.begin() + g.adj_start_[r + 1], t);
      if (ground_adj || d <= g.air_radius_) cand.push_back({ground_adj ? -1.0f : d, static_cast<RegionId>(t)});
    }
    std::sort(cand.begin(), cand.end());
    if (cand.size() > static_cast<std::size_t>(kMaxAirNeighbours) && cand[kMaxAirNeighbours - 1].first >= 0)
      cand.resize(std::max<std::size_t>(kMaxAirNeighbours, static_cast<std::size_t>(std::count_if(cand.begin(), cand.end(), [](auto& p) { return p.first < 0; }))));
    std::vector<RegionId> ids;
    for (auto& p : cand) ids.push_back(p.second);
    std::sort(ids.begin(), ids.end());
    for (auto id : ids) g.air_adj_.push_back(id);
    g.air_start_[r + 1] = static_cast<std::uint32_t>(g.air_adj_.size());
  }
  return g;
}

RegionId RegionGraph::nearest_region(Position p) const noexcept {
  RegionId best = kNoRegion;
  float bd = kUnreachable;
  for (const auto& r : regions_) {
    const float d = dist(r.center, p);
    if (d < bd) {
      bd = d;
      best = r.id;
    }
  }
  return best;
}

const Chokepoint* RegionGraph::chokepoint_between(RegionId a, RegionId b) const noexcept {
  const Chokepoint* best = nullptr;
  for (const auto& c : chokes_)
    if ((c.a == a && c.b == b) || (c.a == b && c.b == a))
      if (!best || c.width_px > best->width_px) best = &c;
  return best;
}

// ---- JSON ------------------------------------------------------------------------------------

namespace {
nlohmann::json pos_json(Position p) { return nlohmann::json::array({p.x, p.y}); }
}  // namespace

std::string RegionGraph::to_json() const {
  nlohmann::ordered_json j;
  j["format"] = "staralgo-region-graph";
  j["version"] = 1;
  j["map"] = {{"name", map_name_}, {"width_px", width_px_}, {"height_px", height_px_}};
  j["air_neighbour_radius_px"] = air_radius_;
  j["components"] = components_;
  auto& rs = j["regions"] = nlohmann::ordered_json::array();
  for (const auto& r : regions_) {
    nlohmann::ordered_json o;
    o["id"] = r.id;
    o["center"] = pos_json(r.center);
    o["size_px2"] = r.size_px2;
    o["component"] = r.component;
    auto& bs = o["bases"] = nlohmann::ordered_json::array();
    for (const auto& b : r.bases) bs.push_back({{"position", pos_json(b.position)}, {"start", b.is_start}});
    rs.push_back(std::move(o));
  }
  auto& cs = j["chokepoints"] = nlohmann::ordered_json::array();
  for (const auto& c : chokes_) {
    nlohmann::ordered_json o;
    o["id"] = c.id;
    o["regions"] = {c.a, c.b};
    o["center"] = pos_json(c.center);
    o["ends"] = {pos_json(c.end1), pos_json(c.end2)};
    o["width"] = c.width_px;
    cs.push_back(std::move(o));
  }
  return j.dump(1);
}

namespace {
// Map coordinates and sizes in px: Brood War maps are at most 256 x 256 tiles (8,192 px a side);
// the bound leaves room for other games' maps and keeps every cast defined.
constexpr double kMaxCoordinatePx = 1 << 20;

double read_number(const nlohmann::json& v, double lo, double hi, const std::string& where) {
  if (!v.is_number()) throw ParseError(where + ": not a number");
  return checked_number(v.get<double>(), lo, hi, where);
}
Position read_pos(const nlohmann::json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw ParseError(where + ": expected [x, y]");
  return {static_cast<float>(read_number(v[0], -kMaxCoordinatePx, kMaxCoordinatePx, where + " x")),
          static_cast<float>(read_number(v[1], -kMaxCoordinatePx, kMaxCoordinatePx, where + " y"))};
}
const nlohmann::json& field(const nlohmann::json& o, const char* name, const std::string& where) {
  if (!o.is_object() || !o.contains(name)) throw ParseError(fmt::format("{}: missing field '{}'", where, name));
  return o[name];
}
}  // namespace

namespace {

// Unknown fields are errors, as docs/formats.md promises: a typo ("chokepionts") must not be
// silently ignored.
void only_fields(const nlohmann::json& j, std::initializer_list<const char*> known, const std::string& where) {
  if (!j.is_object()) throw ParseError(where + ": must be an object");
  for (const auto& item : j.items()) {
    bool ok = false;
    for (const char* k : known) ok |= item.key() == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw ParseError(fmt::format("{}: unknown field '{}' (known: {})", where, item.key(), list));
    }
  }
}

}  // namespace

RegionGraph RegionGraph::from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for numbers like 1e999
    throw ParseError(fmt::format("{}: invalid JSON: {}", source, e.what()));
  }
  try {
    Builder b;
    only_fields(j, {"format", "version", "map", "air_neighbour_radius_px", "components", "regions", "chokepoints"}, source);
    if (j.contains("map")) {
      const auto& m = j["map"];
      only_fields(m, {"name", "width_px", "height_px"}, source + ": map");
      auto side = [&](const char* key) {
        if (!m.contains(key)) return 0;
        const auto& v = m[key];
        if (!v.is_number()) throw ParseError(fmt::format("{}: map.{} is not a number", source, key));
        return static_cast<int>(checked_integer(v.get<double>(), 0, static_cast<long long>(kMaxCoordinatePx), fmt::format("{}: map.{}", source, key)));
      };
      if (m.contains("name") && !m["name"].is_string()) throw ParseError(source + ": map.name is not a string");
      b.set_map(m.value("name", std::string()), side("width_px"), side("height_px"));
    }
    if (j.contains("air_neighbour_radius_px"))
      b.set_air_neighbour_radius(static_cast<float>(read_number(j["air_neighbour_radius_px"], 0, kMaxCoordinatePx, source + ": air_neighbour_radius_px")));
    const auto& rs = field(j, "regions", source);
    if (!rs.is_array()) throw ParseError(source + ": 'regions' is not an array");
    std::vector<const nlohmann::json*> by_id(rs.size(), nullptr);
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const std::string where = fmt::format("{}: regions[{}]", source, i);
      only_fields(rs[i], {"id", "center", "size_px2", "component", "bases"}, where);
      const auto& idv = field(rs[i], "id", where);
      if (!idv.is_number_integer()) throw ParseError(where + ": 'id' is not an integer");
      const long long id = idv.get<long long>();
      if (id < 0 || id >= static_cast<long long>(rs.size()))
        throw InvalidArgument(fmt::format("{}: id {} outside 0..{}", where, id, rs.size() - 1));
      if (by_id[id]) throw InvalidArgument(fmt::format("{}: duplicate region id {}", where, id));
      by_id[id] = &rs[i];
    }
    for (std::size_t id = 0; id < by_id.size(); ++id) {
      const auto& r = *by_id[id];
      const std::string where = fmt::format("{}: region {}", source, id);
      std::vector<Base> bases;
      if (r.contains("bases"))
        for (const auto& bj : r["bases"]) {
          only_fields(bj, {"position", "start"}, where + " base");
          bases.push_back(Base{read_pos(field(bj, "position", where), where + " base"), bj.value("start", false)});
        }
      const double size = r.contains("size_px2") ? read_number(r["size_px2"], 0, kMaxCoordinatePx * kMaxCoordinatePx, where + ".size_px2") : 0.0;
      b.add_region(read_pos(field(r, "center", where), where + ".center"), static_cast<float>(size), std::move(bases));
    }
    const auto& cs = field(j, "chokepoints", source);
    if (!cs.is_array()) throw ParseError(source + ": 'chokepoints' is not an array");
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string where = fmt::format("{}: chokepoints[{}]", source, i);
      const auto& c = cs[i];
      only_fields(c, {"id", "regions", "center", "ends", "width"}, where);
      const auto& regs = field(c, "regions", where);
      if (!regs.is_array() || regs.size() != 2 || !regs[0].is_number_integer() || !regs[1].is_number_integer())
        throw ParseError(where + ": 'regions' must be [a, b]");
      const long long a = regs[0].get<long long>(), bb = regs[1].get<long long>();
      if (a < 0 || bb < 0 || a >= static_cast<long long>(rs.size()) || bb >= static_cast<long long>(rs.size()))
        throw InvalidArgument(fmt::format("{}: region {} does not exist", where, (a < 0 || a >= (long long)rs.size()) ? a : bb));
      Position e1{}, e2{};
      if (c.contains("ends")) {
        const auto& ends = c["ends"];
        if (!ends.is_array() || ends.size() != 2) throw ParseError(where + ": 'ends' must be two points");
        e1 = read_pos(ends[0], where + ".ends");
        e2 = read_pos(ends[1], where + ".ends");
      }
      const auto& w = field(c, "width", where);
      const double width = read_number(w, 0, kMaxCoordinatePx, where + ".width");
      try {
        b.add_chokepoint(static_cast<RegionId>(a), static_cast<RegionId>(bb), read_pos(field(c, "center", where), where + ".center"),
                         static_cast<float>(width), e1, e2);
      } catch (const InvalidArgument& e) {
        throw InvalidArgument(fmt::format("{}: {}", where, e.what()));
      }
    }
    return std::move(b).build();
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(fmt::format("{}: {}", source, e.what()));
  }
}

void RegionGraph::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(fmt::format("{}: cannot write file", path));
  out << to_json() << '\n';
}

RegionGraph RegionGraph::load(const std::string& path) { return from_json(read_text_file(path), path); }

}  // namespace staralgo::model
