#include "staralgo/model/forward_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fight_memo.h"
#include "staralgo/core/error.h"

namespace staralgo::model {

void ModelParams::validate() const {
  // The model adds these to frames of a game: an upper bound keeps every sum far from Frame's
  // range (a day of game time is 2,073,600 frames).
  static constexpr Frame kMaxRuleFrames = 24 * 60 * 60 * 24;
  auto check = [](const char* name, Frame v, Frame lo) {
    if (v < lo || v > kMaxRuleFrames)
      throw InvalidArgument(fmt::format("ModelParams.{} = {} must be in [{}, {}] frames", name, v, lo, kMaxRuleFrames));
  };
  check("idle_frames", idle_frames, 1);
  check("disengage_frames", disengage_frames, 0);
  check("max_attack_frames", max_attack_frames, 1);
  combat_params.validate();
}

ForwardModel::ForwardModel(const UnitCatalog& catalog, const RegionGraph& graph,
                           const std::array<Upgrades, 2>& upgrades, ModelParams params, std::vector<Reinforcement> production)
    : catalog_(&catalog), graph_(&graph), params_(params), damage_(catalog, upgrades, params.damage), production_(std::move(production)) {
  params_.validate();
  if (graph.size() == 0) throw InvalidArgument("the region graph has no regions");
  validate_production();
  combat_ = CombatModel::create(params_.combat, params_.combat_params);
  if (params_.memo_fights) memo_id_ = detail::FightMemo::new_model_id();
}

ForwardModel::ForwardModel(SameRules, const ForwardModel& rules, std::vector<Reinforcement> production)
    : catalog_(rules.catalog_), graph_(rules.graph_), params_(rules.params_), damage_(rules.damage_), production_(std::move(production)),
      memo_id_(rules.memo_id_) {
  validate_production();
  combat_ = CombatModel::create(params_.combat, params_.combat_params);
}

std::unique_ptr<ForwardModel> ForwardModel::with_production(std::vector<Reinforcement> production) const {
  return std::unique_ptr<ForwardModel>(new ForwardModel(SameRules{}, *this, std::move(production)));
}

void ForwardModel::validate_production() const {
  const UnitCatalog& catalog = *catalog_;
  const RegionGraph& graph = *graph_;
  if (production_.size() > static_cast<std::size_t>(kMaxReinforcements))
    throw InvalidArgument(fmt::format("{} production entries: at most {}", production_.size(), kMaxReinforcements));
  for (std::size_t i = 0; i < production_.size(); ++i) {
    const Reinforcement& r = production_[i];
    if (!catalog.contains(r.type) || catalog.type(r.type).is_building || !catalog.type(r.type).is_plannable)
      throw InvalidArgument(fmt::format("production[{}]: unit type {} is not a plannable mobile unit", i, r.type));
    if (r.region >= graph.size()) throw InvalidArgument(fmt::format("production[{}]: region {} is out of range", i, r.region));
    if (r.count < 1 || r.count > 1000) throw InvalidArgument(fmt::format("production[{}]: count {} is outside 1..1000", i, r.count));
    if (r.every < 24 || r.every > 24 * 3600) throw InvalidArgument(fmt::format("production[{}]: every {} is outside 24..86400 frames", i, r.every));
    if (r.start < 0 || r.start > kFrameNever / 4) throw InvalidArgument(fmt::format("production[{}]: start {} is out of range", i, r.start));
    if (r.player != Player::kMax && r.player != Player::kMin) throw InvalidArgument(fmt::format("production[{}]: no player", i));
  }
}

ForwardModel::~ForwardModel() = default;

Group ForwardModel::make_group(Player p, UnitTypeId type, int count, RegionId region, Frame now) const noexcept {
  const UnitType& t = catalog_->type(type);
  Group g;
  g.type = type;
  g.player = p;
  g.flags = static_cast<std::uint8_t>((t.is_building ? Group::kFlagBuilding : 0) | (t.is_flyer ? Group::kFlagFlyer : 0));
  g.order = t.is_building ? Order::kNothing : Order::kIdle;
  g.region = g.target = region;
  g.count = static_cast<std::uint16_t>(std::clamp(count, 0, 0xFFFF));
  g.hp = std::max(1, t.max_pool()) * kHpOne;
  g.start = now;
  g.end = t.is_building ? kFrameNever : now;
  return g;
}

bool ForwardModel::terminal(const GameState& s) const noexcept {
  bool any[2] = {false, false}, mobile[2] = {false, false};
  for (const Group& g : s.groups()) {
    any[index_of(g.player)] = true;
    if (!g.is_building()) mobile[index_of(g.player)] = true;
  }
  return !any[0] || !any[1] || (!mobile[0] && !mobile[1]);
}

Player ForwardModel::to_move(const GameState& s) const noexcept {
  // One pass for what terminal() and two has_ready() scans would each read (a playout asks
  // this before every decision).
  bool any[2] = {false, false}, mobile[2] = {false, false}, ready[2] = {false, false};
  const Frame now = s.frame();
  for (const Group& g : s.groups()) {
    const int side = index_of(g.player);
    any[side] = true;
    if (g.is_building()) continue;
    mobile[side] = true;
    ready[side] |= g.end <= now;
  }
  if (!any[0] || !any[1] || (!mobile[0] && !mobile[1])) return Player::kNone;
  if (ready[0] && ready[1]) return s.first_mover();
  return ready[0] ? Player::kMax : (ready[1] ? Player::kMin : Player::kNone);
}

bool ForwardModel::exposed(const Group& g, Frame now) const noexcept {
  if (g.order != Order::kMove && g.order != Order::kRetreat) return true;
  if (g.end <= now) return true;  // arrived this frame, not yet relocated
  return now - g.start < params_.disengage_frames;
}

Frame ForwardModel::travel_frames(const Group& g, RegionId to) const noexcept {
  if (to == g.region) return 0;
  const float speed = damage_.speed(g.player, g.type);
  if (speed <= 0) return kFrameNever;
  const float d = g.is_flyer() ? graph_->air_distance(g.region, to) : graph_->ground_distance(g.region, to);
  if (!std::isfinite(d)) return kFrameNever;
  return std::max<Frame>(1, static_cast<Frame>(std::ceil(d / speed)));
}

bool ForwardModel::in_contact_among(const GameState& s, const std::uint8_t* idx, int n) const noexcept {
  const Frame now = s.frame();
  for (int i = 0; i < n; ++i) {
    const Group& a = s.group(idx[i]);
    if (a.count == 0 || a.order == Order::kMove || a.order == Order::kRetreat || !exposed(a, now)) continue;
    for (int j = 0; j < n; ++j) {
      const Group& b = s.group(idx[j]);
      if (b.player == a.player || b.count == 0 || !exposed(b, now)) continue;
      if (can_hurt(a.player, a.type, b.type)) return true;
    }
  }
  return false;
}

// The rule of in_contact_among over every group of region r, filtered in place: listing the
// region's groups first (as advance's step does once for all regions) made the callers outside
// the step, which ask about one region, 0.4 % dearer per iteration (callgrind, both benchmark
// scenarios).
bool ForwardModel::in_contact(const GameState& s, RegionId r) const noexcept {
  const Frame now = s.frame();
  for (const Group& a : s.groups()) {
    if (a.region != r || a.count == 0 || a.order == Order::kMove || a.order == Order::kRetreat || !exposed(a, now)) continue;
    for (const Group& b : s.groups()) {
      if (b.region != r || b.player == a.player || b.count == 0 || !exposed(b, now)) continue;
      if (can_hurt(a.player, a.type, b.type)) return true;
    }
  }
  return false;
}

RegionId ForwardModel::retreat_target(const GameState& s, int gi) const noexcept {
  const Group& g = s.group(gi);
  // Occupancy of regions: friendly buildings, friendly units, enemies.
  RegionId best = kNoRegion;
  int best_class = 3;
  float best_d = kUnreachable;
  for (const Group& f : s.groups()) {
    if (f.player != g.player || f.region == g.region) continue;
    bool enemy = false;
    for (const Group& e : s.groups())
      if (e.player != g.player && e.region == f.region) {
        enemy = true;
        break;
      }
    if (enemy) continue;
    const int cls = f.is_building() ? 0 : 1;
    const float d = g.is_flyer() ? graph_->air_distance(g.region, f.region) : graph_->ground_distance(g.region, f.region);
    if (!std::isfinite(d)) continue;
    if (cls < best_class || (cls == best_class && (d < best_d || (d == best_d && f.region < best)))) {
      best = f.region;
      best_class = cls;
      best_d = d;
    }
  }
  return best;
}

// What one enemy group e in g's region adds to g's contact.
void ForwardModel::note_enemy(const Group& g, const Group& e, Frame now, Contact& c) const noexcept {
  if (e.count == 0 || !exposed(e, now)) return;
  c.enemy_here = true;
  if (can_hurt(g.player, g.type, e.type)) c.can_hit = true;
  if (e.order != Order::kMove && e.order != Order::kRetreat && can_hurt(e.player, e.type, g.type)) c.threatened = true;
}

ForwardModel::Contact ForwardModel::contact(const GameState& s, int gi) const noexcept {
  const Group& g = s.group(gi);
  Contact c;
  for (const Group& e : s.groups())
    if (e.player != g.player && e.region == g.region) note_enemy(g, e, s.frame(), c);
  return c;
}

ForwardModel::Contact ForwardModel::contact_among(const GameState& s, int gi, const std::uint8_t* enemies, int n) const noexcept {
  const Group& g = s.group(gi);
  Contact c;
  for (int k = 0; k < n; ++k) note_enemy(g, s.group(enemies[k]), s.frame(), c);
  return c;
}

int ForwardModel::legal_actions(const GameState& s, int gi, Action* out) const noexcept {
  const Group& g = s.group(gi);
  if (g.is_building()) {
    out[0] = {Order::kNothing, g.region};
    return 1;
  }
  const Contact c = contact(s, gi);
  const bool can_hit = c.can_hit;
  int n = 0;
  if (c.fighting()) {
    if (can_hit) out[n++] = {Order::kAttack, g.region};
    if (params_.allow_retreat || !can_hit) {
      const RegionId r = retreat_target(s, gi);
      if (r != kNoRegion && travel_frames(g, r) < kFrameNever) out[n++] = {Order::kRetreat, r};
    }
    if (n > 0) return n;
  }
  out[n++] = {Order::kIdle, g.region};
  if (damage_.speed(g.player, g.type) <= 0) return n;
  auto nb = g.is_flyer() ? graph_->air_neighbours(g.region) : graph_->neighbours(g.region);
  for (RegionId r : nb) {
    if (n >= kMaxActionsPerGroup) break;
    out[n++] = {Order::kMove, r};
  }
  return n;
}

int ForwardModel::build_input(const GameState& s, RegionId r, CombatInput& in) const noexcept {
  in.n = {0, 0};
  in.table = &damage_;
  for (int i = 0; i < s.size(); ++i)
    if (s.group(i).region == r) add_combatant(s, i, in);
  return in.n[0] + in.n[1];
}

int ForwardModel::build_input_among(const GameState& s, const std::uint8_t* idx, int n, CombatInput& in) const noexcept {
  in.n = {0, 0};
  in.table = &damage_;
  for (int k = 0; k < n; ++k) add_combatant(s, idx[k], in);
  return in.n[0] + in.n[1];
}

void ForwardModel::add_combatant(const GameState& s, int i, CombatInput& in) const noexcept {
  const Group& g = s.group(i);
  if (g.count == 0 || !exposed(g, s.frame())) return;
  Combatant& c = in.add(index_of(g.player));
  c.group = static_cast<std::int16_t>(i);
  c.type = g.type;
  c.shoots = g.order != Order::kMove && g.order != Order::kRetreat;
  c.count = g.count;
  c.hp = static_cast<float>(g.hp) / kHpOne;
  c.volley = !(g.flags & Group::kFlagFired);
}

bool ForwardModel::write_back(GameState& s, const CombatInput& in) const noexcept {
  bool wiped = false;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < in.n[side]; ++k) {
      const Combatant& c = in.side[side][k];
      Group& g = s.group(c.group);
      const float cnt = std::max(0.0f, std::round(c.count));
      g.count = static_cast<std::uint16_t>(cnt);
      wiped |= g.count == 0;
      g.hp = std::max<HitPoints>(1, static_cast<HitPoints>(std::lround(std::max(0.0f, c.hp) * kHpOne)));
      if (!c.volley) g.flags |= Group::kFlagFired;
    }
  return wiped;
}

