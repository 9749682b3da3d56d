// Lanchester's square law (docs/algorithms.md, "Combat models"): dx/dt = -a y, dy/dt = -b x, where x, y are the units
// of each side that the other can hurt, a = (mean per-unit rate of Min against Max) / (mean Max
// unit pool) and b symmetrically. With I = sqrt(ab): Max wins when b x0^2 > a y0^2, in
// T = atanh(y0 sqrt(a/b) / x0) / I frames, with sqrt(x0^2 - (a/b) y0^2) survivors; at time t,
// x(t) = x0 cosh(It) - y0 sqrt(a/b) sinh(It). One-sided fights (a = 0 or b = 0) are linear:
// y falls at b x0 per frame, so T = y0 / (b x0). Casualties are removed in target order, whole
// units first, the fractional rest as a wound on the next unit.
//
// Fixes against the original: the returned length (a shadowed local), the one-sided duration
// (missing the opponent count), the stale flag and the enemy-side comparator.
#include <algorithm>
#include <cmath>
#include <limits>

#include "combat_common.h"

namespace staralgo::model {

namespace {

struct Side {
  float units = 0;     // hurtable units
  float mean_hp = 0;   // their mean pool
  float mean_rate = 0; // mean per-unit effective damage rate of this side's shooters vs the other
};

Side side_of(const CombatInput& in, int s) noexcept {
  Side r;
  float hp_sum = 0, rate_sum = 0, shooters = 0;
  const int o = 1 - s;
  for (int i = 0; i < in.n[s]; ++i) {
    const Combatant& c = in.side[s][i];
    if (c.count <= 0) continue;
    bool hurtable = false;
    for (int k = 0; k < in.n[o] && !hurtable; ++k)
      hurtable = in.side[o][k].count > 0 && in.side[o][k].shoots && detail::dpf_of(in, o, in.side[o][k], c) > 0;
    if (hurtable) {
      r.units += c.count;
      hp_sum += c.count * c.hp;
    }
    if (c.shoots) {
      rate_sum += c.count * detail::rate_vs_pool(in, s, c, -1);
      shooters += c.count;
    }
  }
  r.mean_hp = r.units > 0 ? hp_sum / r.units : 0;
  // Per hurtable unit, so that the square law's "y units fire" uses the same y that dies.
  r.mean_rate = r.units > 0 ? rate_sum / r.units : (shooters > 0 ? rate_sum / shooters : 0);
  return r;
}

// Total damage per frame side s deals (every shooter, whatever the enemy can hurt back).
float side_shooter_rate(const CombatInput& in, int s) noexcept {
  float r = 0;
  for (int i = 0; i < in.n[s]; ++i) {
    const Combatant& c = in.side[s][i];
    if (c.count > 0 && c.shoots) r += c.count * detail::rate_vs_pool(in, s, c, -1);
  }
  return r;
}

void remove_units(CombatInput& in, int s, float casualties) noexcept {
  // Casualties in units -> damage: walk the target order converting units to pool.
  const int by = 1 - s;
  for (int j = 0; j < in.n[s] && casualties > 1e-6f; ++j) {
    Combatant& t = in.side[s][j];
    if (t.count <= 0) continue;
    bool hurt = false;
    for (int i = 0; i < in.n[by] && !hurt; ++i)
      hurt = in.side[by][i].shoots && detail::dpf_of(in, by, in.side[by][i], t) > 0;  // even if it died meanwhile
    if (!hurt) continue;
    if (casualties >= t.count - 1e-4f) {
      casualties -= t.count;
      t.count = 0;
      continue;
    }
    const float whole = std::floor(casualties + 1e-4f);
    t.count -= whole;
    casualties -= whole;
    if (casualties > 0) t.hp -= casualties * t.hp / t.count;
    casualties = 0;
  }
}

class Lanchester final : public CombatModel {
 public:
  explicit Lanchester(CombatParams p) : CombatModel(p) {}
  CombatModelKind kind() const noexcept override { return CombatModelKind::kLanchester; }

  struct Solution {
    float length = std::numeric_limits<float>::infinity();
    float a = 0, b = 0, x0 = 0, y0 = 0;
    int winner = -1;  // 0 Max, 1 Min, 2 draw
    bool one_sided = false;  // one side has nothing the other can hurt
  };

