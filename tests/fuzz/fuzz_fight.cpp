// Army strings ("12 Terran_Marine, 4 Medic") for both sides, "a | b", fought to the end with
// each combat model.
#include "fuzz_input.h"
#include "staralgo/model/fight.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace staralgo;
  fuzz::expect_clean([&] {
    const auto [a_text, b_text] = fuzz::split(fuzz::text_of(data, size), "|");
    const model::UnitCatalog& cat = model::UnitCatalog::standard();
    const model::Army a = model::parse_army(cat, a_text), b = model::parse_army(cat, b_text);
    for (auto kind : {model::CombatModelKind::kDecreased, model::CombatModelKind::kSustained, model::CombatModelKind::kLanchester}) {
      model::FightOptions o;
      o.model = kind;
      const model::FightOutcome r = model::simulate_fight(cat, a, b, o);
      if (!(r.frames >= 0) || r.frames != r.frames) __builtin_trap();
    }
  });
  return 0;
}
