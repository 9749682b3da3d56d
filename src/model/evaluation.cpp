#include "staralgo/model/evaluation.h"

#include <algorithm>
#include <cmath>

namespace staralgo::model {

double DestroyScoreEvaluation::side_score(const ForwardModel& m, const GameState& s, Player p) const noexcept {
  double total = 0;
  for (const Group& g : s.groups()) {
    if (g.player != p) continue;
    const UnitType& t = m.catalog().type(g.type);
    // Units with no destroy score (e.g. modded data) still count a little.
    double worth = t.destroy_score > 0 ? t.destroy_score : 1.0;
    if (hp_weighted_ && t.max_pool() > 0)
      worth *= std::clamp(static_cast<double>(g.hp) / (static_cast<double>(t.max_pool()) * kHpOne), 0.0, 1.0);
    total += worth * g.count;
  }
  return total;
}

double DestroyScoreEvaluation::value(const ForwardModel& m, const GameState& s) const noexcept {
  const double f = side_score(m, s, Player::kMax), e = side_score(m, s, Player::kMin);
  const double sum = f + e;
  return sum > 0 ? (f - e) / sum : 0.0;
}

}  // namespace staralgo::model