Frame ForwardModel::next_spawn(Frame now) const noexcept {
  Frame best = kFrameNever;
  for (const Reinforcement& r : production_) {
    const Frame f = now < r.start ? r.start : r.start + ((now - r.start) / r.every + 1) * r.every;
    best = std::min(best, f);
  }
  return best;
}

bool ForwardModel::spawn(GameState& s, Frame f) const noexcept {
  bool added = false;
  for (const Reinforcement& r : production_) {
    if (f < r.start || (f - r.start) % r.every != 0) continue;
    bool has_building = false;
    for (const Group& g : s.groups()) has_building |= g.player == r.player && g.is_building();
    if (has_building && s.add(make_group(r.player, r.type, r.count, r.region, f))) added = true;
  }
  return added;
}

void ForwardModel::served_delays(const GameState& s, CombatInput& in) noexcept {
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < in.n[side]; ++k) {
      Combatant& c = in.side[side][k];
      const float served = 2.0f * s.group(c.group).engaged;
      if (served > 0 && std::isfinite(c.delay)) c.delay = std::max(0.0f, c.delay - served);
    }
}

void ForwardModel::remove_dead(GameState& s) const noexcept {
  for (int i = 0; i < s.size();)
    if (s.group(i).count == 0) s.remove(i);
    else ++i;
}

