// Evaluation: how good a state is for kMax, in [-1, 1].
//
// The default is the original's destroy-score balance v = (F - E) / (F + E), F and E the summed
// BWAPI destroy scores of each side, with two fixes: it is 0 (not NaN) when both sides are gone,
// and each group counts in proportion to its remaining hit points (a group at 1 HP is not worth a
// fresh one). The time discount 0.999^(dt/10) of the original is a separate function so searches
// apply it at backup. Replaceable: implement Evaluation. Implementations must be thread-safe.
#pragma once

#include "staralgo/model/forward_model.h"

namespace staralgo::model {

class Evaluation {
 public:
  virtual ~Evaluation() = default;
  /// Value for kMax in [-1, 1]; never NaN.
  virtual double value(const ForwardModel& m, const GameState& s) const noexcept = 0;
};

class DestroyScoreEvaluation final : public Evaluation {
 public:
  explicit DestroyScoreEvaluation(bool hp_weighted = true) : hp_weighted_(hp_weighted) {}
  double value(const ForwardModel& m, const GameState& s) const noexcept override;
  /// The summed (hp-weighted) destroy score of one side.
  double side_score(const ForwardModel& m, const GameState& s, Player p) const noexcept;

 private:
  bool hp_weighted_;
};

}  // namespace staralgo::model
