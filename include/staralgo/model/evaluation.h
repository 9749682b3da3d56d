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

/// Terms beside the material balance.
struct EvaluationParams {
  bool hp_weighted = true;  ///< a group counts in proportion to its remaining hit points
  /// Weight w of the concentration term: v = (1 - w) * material + w * (C_max - C_min), where C_p
  /// is the share of p's mobile army (destroy score) standing in its largest region — an army
  /// split over regions can be beaten in parts (plan-quality issue, item 4). 0 = material only,
  /// the default: at 0.1 MCTSCD beat material-only Negamax more often but self-play turned to
  /// draws and time stopped paying (docs/algorithms.md, "Evaluation and discount").
  double concentration = 0.0;
  /// Weight t of the threat term: buildings that a stronger enemy army can reach within
  /// `threat_frames` count as partly lost — v = material + t * (L_min - L_max) / (F + E), where
  /// L_p sums, over each region holding p's buildings, their worth times 1 - D/A when the
  /// Lanchester strength A of the enemy's mobile groups that can arrive there in time exceeds the
  /// strength D of p's own that can (with the buildings themselves). It values a position whose
  /// fights lie past the horizon: an army next to an undefended base is worth more than the same
  /// army far away, and a base left bare beside the enemy's army less (docs/algorithms.md). 0 =
  /// off, the default.
  double threat = 0.0;
  Frame threat_frames = 720;  ///< how far ahead the threat term looks (travel frames)
  void validate() const;  ///< throws InvalidArgument naming the field
};

class DestroyScoreEvaluation final : public Evaluation {
 public:
  explicit DestroyScoreEvaluation(bool hp_weighted = true) { params_.hp_weighted = hp_weighted; }
  explicit DestroyScoreEvaluation(const EvaluationParams& params);
  double value(const ForwardModel& m, const GameState& s) const noexcept override;
  /// The summed (hp-weighted) destroy score of one side.
  double side_score(const ForwardModel& m, const GameState& s, Player p) const noexcept;
  /// The share of p's mobile worth in the region where most of it stands (0 when it has none).
  double concentration(const ForwardModel& m, const GameState& s, Player p) const noexcept;
  /// L_p of the threat term (see EvaluationParams::threat), in destroy score, for p = kMax and kMin.
  void threatened(const ForwardModel& m, const GameState& s, double (&loss)[2]) const noexcept;

 private:
  double worth(const ForwardModel& m, const Group& g) const noexcept;
  EvaluationParams params_;
};

}  // namespace staralgo::model
