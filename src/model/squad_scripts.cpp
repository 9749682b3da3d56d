#include "staralgo/model/squad_scripts.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "army_strength.h"
#include "staralgo/core/error.h"
#include "staralgo/core/scratch.h"

namespace staralgo::model {

namespace {

constexpr const char* kScriptNames[kScriptCount] = {"none", "hold", "advance", "fall-back", "gather", "raid", "defend", "engage", "weakest"};

bool moving(const Group& g) noexcept { return g.order == Order::kMove || g.order == Order::kRetreat; }

}  // namespace

const char* to_string(Script s) noexcept {
  const int i = static_cast<int>(s);
  return i >= 0 && i < kScriptCount ? kScriptNames[i] : "?";
}

Script script_from_string(const char* name) noexcept {
  for (int i = 1; i < kScriptCount; ++i)
    if (std::strcmp(name, kScriptNames[i]) == 0) return static_cast<Script>(i);
  return Script::kNone;
}

void ScriptParams::validate() const {
  if (!(raid_margin > 0 && raid_margin < 1e6))
    throw InvalidArgument(fmt::format("ScriptParams.raid_margin = {}: must be in (0, 1e6)", raid_margin));
  if (!(engage_margin > 0 && engage_margin < 1e6))
    throw InvalidArgument(fmt::format("ScriptParams.engage_margin = {}: must be in (0, 1e6)", engage_margin));
}

ScriptPortfolio::ScriptPortfolio(const ForwardModel& model, ScriptParams params) : model_(&model), params_(params) {
  params_.validate();
  params_.enabled |= 1u << static_cast<int>(Script::kHold);
  params_.enabled &= kAllScripts;
}

// Occupancy of the regions that hold any group, from `p`'s side: a short list instead of a
// per-region table, so building it costs O(groups), not O(regions).
struct ScriptPortfolio::Situation {
  static constexpr std::uint8_t kOwnBuilding = 1, kEnemy = 2, kOwnMobile = 4;
  Player player = Player::kNone;  ///< whose side the flags and enemy lists take
  int n = 0;
  RegionId region[kMaxGroups];
  std::uint8_t flags[kMaxGroups];
  float own_pool[kMaxGroups];  ///< own mobile hit points there (points)
  /// The enemy groups there, as a list through the groups: enemy_head[entry], then
  /// enemy_next[group] (0xFF ends it), so asking whether a squad can hurt a region's enemies
  /// does not scan every group.
  std::uint8_t enemy_head[kMaxGroups];
  std::uint8_t enemy_next[kMaxGroups];
  /// The own groups there (buildings too), listed the same way: own_head[entry], own_next[group].
  std::uint8_t own_head[kMaxGroups];
  std::uint8_t own_next[kMaxGroups];
  // Per-squad memos, filled on first use by goal_of (the scripts of one squad ask the same
  // questions of the same regions): can the squad hurt an enemy there, its strength ratio there.
  mutable std::int8_t hurt[kMaxGroups];  ///< -1 unknown, else 0 / 1
  mutable double ratio[kMaxGroups];      ///< NaN unknown
  /// The reachable entries in increasing (distance from the squad, region id), when options()
  /// asks every script's goal of one squad (n_by_distance < 0: not built, goal_of scans). A nearest
  /// query is then the first accepted entry of this list instead of a pass over all of them.
  std::uint8_t by_distance[kMaxGroups];
  int n_by_distance = -1;

