#include <fmt/format.h>

#include "staralgo/core/error.h"
#include "staralgo/search/naive_mc.h"

namespace staralgo::search {

void NaiveMcParams::validate() const {
  auto bad = [](const char* field, auto value, const char* why) {
    throw InvalidArgument(fmt::format("NaiveMcParams.{} = {}: {}", field, value, why));
  };
  if (!(explore >= 0 && explore <= 1)) bad("explore", explore, "must be in [0, 1]");
  if (!(epsilon_local >= 0 && epsilon_local <= 1)) bad("epsilon_local", epsilon_local, "must be in [0, 1]");
  if (horizon_frames < 1) bad("horizon_frames", horizon_frames, "must be >= 1");
  if (!(discount_per_10_frames > 0 && discount_per_10_frames <= 1))
    bad("discount_per_10_frames", discount_per_10_frames, "must be in (0, 1]");
  if (max_joint < 1 || max_joint > (1 << 20)) bad("max_joint", max_joint, "must be in 1..1048576");
}

}  // namespace staralgo::search
