#include "staralgo/model/evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "army_strength.h"
#include "staralgo/core/error.h"

namespace staralgo::model {

void EvaluationParams::validate() const {
  if (!(concentration >= 0 && concentration <= 1))
    throw InvalidArgument(fmt::format("EvaluationParams.concentration = {}: must be in [0, 1]", concentration));
  if (!(threat >= 0 && threat <= 1)) throw InvalidArgument(fmt::format("EvaluationParams.threat = {}: must be in [0, 1]", threat));
  if (threat_frames < 0) throw InvalidArgument(fmt::format("EvaluationParams.threat_frames = {}: must be >= 0", threat_frames));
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

void DestroyScoreEvaluation::threatened(const ForwardModel& m, const GameState& s, double (&loss)[2]) const noexcept {
  loss[0] = loss[1] = 0;
  const Frame now = s.frame();
  const Frame horizon = params_.threat_frames;
  // Whether a mobile group can stand in region r in time: the rest of its move, then the walk
  // from where it is going (or stands) at its own speed.
  auto arrives = [&](const Group& g, RegionId r) {
    const bool moving = g.order == Order::kMove || g.order == Order::kRetreat;
    Group from = g;
    from.region = moving ? g.target : g.region;
    const Frame walk = m.travel_frames(from, r);
    const std::int64_t rest = moving ? std::max<std::int64_t>(0, std::int64_t{g.end} - now) : 0;
    return walk < kFrameNever && rest + walk <= horizon;
  };
  bool done[kMaxGroups] = {};
  for (int i = 0; i < s.size(); ++i) {
    const Group& b = s.group(i);
    if (done[i] || !b.is_building() || b.count == 0) continue;
    const Player q = b.player;
    const RegionId r = b.region;
    std::int16_t att[kMaxGroups], def[kMaxGroups], base[kMaxGroups];
    int na = 0, nd = 0, nb = 0;
    double worth_there = 0;
    for (int j = 0; j < s.size(); ++j) {
      const Group& g = s.group(j);
      if (g.count == 0) continue;
      if (g.is_building()) {
        if (g.player == q && g.region == r) {
          done[j] = true;
          worth_there += worth(m, g);
          base[nb++] = static_cast<std::int16_t>(j);
        }
      } else if (arrives(g, r)) {
        if (g.player == q) def[nd++] = static_cast<std::int16_t>(j);
        else att[na++] = static_cast<std::int16_t>(j);
      }
    }
    if (na == 0) continue;
    // The base's own buildings defend it only when they fire at the attackers (static defence);
    // the others are what is at stake, not strength (a Hatchery's hit points do not fight).
    for (int k = 0; k < nb; ++k) {
      const Group& g = s.group(base[k]);
      bool fires = false;
      for (int j = 0; j < na && !fires; ++j) fires = m.damage().dpf(g.player, g.type, s.group(att[j]).type) > 0;
      if (fires) def[nd++] = base[k];
    }
    if (nd == 0) {  // nothing defends it: lost to any attacker that can hurt it
      bool hurts = false;
      for (int j = 0; j < na && !hurts; ++j)
        for (int k = 0; k < nb && !hurts; ++k) hurts = m.damage().dpf(s.group(att[j]).player, s.group(att[j]).type, s.group(base[k]).type) > 0;
      if (hurts) loss[index_of(q)] += worth_there;
      continue;
    }
    const detail::ArmyStrengths st = detail::army_strengths(m.damage(), s, att, na, def, nd);
    if (st.ours > st.theirs) loss[index_of(q)] += worth_there * (1.0 - st.theirs / st.ours);
  }
}

double DestroyScoreEvaluation::value(const ForwardModel& m, const GameState& s) const noexcept {
  const double f = side_score(m, s, Player::kMax), e = side_score(m, s, Player::kMin);
  const double sum = f + e;
  const double material = sum > 0 ? (f - e) / sum : 0.0;
  double v = material;
  if (params_.threat > 0 && sum > 0) {
    double loss[2];
    threatened(m, s, loss);
    // Within [-1, 1] without a clamp: L_p is at most p's own building worth, t at most 1.
    v = material + params_.threat * (loss[index_of(Player::kMin)] - loss[index_of(Player::kMax)]) / sum;
  }
  const double w = params_.concentration;
  if (w <= 0) return v;
  const double position = concentration(m, s, Player::kMax) - concentration(m, s, Player::kMin);
  return (1 - w) * v + w * position;
}

}  // namespace staralgo::model
