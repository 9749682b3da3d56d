// The one place MCTSCD and Negamax are instantiated for the RTS games (the strategies, tests and
// benches link these instances through the planner library).
#include "search/mctscd_impl.h"
#include "search/naive_mc_impl.h"
#include "search/negamax_impl.h"
#include "staralgo/model/portfolio_game.h"
#include "staralgo/model/rts_game.h"

namespace staralgo::search {
static_assert(DurativeGame<model::RtsGame>);
static_assert(DurativeGame<model::PortfolioGame>);
template class Mctscd<model::RtsGame>;
template class Negamax<model::RtsGame>;
template class Mctscd<model::PortfolioGame>;
template class Negamax<model::PortfolioGame>;
template class NaiveMc<model::PortfolioGame>;
}  // namespace staralgo::search