CombatResult ForwardModel::resolve_combat(GameState& s, RegionId r, float frames) const noexcept {
  CombatInput in;
  build_input(s, r, in);
  combat_->prepare(in);
  const CombatResult res = combat_->simulate(in, frames);
  write_back(s, in);
  remove_dead(s);
  return res;
}

bool ForwardModel::play_fight(GameState& s, CombatInput& in, float frames) const noexcept {
  using detail::FightMemo;
  const std::uint64_t key = memo_id_ ? FightMemo::key(memo_id_, s, in, frames) : 0;
  FightMemo* memo = key ? &FightMemo::local() : nullptr;  // one thread-local lookup per fight
  if (memo && memo->recall_outcome(key, in)) return write_back(s, in);
  std::int16_t built[2][FightMemo::kMaxCombatants];
  if (memo)
    for (int side = 0; side < 2; ++side)
      for (int k = 0; k < in.n[side]; ++k) built[side][k] = in.side[side][k].group;
  combat_->prepare(in);
  served_delays(s, in);
  combat_->simulate(in, frames);
  if (memo) memo->store_outcome(key, built, in);
  return write_back(s, in);
}

float ForwardModel::fight_length(const GameState& s, CombatInput& in) const noexcept {
  using detail::FightMemo;
  const std::uint64_t key = memo_id_ ? FightMemo::key(memo_id_, s, in, FightMemo::kLengthTag) : 0;
  FightMemo* memo = key ? &FightMemo::local() : nullptr;
  float len = 0;
  if (memo && memo->find_length(key, len)) return len;
  combat_->prepare(in);
  served_delays(s, in);
  len = combat_->predict_length(in);
  if (memo) memo->store_length(key, len);
  return len;
}

