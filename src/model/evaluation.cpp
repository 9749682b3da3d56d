#include "staralgo/model/evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "staralgo/core/error.h"

namespace staralgo::model {

void EvaluationParams::validate() const {
  if (!(concentration >= 0 && concentration <= 1))
    throw InvalidArgument(fmt::format("EvaluationParams.concentration = {}: must be in [0, 1]", concentration));
}

DestroyScoreEvaluation::DestroyScoreEvaluation(const EvaluationParams& params) : params_(params) { params_.validate(); }

double DestroyScoreEvaluation::worth(const ForwardModel& m, const Group& g) const noexcept {
  const UnitType& t = m.catalog().type(g.type);
  // Units with no destroy score (e.g. modded data) still count a little.
  double w = t.destroy_score > 0 ? t.destroy_score : 1.0;
  if (params_.hp_weighted && t.max_pool() > 0)
    w *= std::clamp(static_cast<double>(g.hp) / (static_cast<double>(t.max_pool()) * kHpOne), 0.0, 1.0);
  return w * g.count;
}

double DestroyScoreEvaluation::side_score(const ForwardModel& m, const GameState& s, Player p) const noexcept {
  double total = 0;
  for (const Group& g : s.groups())
    if (g.player == p) total += worth(m, g);
  return total;
}

double DestroyScoreEvaluation::concentration(const ForwardModel& m, const GameState& s, Player p) const noexcept {
  // A short list of the regions p's mobile groups stand in (a state holds at most kMaxGroups).
  RegionId region[kMaxGroups];
  double there[kMaxGroups];
  int n = 0;
  double total = 0;
  for (const Group& g : s.groups()) {
    if (g.player != p || g.is_building() || g.count == 0) continue;
    const double w = worth(m, g);
    int k = 0;
    while (k < n && region[k] != g.region) ++k;
    if (k == n) region[n] = g.region, there[n++] = 0;
    there[k] += w;
    total += w;
  }
  if (total <= 0) return 0.0;
  return *std::max_element(there, there + n) / total;
}

double DestroyScoreEvaluation::value(const ForwardModel& m, const GameState& s) const noexcept {
  const double f = side_score(m, s, Player::kMax), e = side_score(m, s, Player::kMin);
  const double sum = f + e;
  const double material = sum > 0 ? (f - e) / sum : 0.0;
  const double w = params_.concentration;
  if (w <= 0) return material;
  const double position = concentration(m, s, Player::kMax) - concentration(m, s, Player::kMin);
  return (1 - w) * material + w * position;
}

}  // namespace staralgo::model
