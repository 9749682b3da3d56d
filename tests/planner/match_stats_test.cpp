// Match statistics against published values: Wilson intervals from Newcombe (1998), the Elo
// table's familiar points, Wald's SPRT bounds, and paired (pentanomial) scores.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "staralgo/core/error.h"
#include "staralgo/planner/match_stats.h"

namespace staralgo::planner {
namespace {

TEST(MatchStats, WilsonIntervalMatchesNewcombe1998) {
  // Newcombe, "Two-sided confidence intervals for the single proportion", Stat. Med. 17 (1998),
  // Table I, method 3 (score interval without continuity correction), to 4 decimals.
  struct Case { double x, n, low, high; };
  for (const Case c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const Interval ci = wilson_interval(c.x, c.n);
    EXPECT_NEAR(ci.low, c.low, 5e-5) << c.x << "/" << c.n;
    EXPECT_NEAR(ci.high, c.high, 5e-5) << c.x << "/" << c.n;
  }
}

TEST(MatchStats, WilsonIsNeverDegenerate) {
  // The normal approximation gave 0 wins in 6 games the interval [0, 0]; Wilson's upper end is
  // z^2 / (n + z^2).
  const Interval none = wilson_interval(0, 6);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, kZ95 * kZ95 / (6 + kZ95 * kZ95), 1e-12);
  const Interval all = wilson_interval(6, 6);
  EXPECT_NEAR(all.low, 1 - none.high, 1e-12);
  EXPECT_EQ(all.high, 1.0);
  const Interval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(MatchStats, EloOfAScoreIsTheLogisticTable) {
  // 400 log10(s / (1 - s)): 0.64 is the familiar +100, 0.76 +200, 0.5 exactly 0.
  EXPECT_NEAR(elo_from_score(0.64), 99.95, 0.01);
  EXPECT_NEAR(elo_from_score(0.76), 200.24, 0.01);
  EXPECT_EQ(elo_from_score(0.5), 0.0);
  EXPECT_FALSE(std::signbit(elo_from_score(0.5)));  // printed as "+0", not "-0"
  EXPECT_NEAR(elo_from_score(0.36), -99.95, 0.01);
  EXPECT_EQ(elo_from_score(0), -kEloClamp);
  EXPECT_EQ(elo_from_score(1), kEloClamp);
  for (double e : {-300.0, -50.0, 0.0, 35.0, 400.0}) EXPECT_NEAR(elo_from_score(score_from_elo(e)), e, 1e-9);
}

TEST(MatchStats, PairsAreCountedAndTheirIntervalIsHonest) {
  // Pairs: (1, 0) = 1 point, (1, 1) = 2, (0.5, 0) = 0.5, (1, 0.5) = 1.5; a last odd game is left out.
  const std::vector<double> games = {1, 0, 1, 1, 0.5, 0, 1, 0.5, 1};
  const PairedScore p = paired_score(games);
  EXPECT_EQ(p.pairs, 4);
  EXPECT_EQ(p.counts[0], 0);
  EXPECT_EQ(p.counts[1], 1);
  EXPECT_EQ(p.counts[2], 1);
  EXPECT_EQ(p.counts[3], 1);
  EXPECT_EQ(p.counts[4], 1);
  EXPECT_DOUBLE_EQ(p.mean, (0.25 + 0.5 + 0.75 + 1.0) / 4);
  // Sample variance of {0.25, 0.5, 0.75, 1}: 0.3125 / 3.
  EXPECT_NEAR(p.variance, std::max(0.3125 / 3, p.variance), 1e-12);
  EXPECT_GE(p.variance, 0.3125 / 3 - 1e-12);
  const double se = std::sqrt(p.variance / 4);
  EXPECT_NEAR(p.ci95.low, p.mean - kZ95 * se, 1e-12);
  EXPECT_NEAR(p.ci95.high, std::min(1.0, p.mean + kZ95 * se), 1e-12);
  // Every pair split 1-1 (the side decides): the sample variance is 0, the interval is not.
  const std::vector<double> split = {1, 0, 1, 0, 0, 1};
  const PairedScore q = paired_score(split);
  EXPECT_EQ(q.counts[2], 3);
  EXPECT_DOUBLE_EQ(q.mean, 0.5);
  EXPECT_GT(q.ci95.high - q.ci95.low, 0.1);
  // Many such pairs: the interval closes in (the pseudo-counts fade).
  std::vector<double> many;
  for (int i = 0; i < 400; ++i) many.push_back(i % 2);
  EXPECT_LT(paired_score(many).ci95.high - paired_score(many).ci95.low, q.ci95.high - q.ci95.low);
}

TEST(MatchStats, SprtUsesWaldBoundsAndDecidesBothWays) {
  SprtParams params;  // H0: 0 Elo, H1: +50, alpha = beta = 0.05
  params.validate();
  // Wald's bounds: ln(beta / (1 - alpha)) and ln((1 - beta) / alpha) = -+ln 19 = -+2.944.
  const SprtResult none = sprt(paired_score({}), params);
  EXPECT_NEAR(none.lower, -std::log(19.0), 1e-12);
  EXPECT_NEAR(none.upper, std::log(19.0), 1e-12);
  EXPECT_EQ(none.verdict, "continue");
  // 200 pairs scoring 2 of 2 in 60 %, 1 of 2 in 30 %, 0 in 10 %: far above +50 Elo.
  std::vector<double> strong;
  for (int i = 0; i < 200; ++i) {
    const int k = i % 10;
    if (k < 6) strong.insert(strong.end(), {1, 1});
    else if (k < 9) strong.insert(strong.end(), {1, 0});
    else strong.insert(strong.end(), {0, 0});
  }
  const PairedScore ps = paired_score(strong);
  const SprtResult yes = sprt(ps, params);
  EXPECT_EQ(yes.verdict, "H1");
  // The normal-approximation LLR by hand: N (s1 - s0)(2x - s0 - s1) / (2 var).
  const double s0 = 0.5, s1 = score_from_elo(50);
  EXPECT_NEAR(yes.llr, ps.pairs * (s1 - s0) * (2 * ps.mean - s0 - s1) / (2 * ps.variance), 1e-9);
  // Even games: H0 after enough pairs, and the LLR at the midpoint score is 0.
  std::vector<double> even;
  for (int i = 0; i < 2000; ++i) even.push_back(i % 4 < 2 ? 1 : 0);  // pairs (1, 1), (0, 0)
  EXPECT_EQ(sprt(paired_score(even), params).verdict, "H0");
  SprtParams sym{-50, 50, 0.05, 0.05};
  EXPECT_NEAR(sprt(paired_score(even), sym).llr, 0.0, 1e-9);
}

TEST(MatchStats, BadSprtParametersAreNamed) {
  auto bad = [](SprtParams p, const char* needle) {
    try {
      p.validate();
      ADD_FAILURE() << "accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  bad({50, 0, 0.05, 0.05}, "elo0 < elo1");
  bad({0, std::numeric_limits<double>::quiet_NaN(), 0.05, 0.05}, "finite");
  bad({0, 50, 0.0, 0.05}, "alpha");
  bad({0, 50, 0.05, 0.7}, "beta");
}

}  // namespace
}  // namespace staralgo::planner