void ForwardModel::settle_fights(GameState& s) const noexcept {
  const Frame now = s.frame();
  RegionId seen[kMaxGroups];
  int n = 0;
  bool any = false;
  CombatInput in;
  for (const Group& g : s.groups()) {
    if (std::find(seen, seen + n, g.region) != seen + n) continue;
    seen[n++] = g.region;
    if (!in_contact(s, g.region)) continue;
    bool leaving = false;
    for (const Group& o : s.groups())
      leaving |= o.region == g.region && (o.order == Order::kMove || o.order == Order::kRetreat) && o.end > now;
    if (leaving) continue;
    build_input(s, g.region, in);
    play_fight(s, in, 0.0f);
    any = true;
  }
  if (any) remove_dead(s);
}

void ForwardModel::schedule_attacks(GameState& s, RegionId r) const noexcept {
  const Frame now = s.frame();
  Frame end = now + params_.idle_frames;
  if (in_contact(s, r)) {
    CombatInput in;
    build_input(s, r, in);
    const float len = fight_length(s, in);
    if (std::isfinite(len)) end = now + std::clamp<Frame>(static_cast<Frame>(std::ceil(len)), 1, params_.max_attack_frames);
  } else {
    end = now;  // nothing to fight: ready at once
  }
  for (Group& g : s.groups())
    if (g.region == r && g.order == Order::kAttack) {
      g.end = end;
      if (end == now) g.order = Order::kIdle;
    }
}

