#include "strategy.h"

namespace staralgo::planner {

void Decision::set_joint(const model::ChoiceSet& moves, const model::JointAction& move) noexcept {
  n_actions = 0;
  for (int i = 0; i < moves.n; ++i) scripts[n_actions] = 0, actions[n_actions++] = {moves.choice[i].group, model::picked(moves, move, i)};
  for (int f = 0; f < moves.n_followers; ++f)
    scripts[n_actions] = 0, actions[n_actions++] = {moves.follower[f], model::picked(moves, move, moves.follows[f])};
}

}  // namespace staralgo::planner
