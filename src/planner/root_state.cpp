#include "root_state.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <tuple>

#include "staralgo/core/error.h"

namespace staralgo::planner {

namespace {

constexpr int kMaxUnitCount = 10000;

// A committed order, as the group will carry it (order kIdle: none).
struct Commitment {
  model::Order order = model::Order::kIdle;
  RegionId target = kNoRegion;
  Frame until = 0;
  Frame issued = 0;
  auto key() const { return std::make_tuple(static_cast<int>(order), static_cast<int>(target), until, issued); }
};

struct Accumulator {
  Player player;
  UnitTypeId type;
  RegionId region;
  Commitment commit;
  long long count = 0;
  double pool_sum = 0;  // hit points + shields, points, summed over units
};

class Builder {
 public:
  Builder(const Snapshot& snap, const model::ForwardModel& m, const RegionLocator& locate)
      : snap_(snap), model_(m), catalog_(m.catalog()), graph_(m.graph()), locate_(locate) {}

  RootState build() {
    const Frame f = snap_.frame;
    if (f < 0 || f >= kFrameNever / 2) throw InvalidArgument(fmt::format("snapshot: frame {} is out of range", f));
    RootState root;
    std::map<int, int> seen_ids;
    for (std::size_t s = 0; s < snap_.squads.size(); ++s) {
      const SquadObservation& sq = snap_.squads[s];
      if (auto [it, fresh] = seen_ids.emplace(sq.id, static_cast<int>(s)); !fresh)
        throw InvalidArgument(fmt::format("snapshot: squads[{}] and squads[{}] have the same id {}", it->second, s, sq.id));
      SquadLink link;
      link.id = sq.id;
      // The squad's main group: the (type, region) holding most of its units, first on ties.
      std::vector<std::tuple<UnitTypeId, RegionId, long long>> parts;
      for (std::size_t u = 0; u < sq.units.size(); ++u) {
        const std::string where = fmt::format("snapshot: squad {} unit {}", sq.id, u);
        const UnitObservation& uo = sq.units[u];
        const auto placed = add(uo, Player::kMax, where, root.ignored_units, false, uo.order ? &*uo.order : (sq.order ? &*sq.order : nullptr));
        if (!placed) continue;
        const auto [type, region, count] = *placed;
        bool found = false;
        for (auto& [t, r, c] : parts)
          if (t == type && r == region) c += count, found = true;
        if (!found) parts.emplace_back(type, region, count);
      }
      long long best = 0;
      for (const auto& [t, r, c] : parts)
        if (c > best) best = c, link.type = t, link.region = r, link.empty = false;
      // The main group's commitment, to find the same group again.
      for (std::size_t u = 0; u < sq.units.size() && !link.empty; ++u)
        if (const OrderObservation* o = sq.units[u].order ? &*sq.units[u].order : (sq.order ? &*sq.order : nullptr)) {
          const Commitment c = commitment(*o, link.region, fmt::format("snapshot: squad {} unit {}", sq.id, u));
          if (c.order != model::Order::kIdle) link.order = c.order, link.target = c.target, link.until = c.until;
          break;
        }
      root.squads.push_back(link);
    }
    for (std::size_t u = 0; u < snap_.own_buildings.size(); ++u)
      add(snap_.own_buildings[u], Player::kMax, fmt::format("snapshot: own_buildings[{}]", u), root.ignored_units, true, nullptr);
    for (std::size_t u = 0; u < snap_.enemies.size(); ++u) {
      const UnitObservation& e = snap_.enemies[u];
      add(e, Player::kMin, fmt::format("snapshot: enemies[{}]", u), root.ignored_units, false, e.order ? &*e.order : nullptr);
    }

    if (acc_.size() > static_cast<std::size_t>(model::kMaxGroups))
      throw CapacityError(fmt::format("snapshot: the armies need {} groups (one per player, unit type and region); the "
                                      "model holds at most {}", acc_.size(), model::kMaxGroups));
    model::GameState& st = root.state;
    st.set_frame(f);
    for (const Accumulator& a : acc_) {
      model::Group g = model_.make_group(a.player, a.type, static_cast<int>(a.count), a.region, f);
      g.hp = std::max<HitPoints>(1, hp_from_points(a.pool_sum / static_cast<double>(a.count)));
      if (a.commit.order != model::Order::kIdle && !g.is_building()) {
        g.order = a.commit.order;
        g.target = a.commit.target;
        g.end = a.commit.until;
        g.start = a.commit.issued;
      }
      st.add(g);
    }
    model_.normalize_root(st);
    return root;
  }

