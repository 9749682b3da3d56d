#include <fmt/format.h>

#include <cmath>

#include "staralgo/core/error.h"
#include "staralgo/search/mctscd.h"

namespace staralgo::search {

void MctscdParams::validate() const {
  auto bad = [](const char* field, auto value, const char* why) {
    throw InvalidArgument(fmt::format("MctscdParams.{} = {}: {}", field, value, why));
  };
  if (!(exploration_c >= 0) || !std::isfinite(exploration_c)) bad("exploration_c", exploration_c, "must be finite and >= 0");
  if (!std::isfinite(root_exploration_c) || root_exploration_c > 100)
    bad("root_exploration_c", root_exploration_c, "must be finite and <= 100 (negative: exploration_c)");
  if (!(exploration_growth >= 0 && exploration_growth <= 100))
    bad("exploration_growth", exploration_growth, "must be in [0, 100]");
  if (!(exploration_base >= 1) || !std::isfinite(exploration_base))
    bad("exploration_base", exploration_base, "must be finite and >= 1");
  if (!(epsilon >= 0 && epsilon <= 1)) bad("epsilon", epsilon, "must be in [0, 1]");
  if (!(pw_c > 0) || !std::isfinite(pw_c)) bad("pw_c", pw_c, "must be finite and > 0");
  if (!(pw_alpha > 0 && pw_alpha <= 1)) bad("pw_alpha", pw_alpha, "must be in (0, 1]");
  if (horizon_frames < 1) bad("horizon_frames", horizon_frames, "must be >= 1");
  if (max_depth < 0 || max_depth > 250) bad("max_depth", max_depth, "must be in 0..250");
  if (!(discount_per_10_frames > 0 && discount_per_10_frames <= 1))
    bad("discount_per_10_frames", discount_per_10_frames, "must be in (0, 1]");
  if (threads < 1 || threads > 16) bad("threads", threads, "must be in 1..16");
  if (virtual_loss < 0 || virtual_loss > 100) bad("virtual_loss", virtual_loss, "must be in 0..100");
  if (!(minimax_weight >= 0 && minimax_weight <= 1)) bad("minimax_weight", minimax_weight, "must be in [0, 1]");
  if (minimax_visits < 1 || minimax_visits > 1000000) bad("minimax_visits", minimax_visits, "must be in 1..1000000");
  if (quiet_extension_frames < 0 || quiet_extension_frames > 86400)
    bad("quiet_extension_frames", quiet_extension_frames, "must be in 0..86400");
  if (leaf_playout_frames < 0 || leaf_playout_frames > 86400)
    bad("leaf_playout_frames", leaf_playout_frames, "must be in 0..86400");
  if (quiet_max_frames < 0 || quiet_max_frames > 86400) bad("quiet_max_frames", quiet_max_frames, "must be in 0..86400");
  if (!(quiet_epsilon >= 0 && quiet_epsilon <= 1)) bad("quiet_epsilon", quiet_epsilon, "must be in [0, 1]");
  if (deepen_after > 100000000) bad("deepen_after", deepen_after, "must be in 0..100000000 (0: off)");
  if (deepen_max_frames < 1 || deepen_max_frames > 86400) bad("deepen_max_frames", deepen_max_frames, "must be in 1..86400");
  if (memory_cap_bytes < (std::size_t{1} << 20)) bad("memory_cap_bytes", memory_cap_bytes, "must be at least 1 MiB");
  if (reuse_max_age < 0) bad("reuse_max_age", reuse_max_age, "must be >= 0 (0: no bound)");
  if (blind_opponent && simultaneous_opponent)
    bad("simultaneous_opponent", simultaneous_opponent, "excludes blind_opponent (two models of the same decisions)");
}

}  // namespace staralgo::search