  void order_by_distance(const float* from_here) noexcept {
    // Insertion sort on (distance, region) keys kept beside the list: the lists are short (the
    // regions that hold a group), and a key compare is one load.
    float key_d[kMaxGroups];
    n_by_distance = 0;
    for (int k = 0; k < n; ++k) {
      const float d = from_here[region[k]];
      if (!(d < kUnreachable)) continue;
      int at = n_by_distance++;
      for (; at > 0; --at) {
        const float dj = key_d[at - 1];
        if (dj < d || (dj == d && region[by_distance[at - 1]] < region[k])) break;
        key_d[at] = dj;
        by_distance[at] = by_distance[at - 1];
      }
      key_d[at] = d;
      by_distance[at] = static_cast<std::uint8_t>(k);
    }
  }
};

void ScriptPortfolio::situation(const GameState& s, Player p, Situation& out) const noexcept {
  out.player = p;
  out.n = 0;
  out.n_by_distance = -1;
  // Region -> entry through a small open-addressed table (at most kMaxGroups regions, so it is
  // at most half full): a linear search of the entries per group was 3 % of a search's
  // instructions.
  constexpr unsigned kSlots = 2 * kMaxGroups;
  static_assert(kSlots == 256, "an 8-bit hash");
  std::uint8_t slot[kSlots];
  std::memset(slot, 0xFF, sizeof slot);
  for (int i = 0; i < s.size(); ++i) {
    const Group& g = s.group(i);
    if (g.count == 0) continue;
    unsigned h = (static_cast<unsigned>(g.region) * 0x9E3779B1u) >> 24;
    while (slot[h] != 0xFF && out.region[slot[h]] != g.region) h = (h + 1) & (kSlots - 1);
    const int k = slot[h] == 0xFF ? out.n : slot[h];
    if (k == out.n) {
      slot[h] = static_cast<std::uint8_t>(k);
      out.region[k] = g.region;
      out.flags[k] = 0;
      out.own_pool[k] = 0;
      out.hurt[k] = -1;
      out.ratio[k] = std::numeric_limits<double>::quiet_NaN();
      out.enemy_head[k] = 0xFF;
      out.own_head[k] = 0xFF;
      ++out.n;
    }
    if (g.player != p) {
      out.flags[k] |= Situation::kEnemy;
      out.enemy_next[i] = out.enemy_head[k];
      out.enemy_head[k] = static_cast<std::uint8_t>(i);
    } else {
      out.own_next[i] = out.own_head[k];
      out.own_head[k] = static_cast<std::uint8_t>(i);
      if (g.is_building()) {
        out.flags[k] |= Situation::kOwnBuilding;
      } else {
        out.flags[k] |= Situation::kOwnMobile;
        out.own_pool[k] += static_cast<float>(hp_to_points(g.hp)) * g.count;
      }
    }
  }
}

namespace {
// Ready groups of `p` clustered by (region, flyer), with their summed hit points and their
// members as a list in index order (head, then next[], up to tail), built in one pass.
struct Clusters {
  RegionId region[kMaxGroups];
  bool flyer[kMaxGroups];
  double pool[kMaxGroups];
  std::uint8_t head[kMaxGroups], tail[kMaxGroups], next[kMaxGroups];
  int n = 0;
  Clusters(const GameState& s, Player p) noexcept {
    const Frame now = s.frame();
    for (int i = 0; i < s.size(); ++i) {
      const Group& g = s.group(i);
      if (g.player != p || g.is_building() || g.end > now || g.count == 0) continue;
      int k = 0;
      while (k < n && !(region[k] == g.region && flyer[k] == g.is_flyer())) ++k;
      if (k == n) region[n] = g.region, flyer[n] = g.is_flyer(), pool[n] = 0, head[n] = static_cast<std::uint8_t>(i), ++n;
      else next[tail[k]] = static_cast<std::uint8_t>(i);
      tail[k] = static_cast<std::uint8_t>(i);
      pool[k] += hp_to_points(g.hp) * g.count;
    }
  }
};
}  // namespace

int ScriptPortfolio::ready_squads(const GameState& s, Player p) noexcept { return Clusters(s, p).n; }

void ScriptPortfolio::next_squad(const GameState& s, Player p, Squad& out) const noexcept {
  out.player = p;
  out.n = 0;
  // The cluster with the most hit points decides first (the first such on ties).
  const Clusters c(s, p);
  int best = -1;
  for (int k = 0; k < c.n; ++k)
    if (best < 0 || c.pool[k] > c.pool[best]) best = k;
  if (best < 0) return;
  out.region = c.region[best];
  out.flyer = c.flyer[best];
  for (int i = c.head[best];; i = c.next[i]) {
    out.members[out.n++] = static_cast<std::int16_t>(i);
    if (i == c.tail[best]) break;
  }
}

double ScriptPortfolio::strength_ratio(const GameState& s, const std::int16_t* ours, int n_ours, const std::int16_t* theirs,
                                       int n_theirs) const noexcept {
  // Lanchester's square law (detail::army_strengths).
  const detail::ArmyStrengths st = detail::army_strengths(model_->damage(), s, ours, n_ours, theirs, n_theirs);
  if (st.ours <= 0) return 0.0;
  if (st.theirs <= 0) return std::numeric_limits<double>::infinity();
  return st.ours / st.theirs;
}

double ScriptPortfolio::ratio_at(const GameState& s, const Squad& q, const Situation& sit, int k) const noexcept {
  // The squad against the enemies of region entry k, with the own groups standing there (not
  // moving) on the squad's side. The situation's lists name them without a scan of every group;
  // they run in decreasing index order, and are reversed so that the strength sums run in
  // increasing index order, as a scan's would.
  std::int16_t ours[kMaxGroups], theirs[kMaxGroups];
  int no = 0, nt = 0;
  for (int m = 0; m < q.n; ++m) ours[no++] = q.members[m];
  for (int ei = sit.enemy_head[k]; ei != 0xFF; ei = sit.enemy_next[ei]) theirs[nt++] = static_cast<std::int16_t>(ei);
  if (nt == 0) return std::numeric_limits<double>::infinity();
  std::reverse(theirs, theirs + nt);
  const int first_friend = no;
  for (int oi = sit.own_head[k]; oi != 0xFF; oi = sit.own_next[oi]) {
    if (moving(s.group(oi))) continue;
    bool member = false;
    for (int m = 0; m < q.n && !member; ++m) member = q.members[m] == oi;
    if (!member) ours[no++] = static_cast<std::int16_t>(oi);
  }
  std::reverse(ours + first_friend, ours + no);
  return strength_ratio(s, ours, no, theirs, nt);
}

RegionId ScriptPortfolio::goal_of(Script sc, const GameState& s, const Squad& q, const Situation& sit, bool& fight) const noexcept {
  fight = true;
  const float* from_here = model_->graph().distances_from(q.flyer, q.region);
  // The distance test comes first: `accept` may cost a strength ratio (memoised in `sit`, so
  // asking it only of regions that would win on distance changes no answer).
  auto nearest = [&](auto&& accept) {
    if (sit.n_by_distance >= 0) {
      for (int i = 0; i < sit.n_by_distance; ++i)
        if (accept(sit.by_distance[i])) return sit.region[sit.by_distance[i]];
      return kNoRegion;
    }
    RegionId best = kNoRegion;
    float best_d = kUnreachable;
    for (int k = 0; k < sit.n; ++k) {
      const float d = from_here[sit.region[k]];
      if (!(d < best_d || (d == best_d && best != kNoRegion && sit.region[k] < best))) continue;
      if (accept(k)) best_d = d, best = sit.region[k];
    }
    return best;
  };
  auto hurtable = [&](int k) {
    if (!(sit.flags[k] & Situation::kEnemy)) return false;
    if (sit.hurt[k] >= 0) return sit.hurt[k] > 0;
    bool hurt = false;
    for (int ei = sit.enemy_head[k]; ei != 0xFF; ei = sit.enemy_next[ei]) {
      const Group& e = s.group(ei);
      for (int m = 0; m < q.n && !hurt; ++m) {
        const Group& g = s.group(q.members[m]);
        hurt = model_->damage().dpf(g.player, g.type, e.type) > 0;
      }
      if (hurt) break;
    }
    sit.hurt[k] = hurt ? 1 : 0;
    return hurt;
  };
  auto ratio_of = [&](int k) {
    if (std::isnan(sit.ratio[k])) sit.ratio[k] = ratio_at(s, q, sit, k);
    return sit.ratio[k];
  };
  auto fall_back = [&] {
    // Already home (own buildings, no enemies): stay, instead of walking between two bases.
    for (int k = 0; k < sit.n; ++k)
      if (sit.region[k] == q.region && (sit.flags[k] & Situation::kOwnBuilding) && !(sit.flags[k] & Situation::kEnemy)) return q.region;
    RegionId r = nearest([&](int k) { return sit.region[k] != q.region && (sit.flags[k] & Situation::kOwnBuilding) && !(sit.flags[k] & Situation::kEnemy); });
    if (r == kNoRegion)
      r = nearest([&](int k) { return sit.region[k] != q.region && (sit.flags[k] & Situation::kOwnMobile) && !(sit.flags[k] & Situation::kEnemy); });
    return r == kNoRegion ? q.region : r;
  };
  switch (sc) {
    case Script::kNone:
    case Script::kHold:
      return q.region;
    case Script::kAdvance:
      return nearest(hurtable);
    case Script::kFallBack:
      fight = false;
      return fall_back();
    case Script::kGather: {
      // Join the largest army; once most of the army is together, strike with it as raid does.
      int best = -1;
      double total = 0;
      for (int k = 0; k < sit.n; ++k) {
        total += static_cast<double>(sit.own_pool[k]);
        if ((sit.flags[k] & Situation::kOwnMobile) && !(sit.flags[k] & Situation::kEnemy) &&
            from_here[sit.region[k]] < kUnreachable && (best < 0 || sit.own_pool[k] > sit.own_pool[best]))
          best = k;
      }
      if (best < 0) return q.region;
      if (sit.region[best] != q.region || static_cast<double>(sit.own_pool[best]) < 0.7 * total) return sit.region[best];
      const RegionId strike = nearest([&](int k) { return hurtable(k) && ratio_of(k) >= params_.raid_margin; });
      return strike == kNoRegion ? q.region : strike;
    }
    case Script::kRaid:
      return nearest([&](int k) { return hurtable(k) && ratio_of(k) >= params_.raid_margin; });
    case Script::kDefend:
      return nearest([&](int k) { return (sit.flags[k] & Situation::kOwnBuilding) && (sit.flags[k] & Situation::kEnemy); });
    case Script::kWeakest: {
      // The reachable enemy region the squad beats by the widest margin (its strength over the
      // defenders', the friends standing there on its side), at least raid_margin: a bare base
      // far away before a defended one near. Ties go to the nearer region, then the lower id.
      int best = -1;
      auto consider = [&](int k) {
        if (!hurtable(k)) return;
        const double r = ratio_of(k);
        if (!(r >= params_.raid_margin)) return;
        if (best < 0 || r > sit.ratio[best]) best = k;
      };
      // Both callers build the distance order for this script (option_for does it for weakest).
      for (int i = 0; i < sit.n_by_distance; ++i) consider(sit.by_distance[i]);
      return best < 0 ? kNoRegion : sit.region[best];
    }
    case Script::kEngage: {
      const RegionId target = nearest(hurtable);
      if (target == kNoRegion) return kNoRegion;
      int kt = 0;
      while (sit.region[kt] != target) ++kt;
      if (ratio_of(kt) >= params_.engage_margin) return target;
      fight = false;
      return fall_back();
    }
  }
  return kNoRegion;
}

// What member_action reads of a group that does not depend on the option: asked once per
// member however many options are evaluated.
struct ScriptPortfolio::MemberFacts {
  ForwardModel::Contact contact;
  bool contact_known = false;
  bool retreat_known = false;
  RegionId retreat = kNoRegion;  ///< a reachable retreat target, or kNoRegion
};

Action ScriptPortfolio::member_action(const GameState& s, int gi, bool fight, RegionId goal) const noexcept {
  MemberFacts facts;
  return member_action(s, gi, fight, goal, facts);
}

// ForwardModel::contact from the situation's list of the enemies in the member's region instead
// of a scan of every group (the situation has made that scan once for the whole squad).
void ScriptPortfolio::contact_from(const GameState& s, const Situation& sit, int gi, MemberFacts& facts) const noexcept {
  const Group& g = s.group(gi);
  if (g.player != sit.player) return;  // another side's view: member_action scans
  int k = 0;
  while (k < sit.n && sit.region[k] != g.region) ++k;
  if (k == sit.n) return;
  std::uint8_t enemies[kMaxGroups];
  int n = 0;
  for (int ei = sit.enemy_head[k]; ei != 0xFF; ei = sit.enemy_next[ei]) enemies[n++] = static_cast<std::uint8_t>(ei);
  facts.contact = model_->contact_among(s, gi, enemies, n);
  facts.contact_known = true;
}

Action ScriptPortfolio::member_action(const GameState& s, int gi, bool fight, RegionId goal, MemberFacts& facts) const noexcept {
  // action_for(legal_actions(...)) without building the list: the retreat target (a quadratic
  // scan) is looked up only when the answer can be a retreat. A test holds the two equal.
  const ForwardModel& fm = *model_;
  const Group& g = s.group(gi);
  if (g.is_building()) return {Order::kNothing, g.region};
  if (!facts.contact_known) facts.contact = fm.contact(s, gi), facts.contact_known = true;
  const ForwardModel::Contact& c = facts.contact;
  if (c.fighting()) {
    if (fight && c.can_hit) return {Order::kAttack, g.region};
    if (fm.params().allow_retreat || !c.can_hit) {
      if (!facts.retreat_known) {
        const RegionId r = fm.retreat_target(s, gi);
        facts.retreat = r != kNoRegion && fm.travel_frames(g, r) < kFrameNever ? r : kNoRegion;
        facts.retreat_known = true;
      }
      if (facts.retreat != kNoRegion) return {Order::kRetreat, facts.retreat};
    }
    if (c.can_hit) return {Order::kAttack, g.region};
  }
  const Action idle{Order::kIdle, g.region};
  if (goal == kNoRegion || goal == g.region || fm.damage().speed(g.player, g.type) <= 0) return idle;
  const RegionId best = step_towards(g.is_flyer(), g.region, goal);
  return best == kNoRegion ? idle : Action{Order::kMove, best};
}

RegionId ScriptPortfolio::step_towards(bool flyer, RegionId from, RegionId goal) const noexcept {
  const RegionGraph& graph = model_->graph();
  const auto nb = flyer ? graph.air_neighbours(from) : graph.neighbours(from);
  const std::size_t moves = std::min<std::size_t>(nb.size(), kMaxActionsPerGroup - 1);  // legal_actions' cap
  RegionId best = kNoRegion;
  // Distances are symmetric: the goal's row gives every neighbour's distance to it.
  const float* to_goal = graph.distances_from(flyer, goal);
  float best_d = to_goal[from];
  for (std::size_t i = 0; i < moves; ++i) {
    const float d = to_goal[nb[i]];
    if (d < best_d) best_d = d, best = nb[i];
  }
  return best;
}

RegionId ScriptPortfolio::long_move(const GameState& s, int gi, RegionId first, RegionId goal) const noexcept {
  const Group& g = s.group(gi);
  auto enemies_in = [&](RegionId r) {
    for (const Group& e : s.groups())
      if (e.player != g.player && e.region == r && e.count > 0) return true;
    return false;
  };
  RegionId at = first;
  for (int hop = 0; hop < kMaxLongMoveHops && at != goal && !enemies_in(at); ++hop) {
    const RegionId next = step_towards(g.is_flyer(), at, goal);
    if (next == kNoRegion || model_->travel_frames(g, next) >= kFrameNever) break;
    at = next;
  }
  return at;
}

bool ScriptPortfolio::option_for(const GameState& s, const Squad& q, Script script, ScriptOption& out, Action* actions) const noexcept {
  const int sc = static_cast<int>(script);
  if (q.n == 0 || sc <= 0 || sc >= kScriptCount || !(params_.enabled & (1u << sc))) return false;
  // Holding needs no map of the regions (it is the commonest decision of a playout).
  Situation sit;
  if (script != Script::kHold) situation(s, q.player, sit);
  // weakest ranks every region it beats, nearer first on a tie: it reads the distance order.
  if (script == Script::kWeakest) sit.order_by_distance(model_->graph().distances_from(q.flyer, q.region));
  bool fight = true;
  const RegionId goal = goal_of(script, s, q, sit, fight);
  if (goal == kNoRegion) return false;
  for (int m = 0; m < q.n; ++m) {
    MemberFacts facts;
    if (script != Script::kHold) contact_from(s, sit, q.members[m], facts);
    actions[m] = member_action(s, q.members[m], fight, goal, facts);
  }
  out = ScriptOption{script, fight, goal, static_cast<ScriptMask>(1u << sc)};
  return true;
}

int ScriptPortfolio::options(const GameState& s, const Squad& q, ScriptOption* out, Action* actions) const noexcept {
  if (q.n == 0) return 0;
  Situation sit;
  situation(s, q.player, sit);
  sit.order_by_distance(model_->graph().distances_from(q.flyer, q.region));
  Scratch<MemberFacts, kMaxGroups> facts;
  for (int m = 0; m < q.n; ++m) {
    facts[m] = MemberFacts{};
    if (!s.group(q.members[m]).is_building()) contact_from(s, sit, q.members[m], facts[m]);
  }
  int n = 0;
  // The (goal, fight) of each script seen so far and the option that stands for it: a member's
  // action depends on nothing else, so a repeated pair joins its option without recomputing.
  RegionId seen_goal[kScriptCount];
  bool seen_fight[kScriptCount];
  int seen_option[kScriptCount];
  int n_seen = 0;
  const bool merge_goals = params_.merge != ScriptParams::Merge::kNone;
  const bool merge_actions = params_.merge == ScriptParams::Merge::kActions;
  for (int sc = 1; sc < kScriptCount; ++sc) {
    if (!(params_.enabled & (1u << sc))) continue;
    bool fight = true;
    const RegionId goal = goal_of(static_cast<Script>(sc), s, q, sit, fight);
    if (goal == kNoRegion) continue;
    int repeat = -1;
    for (int k = 0; k < n_seen && repeat < 0 && merge_goals; ++k)
      if (seen_goal[k] == goal && seen_fight[k] == fight) repeat = seen_option[k];
    if (repeat >= 0) {
      out[repeat].scripts |= static_cast<ScriptMask>(1u << sc);
      continue;
    }
    Action* mine = actions + n * q.n;
    for (int m = 0; m < q.n; ++m) mine[m] = member_action(s, q.members[m], fight, goal, facts[m]);
    // The same actions as an earlier option: that option stands for this script too.
    int same = -1;
    for (int o = 0; o < n && same < 0 && merge_actions; ++o) {
      const Action* theirs = actions + o * q.n;
      bool eq = true;
      for (int m = 0; m < q.n && eq; ++m) eq = theirs[m] == mine[m];
      if (eq) same = o;
    }
    seen_goal[n_seen] = goal, seen_fight[n_seen] = fight, seen_option[n_seen++] = same >= 0 ? same : n;
    if (same >= 0) {
      out[same].scripts |= static_cast<ScriptMask>(1u << sc);
      continue;
    }
    out[n] = ScriptOption{static_cast<Script>(sc), fight, goal, static_cast<ScriptMask>(1u << sc)};
    ++n;
  }
  return n;
}

}  // namespace staralgo::model
