#include "army_strength.h"

#include "staralgo/core/fixed_point.h"

namespace staralgo::model::detail {

ArmyStrengths army_strengths(const DamageTable& dt, const GameState& s, const std::int16_t* ours, int n_ours,
                             const std::int16_t* theirs, int n_theirs) noexcept {
  // The groups are read once into what the pairwise loop needs (each attacker's row of the
  // damage table, each target's column in it); the sums run in the same order as over the
  // groups themselves.
  struct Packed {
    const float* row;  ///< its damage per frame against each dense type (nullptr: hits nothing)
    int column;        ///< its dense type (-1: nothing hits it)
    double count, hp;
  };
  Packed a_side[kMaxGroups], b_side[kMaxGroups];
  auto pack = [&](const std::int16_t* idx, int n, Packed* out) {
    for (int i = 0; i < n; ++i) {
      const Group& g = s.group(idx[i]);
      out[i] = {dt.dpf_row(g.player, g.type), dt.dense_index(g.type), static_cast<double>(g.count), hp_to_points(g.hp)};
    }
  };
  pack(ours, n_ours, a_side);
  pack(theirs, n_theirs, b_side);
  auto side = [](const Packed* a, int na, const Packed* b, int nb, double& attack, double& hp) {
    double targets = 0;
    for (int j = 0; j < nb; ++j) targets += b[j].count;
    attack = hp = 0;
    for (int i = 0; i < na; ++i) {
      double rate = 0;
      if (a[i].row)
        for (int j = 0; j < nb; ++j)
          if (b[j].column >= 0) rate += static_cast<double>(a[i].row[b[j].column]) * b[j].count;
      if (targets > 0) attack += a[i].count * rate / targets;
      hp += a[i].count * a[i].hp;
    }
  };
  double ao, ho, at, ht;
  side(a_side, n_ours, b_side, n_theirs, ao, ho);
  side(b_side, n_theirs, a_side, n_ours, at, ht);
  return {ao * ho, at * ht};
}

}  // namespace staralgo::model::detail