 private:
  using Placed = std::tuple<UnitTypeId, RegionId, long long>;

  // What an observed order commits the units to (kIdle: nothing; done or holding orders are
  // free to change). Throws InvalidArgument naming the field.
  Commitment commitment(const OrderObservation& o, RegionId here, const std::string& where) const {
    Commitment c;
    const Frame f = snap_.frame;
    if (o.order != model::Order::kMove && o.order != model::Order::kRetreat && o.order != model::Order::kAttack &&
        o.order != model::Order::kIdle)
      throw InvalidArgument(fmt::format("{}: order {} is not move, retreat, attack or hold", where, model::to_string(o.order)));
    if (o.until > f + 24 * 3600) throw InvalidArgument(fmt::format("{}: order until {} is more than an hour after frame {}", where, o.until, f));
    if (o.issued < -1 || o.issued > f) throw InvalidArgument(fmt::format("{}: order issued {} is not in [-1, frame {}]", where, o.issued, f));
    if (o.order == model::Order::kIdle || o.until <= f) return c;
    RegionId target = here;
    if (o.order != model::Order::kAttack) {
      if (o.target != kNoRegion) {
        if (o.target >= graph_.size())
          throw InvalidArgument(fmt::format("{}: order target region {} is out of range (the graph has {} regions)", where, o.target, graph_.size()));
        target = o.target;
      } else if (o.target_position) {
        UnitObservation probe;
        probe.position = o.target_position;
        target = const_cast<Builder*>(this)->place(probe, where + " order target");
      } else {
        throw InvalidArgument(fmt::format("{}: a {} order needs a target region or position", where, model::to_string(o.order)));
      }
      if (target == here) return c;  // arriving: free to act
    }
    c.order = o.order;
    c.target = target;
    c.until = o.until;
    c.issued = o.issued >= 0 ? o.issued : std::max(0, f - model_.params().disengage_frames);
    return c;
  }

  std::optional<Placed> add(const UnitObservation& o, Player p, const std::string& where, int& ignored, bool must_be_building,
                            const OrderObservation* order) {
    const model::UnitType* t = nullptr;
    if (o.type_id >= 0) {
      if (!catalog_.contains(o.type_id)) throw InvalidArgument(fmt::format("{}: unknown unit type id {}", where, o.type_id));
      t = &catalog_.type(static_cast<UnitTypeId>(o.type_id));
    } else if (!o.type.empty()) {
      t = catalog_.find(o.type);
      if (!t)
        throw InvalidArgument(fmt::format("{}: unknown unit type '{:.64}' (nearest: {})", where, o.type, catalog_.nearest_name(o.type)));
    } else {
      throw InvalidArgument(fmt::format("{}: no unit type (set type_id or type)", where));
    }
    if (o.count < 1 || o.count > kMaxUnitCount)
      throw InvalidArgument(fmt::format("{}: count {} is outside 1..{}", where, o.count, kMaxUnitCount));
    if (!t->is_plannable) {
      ignored += o.count;
      return std::nullopt;
    }
    if (must_be_building && !t->is_building)
      throw InvalidArgument(fmt::format("{}: {} is not a building (put mobile units in a squad)", where, t->name));
    double hp = t->hit_points, sh = t->shields;
    if (o.hit_points) {
      hp = static_cast<double>(*o.hit_points);
      if (!std::isfinite(hp) || hp <= 0 || hp > t->hit_points + 0.5)
        throw InvalidArgument(fmt::format("{}: hit points {} of {} are outside (0, {}]", where, hp, t->name, t->hit_points));
    }
    if (o.shields) {
      sh = static_cast<double>(*o.shields);
      if (!std::isfinite(sh) || sh < 0 || sh > t->shields + 0.5)
        throw InvalidArgument(fmt::format("{}: shields {} of {} are outside [0, {}]", where, sh, t->name, t->shields));
    }
    if (p == Player::kMin && (o.last_seen < -1 || o.last_seen > snap_.frame))
      throw InvalidArgument(fmt::format("{}: last_seen {} is not in [-1, frame {}]", where, o.last_seen, snap_.frame));
    const RegionId r = place(o, where);
    const Commitment commit = order && !t->is_building ? commitment(*order, r, where) : Commitment{};
    auto key = std::make_tuple(index_of(p), static_cast<int>(t->id), static_cast<int>(r), commit.key());
    auto [it, fresh] = index_.emplace(key, static_cast<int>(acc_.size()));
    if (fresh) acc_.push_back({p, t->id, r, commit});
    Accumulator& a = acc_[it->second];
    if (a.count + o.count > 0xFFFF)
      throw CapacityError(fmt::format("{}: more than {} {} in region {}", where, 0xFFFF, t->name, r));
    a.count += o.count;
    a.pool_sum += (hp + sh) * o.count;
    return Placed{t->id, r, o.count};
  }

