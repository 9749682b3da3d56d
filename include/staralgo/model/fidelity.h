// Fidelity check of the combat models against fights played out unit by unit by a finer
// simulator (data/combats/sparcraft_dev.jsonl, SparCraft). Reports winner agreement per
// category, leaving out fights with the caveats `goliath_air_weapon`, `scout_air_weapon`,
// `one_sided`, and draws.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "staralgo/model/fight.h"

namespace staralgo::model {

struct FidelityScore {
  int fights = 0;
  int agree = 0;
  double rate() const noexcept { return fights ? static_cast<double>(agree) / fights : 0.0; }
};

/// One scored fight the predictor got wrong, for reading the errors one by one.
struct FidelityDisagreement {
  std::string id;         ///< the fight's "id" (its line number when it has none)
  std::string category;
  std::string a, b;       ///< the armies, as `staralgo combat --a/--b` takes them
  std::string winner;     ///< the finer simulator's: "a" or "b"
  std::string predicted;  ///< "a", "b" or "draw"
};

struct FidelityReport {
  std::string predictor;                        ///< e.g. "decreased"
  FidelityScore all;
  std::map<std::string, FidelityScore> by_category;
  int skipped = 0;                              ///< left out (caveats, draws)
  std::vector<FidelityDisagreement> disagreements;  ///< in file order
};

/// A predictor: the combat model with options, or the naive "hit points x damage per frame" rule
/// (`naive = true`): a wins when sum(hp) x sum(dpf) of a exceeds b's.
struct FidelityPredictor {
  std::string name;
  FightOptions options;
  bool naive = false;
};

/// Scores each predictor on the JSON-lines text. Throws ParseError naming the line on bad input.
std::vector<FidelityReport> evaluate_fidelity(const UnitCatalog& catalog, const std::string& jsonl,
                                              const std::vector<FidelityPredictor>& predictors,
                                              const std::string& source = "<jsonl>");

/// The predictors reported in docs/combat-fidelity.md: naive, the original's rules (no armour,
/// learned target order, no range), and the three models with Brood War rules.
std::vector<FidelityPredictor> standard_fidelity_predictors();

}  // namespace staralgo::model
