// Match statistics a reviewer accepts: the score with its Wilson interval, a paired interval over
// the side-swapped game pairs a match plays (as engine testing does: a pair shares its seed and
// scenario, so pairing removes the scenario's and the side's share of the variance), the Elo
// difference with its interval, and a sequential probability ratio test of "A is stronger than
// B by elo1" against "by elo0" with stated error rates.
//
// The formulas and their sources are in docs/results.md ("How the numbers are computed"); the
// tests check them against published values.
#pragma once

#include <span>
#include <string>

namespace staralgo::planner {

/// Two-sided 95 % normal quantile.
inline constexpr double kZ95 = 1.959963984540054;
/// Elo figures are clamped here (a score of 0 or 1 has no finite Elo).
inline constexpr double kEloClamp = 800;

struct Interval {
  double low = 0;
  double high = 0;
};

/// Wilson score interval of a proportion: `points` successes out of `n` trials (a draw counts
/// half a point). n <= 0 gives [0, 1].
Interval wilson_interval(double points, double n, double z = kZ95) noexcept;

/// Elo difference whose expected score is `score` (logistic, 400-point scale), clamped to
/// +-kEloClamp; and its inverse.
double elo_from_score(double score) noexcept;
double score_from_elo(double elo) noexcept;

/// Pentanomial statistics of the games' scores for A (1 win, 0.5 draw, 0 loss), taken as consecutive pairs (game 2k and 2k + 1 share seed and
/// scenario with sides swapped); pair score = mean of the two. An odd last game is left out.
struct PairedScore {
  int pairs = 0;
  int counts[5] = {0, 0, 0, 0, 0};  ///< pairs scoring 0, 0.5, 1, 1.5, 2 points
  double mean = 0;                  ///< mean pair score / 2, in [0, 1]
  /// Variance of one pair's score (on the [0, 1] scale): the sample variance, but never below
  /// that of the counts with half a pseudo-pair added to every cell, so that a few pairs that
  /// all ended alike do not look certain.
  double variance = 0;
  Interval ci95;                    ///< normal interval on the mean, from that variance
};
PairedScore paired_score(std::span<const double> game_scores) noexcept;

/// Sequential probability ratio test (Wald) of H1: Elo(A - B) = elo1 against H0: Elo = elo0,
/// with the generalised (normal-approximation) log-likelihood ratio over the pairs, as chess
/// engine testing runs it. alpha: the chance of accepting H1 when H0 holds; beta: of accepting
/// H0 when H1 holds.
struct SprtParams {
  double elo0 = 0;
  double elo1 = 50;
  double alpha = 0.05;
  double beta = 0.05;
  /// Throws InvalidArgument naming the bad field (elo0 >= elo1, rates outside (0, 0.5)).
  void validate() const;
};
struct SprtResult {
  double llr = 0;    ///< log-likelihood ratio of H1 over H0 so far
  double lower = 0;  ///< ln(beta / (1 - alpha)): at or below, accept H0
  double upper = 0;  ///< ln((1 - beta) / alpha): at or above, accept H1
  /// "H1" (A is stronger by about elo1), "H0" (by about elo0 or less), or "continue".
  std::string verdict = "continue";
};
SprtResult sprt(const PairedScore& p, const SprtParams& params) noexcept;

}  // namespace staralgo::planner