  RegionId place(const UnitObservation& o, const std::string& where) {
    if (o.region != kNoRegion) {
      if (o.region >= graph_.size())
        throw InvalidArgument(fmt::format("{}: region {} is out of range (the graph has {} regions)", where, o.region, graph_.size()));
      return o.region;
    }
    if (!o.position) throw InvalidArgument(fmt::format("{}: no region and no position", where));
    const Position pos = *o.position;
    if (!std::isfinite(pos.x) || !std::isfinite(pos.y))
      throw InvalidArgument(fmt::format("{}: position ({}, {}) is not finite", where, pos.x, pos.y));
    const int w = graph_.map_width_px(), h = graph_.map_height_px();
    if (pos.x < 0 || pos.y < 0 || (w > 0 && pos.x > w) || (h > 0 && pos.y > h))
      throw InvalidArgument(fmt::format("{}: position ({}, {}) is outside the map ({} x {} px)", where, pos.x, pos.y, w, h));
    const RegionId r = locate_ ? locate_(pos) : graph_.nearest_region(pos);
    if (r == kNoRegion || r >= graph_.size())
      throw InvalidArgument(fmt::format("{}: position ({}, {}) is in no region", where, pos.x, pos.y));
    return r;
  }

  const Snapshot& snap_;
  const model::ForwardModel& model_;
  const model::UnitCatalog& catalog_;
  const model::RegionGraph& graph_;
  const RegionLocator& locate_;
  std::vector<Accumulator> acc_;
  std::map<std::tuple<int, int, int, std::tuple<int, int, Frame, Frame>>, int> index_;
};

}  // namespace

std::vector<model::Reinforcement> production_of(const Snapshot& snap, const model::UnitCatalog& catalog,
                                                const model::RegionGraph& graph, const RegionLocator& locate) {
  std::vector<model::Reinforcement> out;
  if (snap.production.size() > static_cast<std::size_t>(model::kMaxReinforcements))
    throw InvalidArgument(fmt::format("snapshot: {} production entries, at most {}", snap.production.size(), model::kMaxReinforcements));
  for (std::size_t i = 0; i < snap.production.size(); ++i) {
    const ProductionObservation& p = snap.production[i];
    const std::string where = fmt::format("snapshot: production[{}]", i);
    const model::UnitType* t = nullptr;
    if (p.type_id >= 0) {
      if (!catalog.contains(p.type_id)) throw InvalidArgument(fmt::format("{}: unknown unit type id {}", where, p.type_id));
      t = &catalog.type(static_cast<UnitTypeId>(p.type_id));
    } else {
      t = catalog.find(p.type);
      if (!t) throw InvalidArgument(fmt::format("{}: unknown unit type '{:.64}' (nearest: {})", where, p.type, catalog.nearest_name(p.type)));
    }
    if (t->is_building || !t->is_plannable) throw InvalidArgument(fmt::format("{}: {} is not a plannable mobile unit", where, t->name));
    if (p.count < 1 || p.count > 1000) throw InvalidArgument(fmt::format("{}: count {} is outside 1..1000", where, p.count));
    if (p.every < 24 || p.every > 24 * 3600) throw InvalidArgument(fmt::format("{}: every {} is outside 24..86400 frames", where, p.every));
    if (p.start < 0 || p.start > kFrameNever / 4) throw InvalidArgument(fmt::format("{}: start {} is out of range", where, p.start));
    RegionId r = p.region;
    if (r == kNoRegion) {
      if (!p.position || !std::isfinite(p.position->x) || !std::isfinite(p.position->y))
        throw InvalidArgument(fmt::format("{}: no region and no finite position", where));
      r = locate ? locate(*p.position) : graph.nearest_region(*p.position);
    }
    if (r == kNoRegion || r >= graph.size()) throw InvalidArgument(fmt::format("{}: region {} is out of range (the graph has {} regions)", where, r, graph.size()));
    out.push_back({p.enemy ? Player::kMin : Player::kMax, t->id, static_cast<std::uint16_t>(p.count), r, p.start, p.every});
  }
  return out;
}

RootState build_root(const Snapshot& snapshot, const model::ForwardModel& model, const RegionLocator& locate) {
  return Builder(snapshot, model, locate).build();
}

int main_group(const model::GameState& s, const SquadLink& l) noexcept {
  if (l.empty) return -1;
  for (int pass = 0; pass < 2; ++pass) {  // its own group first, then any of its kind
    for (int g = 0; g < s.size(); ++g) {
      const model::Group& grp = s.group(g);
      if (grp.player != Player::kMax || grp.type != l.type || grp.region != l.region) continue;
      const bool own = l.order == model::Order::kIdle ? grp.end <= s.frame()
                                                      : grp.order == l.order && grp.target == l.target && grp.end == l.until;
      if (pass == 1 || own) return g;
    }
  }
  return -1;
}

std::vector<SquadOrder> orders_from(const RootState& root, const model::ForwardModel& model,
                                    std::span<const model::GroupAction> actions) {
  const model::GameState& s = root.state;
  const model::RegionGraph& graph = model.graph();
  // Apply kMax's decision to a copy to learn each group's end frame (arrival, attack length).
  model::GameState after = s;
  if (!actions.empty()) {
    model.apply(after, Player::kMax, actions);
  } else {
    model::GroupAction ga[model::kMaxGroups];
    int n = 0;
    for (int g = 0; g < s.size(); ++g)
      if (s.group(g).player == Player::kMax && !s.group(g).is_building() && s.group(g).end <= s.frame())
        ga[n++] = {static_cast<std::int16_t>(g), {model::Order::kIdle, s.group(g).region}};
    model.apply(after, Player::kMax, {ga, static_cast<std::size_t>(n)});
  }
  std::vector<SquadOrder> out;
  out.reserve(root.squads.size());
  for (const SquadLink& l : root.squads) {
    SquadOrder o;
    o.squad = l.id;
    if (l.empty) {
      o.region = o.target_region = kNoRegion;
      o.expected_arrival = s.frame();
      out.push_back(o);
      continue;
    }
    const int gi = main_group(s, l);
    o.region = l.region;
    o.target_region = l.region;
    o.order = model::Order::kIdle;
    o.expected_arrival = s.frame();
    if (gi >= 0) {
      const model::Group& g = after.group(gi);
      o.order = g.order == model::Order::kNothing ? model::Order::kIdle : g.order;
      o.target_region = g.target;
      o.expected_arrival = g.end >= kFrameNever ? s.frame() : g.end;
    }
    o.target_position = graph.region(o.target_region).center;
    o.via = o.target_position;
    if (o.target_region != o.region)
      if (const model::Chokepoint* c = graph.chokepoint_between(o.region, o.target_region)) o.via = c->center;
    out.push_back(o);
  }
  return out;
}

}  // namespace staralgo::planner
