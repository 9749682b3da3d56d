#include "opponent_watch.h"

#include <algorithm>

namespace staralgo::planner {

namespace {
void sort_unique(std::vector<RegionId>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
bool has(const std::vector<RegionId>& sorted, RegionId r) { return std::binary_search(sorted.begin(), sorted.end(), r); }
}  // namespace

OpponentHistory OpponentWatch::observe(const model::GameState& root) {
  const bool first = last_frame_ < 0 || root.frame() < last_frame_;
  if (first) {
    history_ = {};
    last_regions_.clear();
  }
  last_frame_ = root.frame();
  regions_.clear();
  buildings_.clear();
  bool moving = false;
  for (const model::Group& g : root.groups()) {
    if (g.player != Player::kMin || g.count == 0) continue;
    if (g.is_building()) {
      buildings_.push_back(g.region);
      continue;
    }
    if (g.order == model::Order::kMove || g.order == model::Order::kRetreat) moving = true;
    regions_.push_back(g.region);
  }
  sort_unique(regions_);
  sort_unique(buildings_);
  if (!first)
    for (RegionId r : regions_)
      if (!has(last_regions_, r) && !has(buildings_, r)) moving = true;
  history_.seen_moving = history_.seen_moving || moving;
  last_regions_.swap(regions_);
  return history_;
}

}  // namespace staralgo::planner
