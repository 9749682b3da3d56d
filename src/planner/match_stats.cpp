#include "staralgo/planner/match_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "staralgo/core/error.h"

namespace staralgo::planner {

Interval wilson_interval(double points, double n, double z) noexcept {
  if (!(n > 0)) return {0, 1};
  const double p = std::clamp(points / n, 0.0, 1.0);
  const double z2 = z * z;
  const double d = 1 + z2 / n;
  const double centre = (p + z2 / (2 * n)) / d;
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / d;
  // At p = 0 (or 1) the end is exactly 0 (1); rounding would leave 1e-17.
  return {p == 0 ? 0.0 : std::max(0.0, centre - half), p == 1 ? 1.0 : std::min(1.0, centre + half)};
}

double elo_from_score(double score) noexcept {
  if (!(score > 0)) return -kEloClamp;
  if (!(score < 1)) return kEloClamp;
  return std::clamp(400.0 * std::log10(score / (1.0 - score)), -kEloClamp, kEloClamp);
}

double score_from_elo(double elo) noexcept { return 1.0 / (1.0 + std::pow(10.0, -elo / 400.0)); }

PairedScore paired_score(std::span<const double> game_scores) noexcept {
  PairedScore r;
  for (std::size_t i = 0; i + 1 < game_scores.size(); i += 2) {
    const double points = game_scores[i] + game_scores[i + 1];  // 0, 0.5, ..., 2
    const int cell = std::clamp(static_cast<int>(std::lround(points * 2)), 0, 4);
    ++r.counts[cell];
    ++r.pairs;
  }
  if (r.pairs == 0) {
    r.ci95 = {0, 1};
    return r;
  }
  double sum = 0;
  for (int c = 0; c < 5; ++c) sum += r.counts[c] * (c / 4.0);
  r.mean = sum / r.pairs;
  double ss = 0;
  for (int c = 0; c < 5; ++c) ss += r.counts[c] * (c / 4.0 - r.mean) * (c / 4.0 - r.mean);
  const double sample = r.pairs > 1 ? ss / (r.pairs - 1) : 0;
  double w = 0, m = 0;
  for (int c = 0; c < 5; ++c) w += r.counts[c] + 0.5, m += (r.counts[c] + 0.5) * (c / 4.0);
  m /= w;
  double prior = 0;
  for (int c = 0; c < 5; ++c) prior += (r.counts[c] + 0.5) * (c / 4.0 - m) * (c / 4.0 - m);
  prior /= w;
  r.variance = std::max(sample, prior);
  const double se = std::sqrt(r.variance / r.pairs);
  r.ci95 = {std::max(0.0, r.mean - kZ95 * se), std::min(1.0, r.mean + kZ95 * se)};
  return r;
}

void SprtParams::validate() const {
  if (!std::isfinite(elo0) || !std::isfinite(elo1) || !(elo0 < elo1) || std::abs(elo0) > kEloClamp || std::abs(elo1) > kEloClamp)
    throw InvalidArgument(fmt::format("SPRT: elo0 = {} and elo1 = {} must be finite, within +-{}, with elo0 < elo1", elo0, elo1, kEloClamp));
  if (!(alpha > 0 && alpha < 0.5)) throw InvalidArgument(fmt::format("SPRT: alpha = {} must be in (0, 0.5)", alpha));
  if (!(beta > 0 && beta < 0.5)) throw InvalidArgument(fmt::format("SPRT: beta = {} must be in (0, 0.5)", beta));
}

SprtResult sprt(const PairedScore& p, const SprtParams& params) noexcept {
  SprtResult r;
  r.lower = std::log(params.beta / (1 - params.alpha));
  r.upper = std::log((1 - params.beta) / params.alpha);
  if (p.pairs == 0) return r;
  // Generalised SPRT with a normal approximation of the pair score's distribution:
  // LLR = N (s1 - s0) (2 x - s0 - s1) / (2 var), x the mean pair score, var its variance.
  const double s0 = score_from_elo(params.elo0), s1 = score_from_elo(params.elo1);
  if (!(p.variance > 0)) return r;
  r.llr = p.pairs * (s1 - s0) * (2 * p.mean - s0 - s1) / (2 * p.variance);
  r.verdict = r.llr >= r.upper ? "H1" : r.llr <= r.lower ? "H0" : "continue";
  return r;
}

}  // namespace staralgo::planner
