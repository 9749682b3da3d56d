#include <fmt/format.h>

#include "staralgo/core/error.h"
#include "staralgo/search/negamax.h"

namespace staralgo::search {

void NegamaxParams::validate() const {
  auto bad = [](const char* field, auto value, const char* why) {
    throw InvalidArgument(fmt::format("NegamaxParams.{} = {}: {}", field, value, why));
  };
  if (max_depth < 1 || max_depth > 120) bad("max_depth", max_depth, "must be in 1..120");
  if (max_children < 1 || max_children > 32) bad("max_children", max_children, "must be in 1..32");
  if (tt_bits < 4 || tt_bits > 28) bad("tt_bits", tt_bits, "must be in 4..28");
  if (horizon_frames < 1) bad("horizon_frames", horizon_frames, "must be >= 1");
  if (playout_frames < 0) bad("playout_frames", playout_frames, "must be >= 0");
  if (!(discount_per_10_frames > 0 && discount_per_10_frames <= 1))
    bad("discount_per_10_frames", discount_per_10_frames, "must be in (0, 1]");
}

NegamaxParams NegamaxParams::classic(int depth) {
  NegamaxParams p;
  p.max_depth = depth;
  p.alpha_beta = false;
  p.iterative_deepening = false;
  p.use_tt = false;
  return p;
}

}  // namespace staralgo::search
