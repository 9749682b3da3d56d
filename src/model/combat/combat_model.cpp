#include "staralgo/model/combat_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "combat_common.h"
#include "staralgo/core/error.h"

namespace staralgo::model {

std::unique_ptr<CombatModel> make_sustained(CombatParams p);
std::unique_ptr<CombatModel> make_decreased(CombatParams p);
std::unique_ptr<CombatModel> make_lanchester(CombatParams p);

const char* to_string(CombatModelKind k) noexcept {
  switch (k) {
    case CombatModelKind::kSustained: return "sustained";
    case CombatModelKind::kDecreased: return "decreased";
    case CombatModelKind::kLanchester: return "lanchester";
  }
  return "?";
}

CombatModelKind parse_combat_model(std::string_view name) {
  for (auto k : {CombatModelKind::kSustained, CombatModelKind::kDecreased, CombatModelKind::kLanchester})
    if (name == to_string(k)) return k;
  throw InvalidArgument(fmt::format("unknown combat model '{}' (sustained, decreased or lanchester)", name));
}

const char* to_string(TargetOrder t) noexcept {
  switch (t) {
    case TargetOrder::kThreat: return "threat";
    case TargetOrder::kLearnedPriority: return "learned";
    case TargetOrder::kDestroyScore: return "destroy-score";
  }
  return "?";
}

void CombatParams::validate() const {
  if (!(splash_weight >= 0.0f && splash_weight <= 1.0f))
    throw InvalidArgument(fmt::format("CombatParams.splash_weight = {} is outside [0, 1]", splash_weight));
  if (!(retarget_range_px >= 0.0f && retarget_range_px <= 1024.0f))
    throw InvalidArgument(fmt::format("CombatParams.retarget_range_px = {} is outside [0, 1024]", retarget_range_px));
  if (!(retarget_ring >= 1.0f && retarget_ring <= 1000.0f))
    throw InvalidArgument(fmt::format("CombatParams.retarget_ring = {} is outside [1, 1000]", retarget_ring));
  if (max_frames <= 0) throw InvalidArgument(fmt::format("CombatParams.max_frames = {} must be positive", max_frames));
}

std::unique_ptr<CombatModel> CombatModel::create(CombatModelKind kind, CombatParams params) {
  params.validate();
  switch (kind) {
    case CombatModelKind::kSustained: return make_sustained(params);
    case CombatModelKind::kDecreased: return make_decreased(params);
    case CombatModelKind::kLanchester: return make_lanchester(params);
  }
  throw InvalidArgument("unknown combat model");
}

float CombatModel::predict_length(const CombatInput& in) const noexcept {
  if (!in.can_hurt(0) && !in.can_hurt(1)) return std::numeric_limits<float>::infinity();
  CombatInput copy = in;
  return simulate(copy, 0).frames;
}

float CombatInput::alive(int s) const noexcept {
  float a = 0;
  for (int i = 0; i < n[s]; ++i) a += side[s][i].count;
  return a;
}

bool CombatInput::can_hurt(int s) const noexcept {
  const int o = 1 - s;
  for (int i = 0; i < n[s]; ++i) {
    const Combatant& a = side[s][i];
    if (a.count <= 0 || !a.shoots) continue;
    for (int j = 0; j < n[o]; ++j)
      if (side[o][j].count > 0 && detail::dpf_of(*this, s, a, side[o][j]) > 0) return true;
  }
  return false;
}

namespace {

// The original's learned "killed earlier" priorities, by attacker composition (docs/algorithms.md,
// "Combat models").
float learned_priority(int type, int table) noexcept {
  struct P { int type; float v; };
  static constexpr P kAir[] = {{0, 1}, {3, 1}, {8, 1}, {12, 1}, {34, 1}, {37, 1}, {38, 1}, {43, 1}, {44, 1}, {58, 1}, {103, 1}, {124, 1}};
  static constexpr P kGround[] = {{9, 2.0f}, {146, 1.92308f}, {65, 1.45515f}, {37, 1.45455f}, {38, 1.41284f}, {66, 1.40566f},
      {71, 1.38462f}, {103, 1.36364f}, {8, 1.35294f}, {162, 1.32727f}, {2, 1.31667f}, {43, 1.28f}, {0, 1.26766f}, {30, 1.24303f},
      {83, 1.23529f}, {3, 1.21233f}, {41, 1.2f}, {32, 1.2f}, {61, 1.1875f}, {7, 1.15625f}, {5, 1.13397f}, {68, 1.11842f},
      {46, 1.09091f}, {64, 1.07955f}, {34, 1.0297f}, {144, 1.0f}, {60, 1.0f}, {39, 0.984375f}, {67, 0.969231f}, {124, 0.866667f}, {12, 0.666667f}};
  static constexpr P kMixed[] = {{103, 3.14286f}, {43, 2.66667f}, {37, 2.36f}, {66, 2.0f}, {61, 2.0f}, {2, 1.94118f}, {65, 1.8f},
      {0, 1.71875f}, {38, 1.63636f}, {30, 1.6f}, {3, 1.6f}, {5, 1.56f}, {39, 1.53846f}, {162, 1.5f}, {46, 1.33333f}, {8, 1.33333f},
      {64, 1.33333f}, {124, 1.2f}, {7, 1.14286f}, {144, 1.0f}, {32, 1.0f}, {83, 1.0f}, {67, 1.0f}, {71, 1.0f}, {68, 0.75f},
      {34, 0.583333f}, {41, 0.5f}};
  auto look = [type](const auto& tab) {
    for (const auto& p : tab)
      if (p.type == type) return p.v;
    return 0.0f;
  };
  return table == 0 ? look(kAir) : table == 1 ? look(kGround) : look(kMixed);
}

}  // namespace

void CombatModel::prepare(CombatInput& in) const noexcept {
  const UnitCatalog& cat = in.table->catalog();
  for (int s = 0; s < 2; ++s) {
    const int o = 1 - s;
    // Composition of the attackers (side o) for the learned tables.
    bool any_air = false, any_ground = false;
    for (int k = 0; k < in.n[o]; ++k) {
      if (in.side[o][k].count <= 0) continue;
      (cat.type(in.side[o][k].type).is_flyer ? any_air : any_ground) = true;
    }
    const int table = any_air && !any_ground ? 0 : (!any_air ? 1 : 2);
    float score[kMaxGroups];
    for (int j = 0; j < in.n[s]; ++j) {
      Combatant& c = in.side[s][j];
      const UnitType& t = cat.type(c.type);
      c.passive = t.is_building && !t.can_attack;
      c.suicide = t.is_suicide;
      float best_dpf = 0, own_range = 0, enemy_range = 0;
      for (int k = 0; k < in.n[o]; ++k) {
        const Combatant& e = in.side[o][k];
        if (e.count <= 0) continue;
        const float d = in.table->dpf(static_cast<Player>(s), c.type, e.type);
        if (d > 0) {
          best_dpf = std::max(best_dpf, d);
          own_range = std::max(own_range, in.table->range_px(static_cast<Player>(s), c.type, e.type));
        }
        if (in.table->dpf(static_cast<Player>(o), e.type, c.type) > 0)
          enemy_range = std::max(enemy_range, in.table->range_px(static_cast<Player>(o), e.type, c.type));
      }
      switch (params_.target_order) {
        case TargetOrder::kThreat: score[j] = c.hp > 0 ? best_dpf / c.hp : 0; break;
        case TargetOrder::kLearnedPriority: score[j] = learned_priority(c.type, table); break;
        case TargetOrder::kDestroyScore: score[j] = static_cast<float>(t.destroy_score); break;
      }
      c.delay = 0;
      if (params_.model_range && best_dpf > 0 && enemy_range > own_range) {
        const float speed = in.table->speed(static_cast<Player>(s), c.type);
        c.delay = speed > 0 ? (enemy_range - own_range) / speed : std::numeric_limits<float>::infinity();
      }
    }
    // Stable insertion sort: passive last, then score descending (n is small).
    for (int a = 1; a < in.n[s]; ++a) {
      Combatant c = in.side[s][a];
      float sc = score[a];
      int b = a - 1;
      auto before = [&](int k) {
        const Combatant& x = in.side[s][k];
        if (x.passive != c.passive) return c.passive == false;
        return score[k] < sc;
      };
      while (b >= 0 && before(b)) {
        in.side[s][b + 1] = in.side[s][b];
        score[b + 1] = score[b];
        --b;
      }
      in.side[s][b + 1] = c;
      score[b + 1] = sc;
    }
  }
}

namespace detail {

bool is_flyer(const CombatInput& in, const Combatant& c) noexcept { return in.table->catalog().type(c.type).is_flyer; }

float rate_vs_pool(const CombatInput& in, int s, const Combatant& a, int air) noexcept {
  const int o = 1 - s;
  float pool = 0, time = 0;
  for (int j = 0; j < in.n[o]; ++j) {
    const Combatant& t = in.side[o][j];
    if (t.count <= 0) continue;
    if (air >= 0 && is_flyer(in, t) != (air == 1)) continue;
    const float d = dpf_of(in, s, a, t);
    if (d <= 0) continue;
    const float p = t.count * t.hp;
    pool += p;
    time += p / d;
  }
  return time > 0 ? pool / time : 0.0f;
}

float hurtable_pool(const CombatInput& in, int s, int air) noexcept {
  const int by = 1 - s;
  float pool = 0;
  for (int j = 0; j < in.n[s]; ++j) {
    const Combatant& t = in.side[s][j];
    if (t.count <= 0) continue;
    if (air >= 0 && is_flyer(in, t) != (air == 1)) continue;
    bool hurt = false;
    for (int i = 0; i < in.n[by] && !hurt; ++i)
      hurt = in.side[by][i].count > 0 && in.side[by][i].shoots && dpf_of(in, by, in.side[by][i], t) > 0;
    if (hurt) pool += t.count * t.hp;
  }
  return pool;
}

float allocate_damage(CombatInput& in, int s, float damage, int air) noexcept {
  const int by = 1 - s;
  for (int j = 0; j < in.n[s] && damage > 0; ++j) {
    Combatant& t = in.side[s][j];
    if (t.count <= 0 || t.hp <= 0) continue;
    if (air >= 0 && is_flyer(in, t) != (air == 1)) continue;
    // Attackers that died during this same step still dealt the damage: no count test here.
    bool hurt = false;
    for (int i = 0; i < in.n[by] && !hurt; ++i) hurt = in.side[by][i].shoots && dpf_of(in, by, in.side[by][i], t) > 0;
    if (!hurt) continue;
    const float whole = std::floor(damage / t.hp + 1e-4f);
    if (whole >= t.count) {
      damage -= t.count * t.hp;
      t.count = 0;
      continue;
    }
    t.count -= whole;
    damage -= whole * t.hp;
    // The remainder wounds the next unit; fold it into the average so no damage is lost.
    t.hp -= damage / t.count;
    damage = 0;
  }
  return damage;
}

bool has_suicide(const CombatInput& in) noexcept {
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < in.n[s]; ++i)
      if (in.side[s][i].suicide && in.side[s][i].count > 0 && in.side[s][i].shoots) return true;
  return false;
}

void spend_suicide_attacks(CombatInput& in) noexcept {
  for (int s = 0; s < 2; ++s) {
    const int o = 1 - s;
    for (int i = 0; i < in.n[s]; ++i) {
      Combatant& a = in.side[s][i];
      if (!a.suicide || !a.shoots) continue;
      for (int j = 0; j < in.n[o] && a.count > 0; ++j) {
        Combatant& t = in.side[o][j];
        if (t.count <= 0 || t.hp <= 0) continue;
        const float per = dpf_of(in, s, a, t) * cooldown_of(in, a, t);  // one strike
        if (per <= 0) continue;
        const float pool = t.count * t.hp;
        const float used = std::min(a.count, std::max(1.0f, std::ceil(pool / per - 1e-4f)));
        a.count -= used;
        const float dealt = used * per;
        const float whole = std::floor(dealt / t.hp + 1e-4f);
        if (whole >= t.count) {
          t.count = 0;
          continue;
        }
        t.count -= whole;
        t.hp -= std::max(0.0f, dealt - whole * t.hp) / t.count;  // the rest wounds the next unit, as an average
      }
    }
  }
}

CombatResult finish(const CombatInput& in, float frames, bool finished) noexcept {
  CombatResult r;
  r.frames = frames;
  r.finished = finished;
  const float a0 = in.alive(0), a1 = in.alive(1);
  if (a0 > 0 && a1 <= 0) r.winner = Player::kMax;
  else if (a1 > 0 && a0 <= 0) r.winner = Player::kMin;
  else if (a0 > 0 && a1 > 0 && finished) {
    // Stalemate: the side that can still hurt the other holds the field.
    const bool h0 = in.can_hurt(0), h1 = in.can_hurt(1);
    r.winner = h0 && !h1 ? Player::kMax : (h1 && !h0 ? Player::kMin : Player::kNone);
  }
  return r;
}

}  // namespace detail
}  // namespace staralgo::model