  static Solution solve(const CombatInput& in) noexcept {
    const Side X = side_of(in, 0), Y = side_of(in, 1);
    Solution s;
    s.x0 = X.units;
    s.y0 = Y.units;
    s.a = X.mean_hp > 0 ? Y.mean_rate / X.mean_hp : 0;  // Max units killed per frame per Min unit
    s.b = Y.mean_hp > 0 ? X.mean_rate / Y.mean_hp : 0;
    const float a = s.a, b = s.b, x0 = s.x0, y0 = s.y0;
    // A side with nothing the enemy can hurt (Mutalisks against Zealots) cannot lose; the
    // other side then dies linearly at the first side's total rate.
    if (x0 <= 0 && y0 <= 0) return s;
    if (y0 <= 0 || x0 <= 0) {
      const bool max_safe = x0 <= 0;
      const float victims_pool = max_safe ? y0 * Y.mean_hp : x0 * X.mean_hp;
      const float total_rate = max_safe ? side_shooter_rate(in, 0) : side_shooter_rate(in, 1);
      if (total_rate <= 0) {
        s.a = s.b = 0;  // the safe side cannot shoot either: no fight
        return s;
      }
      s.length = victims_pool / total_rate;
      s.winner = max_safe ? 0 : 1;
      s.one_sided = true;
      return s;
    }
    if ((a <= 0 || y0 <= 0) && (b <= 0 || x0 <= 0)) return s;  // nobody can hurt anybody
    if (a <= 0 || y0 <= 0) {
      s.length = y0 > 0 ? y0 / (b * x0) : 0;
      s.winner = 0;
    } else if (b <= 0 || x0 <= 0) {
      s.length = x0 > 0 ? x0 / (a * y0) : 0;
      s.winner = 1;
    } else {
      const float I = std::sqrt(a * b), Ra = std::sqrt(a / b), Rb = std::sqrt(b / a);
      const float margin = b * x0 * x0 - a * y0 * y0;
      if (std::fabs(margin) <= 1e-6f * (b * x0 * x0 + a * y0 * y0)) {
        // Exact draw: both decay as e^{-It}; call it over when half a unit is left.
        s.length = std::log(2.0f * std::max(x0, y0) + 1.0f) / I;
        s.winner = 2;
      } else if (margin > 0) {
        s.length = std::atanh(std::min(0.999999f, y0 * Ra / x0)) / I;
        s.winner = 0;
      } else {
        s.length = std::atanh(std::min(0.999999f, x0 * Rb / y0)) / I;
        s.winner = 1;
      }
    }
    return s;
  }

  float predict_length(const CombatInput& in) const noexcept override {
    return detail::length_after_suicides(in, [this](const CombatInput& x) { return length_of(x); });
  }

  float length_of(const CombatInput& in) const noexcept {
    const Solution s = solve(in);
    if (s.winner < 0) return std::numeric_limits<float>::infinity();
    return std::min(s.length, static_cast<float>(params_.max_frames));
  }

  CombatResult simulate(CombatInput& in, float frames) const noexcept override {
    detail::spend_suicide_attacks(in);  // one strike each, at once: this model has no approach
    const Solution s = solve(in);
    if (s.winner < 0) return detail::finish(in, 0, true);
    const float limit = frames > 0 ? frames : static_cast<float>(params_.max_frames);
    const float t = std::min(limit, s.length);
    float x = s.x0, y = s.y0;
    if (s.one_sided) {
      // Linear attrition of the side that can be hurt.
      const float left = std::max(0.0f, 1.0f - t / s.length);
      if (s.winner == 0) y = s.y0 * left;
      else x = s.x0 * left;
    } else if (s.a <= 0) {
      y = std::max(0.0f, s.y0 - s.b * s.x0 * t);
    } else if (s.b <= 0) {
      x = std::max(0.0f, s.x0 - s.a * s.y0 * t);
    } else {
      const float I = std::sqrt(s.a * s.b), Ra = std::sqrt(s.a / s.b), Rb = std::sqrt(s.b / s.a);
      const float c = std::cosh(I * t), sh = std::sinh(I * t);
      x = std::max(0.0f, s.x0 * c - s.y0 * Ra * sh);
      y = std::max(0.0f, s.y0 * c - s.x0 * Rb * sh);
    }
    const bool done = t >= s.length;
    if (done) {
      // The loser reaches zero at the end (both for an exact draw).
      if (s.winner == 2) x = y = 0;
      else if (s.winner == 0) y = 0;
      else x = 0;
    }
    remove_units(in, 0, s.x0 - x);
    remove_units(in, 1, s.y0 - y);
    return detail::finish(in, t, done);
  }
};

}  // namespace

std::unique_ptr<CombatModel> make_lanchester(CombatParams p) { return std::make_unique<Lanchester>(p); }

}  // namespace staralgo::model