void ForwardModel::apply(GameState& s, Player p, std::span<const GroupAction> actions) const noexcept {
  const Frame now = s.frame();
  // Both players ready (a simultaneous decision point)? The scan stops at the first ready group
  // of the side not yet seen to be ready (a playout asks this at every squad's decision).
  bool simultaneous = false;
  {
    bool ready[2] = {false, false};
    for (const Group& g : s.groups()) {
      if (g.is_building() || g.end > now) continue;
      ready[index_of(g.player)] = true;
      if (ready[0] && ready[1]) {
        simultaneous = true;
        break;
      }
    }
  }
  RegionId attack_regions[kMaxGroups];
  int n_attack = 0;
  for (const GroupAction& ga : actions) {
    if (ga.group < 0 || ga.group >= s.size()) continue;
    Group& g = s.group(ga.group);
    if (g.player != p || g.is_building()) continue;
    g.order = ga.action.order;
    g.start = now;
    switch (ga.action.order) {
      case Order::kMove:
      case Order::kRetreat: {
        const Frame t = travel_frames(g, ga.action.target);
        if (t >= kFrameNever || ga.action.target == g.region) {
          g.order = Order::kIdle;
          g.target = g.region;
          g.end = frame_add(now, params_.idle_frames);
        } else {
          g.target = ga.action.target;
          g.end = frame_add(now, t);
        }
        break;
      }
      case Order::kAttack:
        g.target = g.region;
        g.end = now + 1;
        if (std::find(attack_regions, attack_regions + n_attack, g.region) == attack_regions + n_attack)
          attack_regions[n_attack++] = g.region;
        break;
      case Order::kNothing:
      case Order::kIdle:
        g.order = Order::kIdle;
        g.target = g.region;
        g.end = frame_add(now, params_.idle_frames);
        break;
    }
  }
  if (params_.convoy) {
    // Moves issued together from one region to one region end together, at the slowest arrival.
    for (std::size_t i = 0; i < actions.size(); ++i) {
      const GroupAction& ga = actions[i];
      if (ga.group < 0 || ga.group >= s.size()) continue;
      Group& g = s.group(ga.group);
      if (g.player != p || g.start != now || (g.order != Order::kMove && g.order != Order::kRetreat)) continue;
      Frame slowest = g.end;
      for (std::size_t j = i + 1; j < actions.size(); ++j) {
        const int h = actions[j].group;
        if (h < 0 || h >= s.size()) continue;
        const Group& o = s.group(h);
        if (o.player == p && o.start == now && o.order == g.order && o.region == g.region && o.target == g.target)
          slowest = std::max(slowest, o.end);
      }
      for (std::size_t j = i; j < actions.size(); ++j) {
        const int h = actions[j].group;
        if (h < 0 || h >= s.size()) continue;
        Group& o = s.group(h);
        if (o.player == p && o.start == now && o.order == g.order && o.region == g.region && o.target == g.target) o.end = slowest;
      }
    }
  }
  for (int k = 0; k < n_attack; ++k) schedule_attacks(s, attack_regions[k]);
  if (simultaneous) s.set_first_mover(opponent(s.first_mover()));
}

#if defined(_MSC_VER)
#define STARALGO_NOINLINE __declspec(noinline)
#else
#define STARALGO_NOINLINE __attribute__((noinline))
#endif
namespace {
// The per-thread region -> mark map of ForwardModel::advance (see there).
STARALGO_NOINLINE std::uint8_t* region_marks() noexcept {
  static thread_local std::uint8_t marks[kMaxRegions];
  return marks;
}
}  // namespace

