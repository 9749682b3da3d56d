// Combat-model fidelity against the 1,022 SparCraft fights shipped in data/combats.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "staralgo/core/error.h"
#include "staralgo/model/fidelity.h"
#include "test_data.h"

namespace staralgo::model {
namespace {

std::string read(const std::string& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Fidelity, BroodWarRulesBeatTheNaiveRule) {
  const auto reports = evaluate_fidelity(UnitCatalog::standard(), read(test::data_path("combats/sparcraft_dev.jsonl")),
                                         standard_fidelity_predictors());
  ASSERT_EQ(reports.size(), 7u);
  const auto& naive = reports[0];
  const auto& decreased = reports[3];
  const auto& smooth = reports[5];  // the same model without the first volley
  ASSERT_EQ(decreased.predictor, "decreased");
  for (const auto& r : reports) {
    std::printf("%-66s %5.1f%%  boundary %5.1f%%\n", r.predictor.c_str(), 100 * r.all.rate(),
                100 * r.by_category.at("boundary").rate());
  }
  EXPECT_EQ(naive.all.fights, 888);
  EXPECT_EQ(naive.skipped, 134);
  EXPECT_GT(decreased.all.rate(), 0.86);
  EXPECT_GT(decreased.all.rate(), naive.all.rate() + 0.08);
  EXPECT_GT(decreased.by_category.at("boundary").rate(), naive.by_category.at("boundary").rate());
  // The first volley is worth something on the close fights (measured 61.0 -> 67.6 %).
  EXPECT_GT(decreased.by_category.at("boundary").rate(), smooth.by_category.at("boundary").rate() + 0.03);
  EXPECT_GE(decreased.all.rate(), smooth.all.rate());
  // The disagreements listed are exactly the fights not agreed with.
  for (const auto& r : reports) {
    EXPECT_EQ(static_cast<int>(r.disagreements.size()), r.all.fights - r.all.agree) << r.predictor;
    for (const auto& d : r.disagreements) EXPECT_NE(d.winner, d.predicted) << d.id;
  }
}

// Two fights with known answers: 10 Marines beat 1 Marine (every model agrees); 1 Zealot
// "beats" 12 Zerglings by the file's word, which no model predicts — so it is the one
// disagreement listed, with its id, armies and both winners.
TEST(Fidelity, DisagreementsListEveryFightAModelGetsWrong) {
  const std::string jsonl =
      "{\"id\":\"easy\",\"category\":\"same_type\",\"winner\":\"a\",\"a\":[{\"type\":\"Terran_Marine\",\"count\":10}],"
      "\"b\":[{\"type\":\"Terran_Marine\",\"count\":1}]}\n"
      "{\"category\":\"boundary\",\"winner\":\"a\",\"a\":[{\"type\":\"Protoss_Zealot\",\"count\":1}],"
      "\"b\":[{\"type\":\"Zerg_Zergling\",\"count\":12}]}\n";
  const auto reports = evaluate_fidelity(UnitCatalog::standard(), jsonl, standard_fidelity_predictors(), "two.jsonl");
  for (const auto& r : reports) {
    EXPECT_EQ(r.all.fights, 2) << r.predictor;
    ASSERT_EQ(r.disagreements.size(), 1u) << r.predictor;
    const auto& d = r.disagreements.front();
    EXPECT_EQ(d.id, "line 2");  // no id: the line names it
    EXPECT_EQ(d.category, "boundary");
    EXPECT_EQ(d.a, "1 Protoss_Zealot");
    EXPECT_EQ(d.b, "12 Zerg_Zergling");
    EXPECT_EQ(d.winner, "a");
    EXPECT_EQ(d.predicted, "b");
  }
}

TEST(Fidelity, MalformedLinesNameTheLine) {
  try {
    evaluate_fidelity(UnitCatalog::standard(), "\n{\"winner\":\"a\",\"a\":[],\"b\":[]}\nnot json\n", standard_fidelity_predictors(), "f.jsonl");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("f.jsonl:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(evaluate_fidelity(UnitCatalog::standard(), "{\"winner\":\"a\",\"a\":[{\"type\":\"Nope\",\"count\":1}],\"b\":[]}",
                                 standard_fidelity_predictors()),
               ParseError);
}

}  // namespace
}  // namespace staralgo::model
