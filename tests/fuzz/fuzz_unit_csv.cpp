// The unit and weapon tables as CSV text: the input is "<units csv>\n====\n<weapons csv>"; an
// accepted catalog must answer lookups and damage questions for every type it holds.
#include "fuzz_input.h"
#include "staralgo/model/damage_table.h"
#include "staralgo/model/unit_catalog.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace staralgo;
  fuzz::expect_clean([&] {
    const auto [units, weapons] = fuzz::split(fuzz::text_of(data, size), "\n====\n");
    const model::UnitCatalog cat = model::UnitCatalog::from_csv(units, weapons, "<fuzz>");
    const model::DamageTable table(cat, {});
    for (UnitTypeId a : cat.ids()) {
      (void)cat.by_name(cat.type(a).name);
      for (UnitTypeId b : cat.ids()) (void)table.dpf(Player::kMax, a, b);
    }
  });
  return 0;
}