void ForwardModel::advance(GameState& s, Frame limit) const noexcept {
  // A step's regions, then those whose fights may have changed: a group can add two to the
  // second list (the region it leaves and the one it reaches), so it holds two per group.
  RegionId regions[2 * kMaxGroups];
  CombatInput in;  // built once per call (not zeroed), refilled per fight
  // Each step marks, per region, the players present — a direct map from region to a byte, not
  // a search per group — and lists the groups of the contested regions (both players present,
  // the only ones that can fight; usually none or one) by index. The map is per thread,
  // zero-initialised and all zero between steps (each step resets the entries it used), so no
  // call clears its 1 KiB (that was 1 % of a search's instructions). A contested region's entry
  // holds kContested + its slot while the step lists its groups.
  // Its address is asked once per call, from a function the compiler cannot see into: in a
  // shared library (the Python module) each access to a thread_local is a call to
  // __tls_get_addr, and GCC re-derives the address at every use rather than keep it (four
  // calls a step; 3.2 % of a Python search's time, docs/benchmarks.md).
  std::uint8_t* const mark_of_region = region_marks();
  constexpr std::uint8_t kContested = 4;
  static_assert(kContested + kMaxGroups <= 256, "a region's mark is one byte");
  const bool skip_quiet_exits = params_.skip_quiet_exits;
  for (int guard = 0; guard < 100000; ++guard) {
    // One pass: is the game over, is anyone ready, and when is the next event. The ends of the
    // exposure windows of groups leaving a region (`exiting`) are events only where the other
    // side is present (ModelParams::skip_quiet_exits), which the region marks below tell.
    const Frame now = s.frame();
    Frame next = kFrameNever;
    bool any[2] = {false, false}, mobile[2] = {false, false}, ready = false;
    std::uint8_t exiting[kMaxGroups];
    int n_exiting = 0;
    for (int i = 0; i < s.size(); ++i) {
      const Group& g = s.group(i);
      any[index_of(g.player)] = true;
      if (g.is_building()) continue;
      mobile[index_of(g.player)] = true;
      ready |= g.end <= now;
      next = std::min(next, g.end);
      if ((g.order == Order::kMove || g.order == Order::kRetreat) && now - g.start < params_.disengage_frames) {
        if (skip_quiet_exits) exiting[n_exiting++] = static_cast<std::uint8_t>(i);
        else next = std::min(next, g.start + params_.disengage_frames);
      }
    }
    if (ready || !any[0] || !any[1] || (!mobile[0] && !mobile[1])) return;

    // Fights in every region in contact progress by the step. Only regions holding groups of
    // both players can be in contact (a cheap filter before the pairwise test).
    int nr = 0;
    for (const Group& g : s.groups()) {
      std::uint8_t& mark = mark_of_region[g.region];
      if (mark == 0) regions[nr++] = g.region;
      mark |= static_cast<std::uint8_t>(1u << index_of(g.player));
    }
    for (int k = 0; k < n_exiting; ++k) {
      const Group& g = s.group(exiting[k]);
      if (mark_of_region[g.region] == 3) next = std::min(next, g.start + params_.disengage_frames);
    }
    if (!production_.empty()) next = std::min(next, next_spawn(now));
    if (next <= now) next = now + 1;
    const bool capped = next > limit;
    if (capped) next = std::max(limit, now);
    const float dt = static_cast<float>(next - now);
    // Slot k: contested region contested[k] (in order of first appearance), its groups
    // members[first[k] .. first[k] + count[k]) in index order; slot_of[i]: group i's slot, or
    // kNoSlot outside contested regions.
    constexpr std::uint8_t kNoSlot = 0xFF;
    RegionId contested[kMaxGroups];
    int nc = 0;
    for (int k = 0; k < nr; ++k) {
      std::uint8_t& mark = mark_of_region[regions[k]];
      if (mark == 3) {
        mark = static_cast<std::uint8_t>(kContested + nc);
        contested[nc++] = regions[k];
      } else {
        mark = 0;
      }
    }
    bool fought_any = false, wiped = false;  // a fight was fought; a group was wiped out
    std::uint8_t slot_of[kMaxGroups], fought[kMaxGroups];  // fought[k]: slot k fought this step
    if (nc > 0) {
      std::uint8_t count[kMaxGroups], first[kMaxGroups], members[kMaxGroups];
      for (int k = 0; k < nc; ++k) count[k] = 0;
      for (int i = 0; i < s.size(); ++i) {
        const std::uint8_t mark = mark_of_region[s.group(i).region];
        slot_of[i] = mark >= kContested ? static_cast<std::uint8_t>(mark - kContested) : kNoSlot;
        if (slot_of[i] != kNoSlot) ++count[slot_of[i]];
      }
      for (int k = 0, at = 0; k < nc; at += count[k++]) first[k] = static_cast<std::uint8_t>(at);
      {
        std::uint8_t fill[kMaxGroups];
        for (int k = 0; k < nc; ++k) fill[k] = first[k];
        for (int i = 0; i < s.size(); ++i)
          if (slot_of[i] != kNoSlot) members[fill[slot_of[i]]++] = static_cast<std::uint8_t>(i);
      }
      for (int k = 0; k < nc; ++k) mark_of_region[contested[k]] = 0;
      for (int k = 0; k < nc && dt > 0; ++k) {
        fought[k] = 0;
        if (!in_contact_among(s, members + first[k], count[k])) continue;
        fought[k] = 1;
        build_input_among(s, members + first[k], count[k], in);
        wiped |= play_fight(s, in, dt);
        fought_any = true;
      }
    }
    // Time served in a fight counts towards the approach delay of the next step; a group not
    // fighting starts afresh.
    if (dt > 0)
      for (int i = 0; i < s.size(); ++i) {
        Group& g = s.group(i);
        const bool in_fight = nc > 0 && slot_of[i] != kNoSlot && fought[slot_of[i]] && exposed(g, now);
        g.engaged = in_fight ? static_cast<std::uint8_t>(std::min(255.0f, std::round((2.0f * g.engaged + dt) / 2.0f))) : 0;
        if (!in_fight) g.flags &= static_cast<std::uint8_t>(~Group::kFlagFired);
      }
    if (wiped) remove_dead(s);
    s.set_frame(next);
    if (capped) return;

    // Completed orders, and units produced now (they are ready: a decision point).
    int nd = 0;
    const bool spawned = !production_.empty() && spawn(s, next);
    bool completed = spawned;
    bool someone_ready = false;  // a unit group's order ended now: the next pass would return
    for (Group& g : s.groups()) {
      if ((g.order == Order::kMove || g.order == Order::kRetreat) && g.start + params_.disengage_frames == next &&
          std::find(regions, regions + nd, g.region) == regions + nd)
        regions[nd++] = g.region;  // it just left the fight in its source region
      if (g.is_building() || g.end > next) continue;
      completed = someone_ready = true;
      if (g.order == Order::kMove || g.order == Order::kRetreat) {
        if (std::find(regions, regions + nd, g.target) == regions + nd) regions[nd++] = g.target;
        g.region = g.target;
        g.order = Order::kIdle;
      }
    }
    // Fights whose participants changed get new Attack end frames; decided fights release
    // their Attack groups at once.
    for (const Group& g : s.groups())
      if (g.order == Order::kAttack && std::find(regions, regions + nd, g.region) == regions + nd) {
        if (!in_contact(s, g.region)) regions[nd++] = g.region;
      }
    for (int k = 0; k < nd; ++k) {
      bool has_attack = false;
      for (const Group& g : s.groups()) has_attack |= g.order == Order::kAttack && g.region == regions[k] && g.end > next;
      if (has_attack) schedule_attacks(s, regions[k]);
    }
    // Groups can only become mergeable when an order completed or a fight changed them, and
    // buildings only when one was produced.
    if (completed || fought_any) s.merge_groups(spawned);
    // A group ready now stays ready through the merge (a merged group ends at the earlier end):
    // return without the next step's first pass, which would find it and return.
    if (someone_ready) return;
  }
}

void ForwardModel::normalize_root(GameState& s) const noexcept {
  const Frame now = s.frame();
  for (Group& g : s.groups()) {
    const UnitType& t = catalog_->type(g.type);
    g.flags = static_cast<std::uint8_t>((t.is_building ? Group::kFlagBuilding : 0) | (t.is_flyer ? Group::kFlagFlyer : 0));
    if (g.is_building()) {
      g.order = Order::kNothing;
      g.target = g.region;
      g.end = kFrameNever;
      continue;
    }
    // Committed orders (a move under way, a fight being fought) keep their end frame on both
    // sides; everything else of kMax is free to act now.
    const bool committed = (g.order == Order::kMove || g.order == Order::kRetreat || g.order == Order::kAttack) && g.end > now;
    if (g.player == Player::kMax && !committed) {
      g.end = now;
      g.start = std::min(g.start, now);
    } else if (g.end < now) {
      g.end = now;
    }
    if (g.start > now) g.start = now;
    if (g.order == Order::kNothing) g.order = Order::kIdle;
    if (g.order != Order::kMove && g.order != Order::kRetreat) g.target = g.region;
  }
  s.set_first_mover(Player::kMax);
  remove_dead(s);
  s.merge_groups();
}

}  // namespace staralgo::model
