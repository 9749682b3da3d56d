// Army strength by Lanchester's square law, for comparing two lists of groups without playing
// their fight: the scripts' strength ratio (ScriptPortfolio::strength_ratio) and the evaluation's
// threat term (DestroyScoreEvaluation::threatened) both read it.
#pragma once

#include <cstdint>

#include "staralgo/model/damage_table.h"
#include "staralgo/model/game_state.h"

namespace staralgo::model::detail {

struct ArmyStrengths {
  double ours = 0;    ///< (summed damage rate against theirs) x (summed hit points) of ours
  double theirs = 0;  ///< the same of theirs against ours
};

/// Each side's strength is its summed damage rate, each unit's rate its mean over the other
/// side's units, times its summed hit points. A side facing no units has no rate (strength 0).
/// The sums run in list order.
ArmyStrengths army_strengths(const DamageTable& dt, const GameState& s, const std::int16_t* ours, int n_ours,
                             const std::int16_t* theirs, int n_theirs) noexcept;

}  // namespace staralgo::model::detail
