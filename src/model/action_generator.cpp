#include "staralgo/model/action_generator.h"

#include "staralgo/core/scratch.h"

namespace staralgo::model {

std::uint64_t ChoiceSet::joint_count() const noexcept {
  std::uint64_t total = 1;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t k = choice[i].n;
    if (k != 0 && total > UINT64_MAX / k) return UINT64_MAX;
    total *= k;
  }
  return total;
}

std::uint64_t JointAction::hash() const noexcept {
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(n);
  for (int i = 0; i < n; ++i) h = (h ^ pick[i]) * 0x100000001b3ull + static_cast<std::uint64_t>(i);
  return h ^ (h >> 29);
}

void collect_choices(const ForwardModel& m, const GameState& s, Player p, ChoiceSet& out) noexcept {
  out.player = p;
  out.n = 0;
  out.n_followers = 0;
  const bool together = m.params().move_together;
  for (int i = 0; i < s.size(); ++i) {
    const Group& g = s.group(i);
    if (g.player != p || g.is_building() || g.end > s.frame()) continue;
    GroupChoice& c = out.choice[out.n];
    c.group = static_cast<std::int16_t>(i);
    c.n = static_cast<std::uint8_t>(m.legal_actions(s, i, c.actions));
    if (together) {
      // A leader in the same region with the same flight class and the same legal actions?
      int leader = -1;
      for (int k = 0; k < out.n && leader < 0; ++k) {
        const GroupChoice& l = out.choice[k];
        const Group& lg = s.group(l.group);
        if (lg.region != g.region || lg.is_flyer() != g.is_flyer() || l.n != c.n) continue;
        bool same = true;
        for (int a = 0; a < c.n && same; ++a) same = l.actions[a] == c.actions[a];
        if (same) leader = k;
      }
      if (leader >= 0) {
        out.follower[out.n_followers] = c.group;
        out.follows[out.n_followers++] = static_cast<std::uint8_t>(leader);
        continue;
      }
    }
    ++out.n;
  }
}

void decode_joint(const ChoiceSet& c, std::uint64_t index, JointAction& out) noexcept {
  out.n = c.n;
  for (int i = 0; i < c.n; ++i) {
    out.pick[i] = static_cast<std::uint8_t>(index % c.choice[i].n);
    index /= c.choice[i].n;
  }
}

void sample_uniform(const ChoiceSet& c, Rng& rng, JointAction& out) noexcept {
  out.n = c.n;
  for (int i = 0; i < c.n; ++i) out.pick[i] = static_cast<std::uint8_t>(rng.below(c.choice[i].n));
}

void apply_joint(const ForwardModel& m, GameState& s, const ChoiceSet& c, const JointAction& j) noexcept {
  Scratch<GroupAction, kMaxGroups> acts;
  int n = 0;
  for (int i = 0; i < c.n; ++i) acts[n++] = {c.choice[i].group, c.choice[i].actions[j.pick[i]]};
  for (int f = 0; f < c.n_followers; ++f) {
    const GroupChoice& leader = c.choice[c.follows[f]];
    acts[n++] = {c.follower[f], leader.actions[j.pick[c.follows[f]]]};
  }
  m.apply(s, c.player, {acts.data(), static_cast<std::size_t>(n)});
}

}  // namespace staralgo::model
