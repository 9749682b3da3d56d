// The two search strategies, and the one place MCTSCD and Negamax are instantiated for the RTS
// game (tests and benches link these instances through the planner library).
#include "search/mctscd_impl.h"
#include "search/negamax_impl.h"
#include "strategy.h"

namespace staralgo::search {
static_assert(DurativeGame<model::RtsGame>);
template class Mctscd<model::RtsGame>;
template class Negamax<model::RtsGame>;
}  // namespace staralgo::search

namespace staralgo::planner {

namespace {

// Both engines' results carry the same fields; the decision takes them over.
template <class Result>
void take(Result&& r, Decision& out) noexcept {
  out.moves = r.root_moves;
  out.move = r.move;
  out.has_move = r.has_move;
  out.value = r.value;
  out.stats = std::move(r.stats);
}

class MctscdStrategy final : public Strategy {
 public:
  MctscdStrategy(const model::RtsGame& game, search::MctscdParams p) : engine_(game, p) {}
  void decide(const model::GameState& root, const SearchBudget& budget, Executor& executor, Decision& out) noexcept override {
    take(engine_.search(root, budget, executor), out);
  }
  bool anytime() const noexcept override { return true; }
  bool restarts() const noexcept override { return false; }  // the tree is reused

 private:
  search::Mctscd<model::RtsGame> engine_;
};

class NegamaxStrategy final : public Strategy {
 public:
  NegamaxStrategy(const model::RtsGame& game, search::NegamaxParams p) : engine_(game, p), anytime_(p.iterative_deepening) {}
  void decide(const model::GameState& root, const SearchBudget& budget, Executor&, Decision& out) noexcept override {
    take(engine_.search(root, budget), out);
  }
  bool anytime() const noexcept override { return anytime_; }

 private:
  search::Negamax<model::RtsGame> engine_;
  bool anytime_;
};

}  // namespace

std::unique_ptr<Strategy> make_mctscd(const StrategyContext& c) {
  search::MctscdParams p = c.config.mctscd;
  p.threads = c.config.threads;
  p.seed = c.config.seed;
  return std::make_unique<MctscdStrategy>(c.game, p);
}

std::unique_ptr<Strategy> make_negamax(const StrategyContext& c) {
  search::NegamaxParams p = c.config.negamax;
  p.seed = c.config.seed;
  return std::make_unique<NegamaxStrategy>(c.game, p);
}

std::unique_ptr<Strategy> make_negamax_classic(const StrategyContext& c) {
  search::NegamaxParams p = search::NegamaxParams::classic(c.config.classic_depth);
  p.max_children = c.config.negamax.max_children;
  p.horizon_frames = c.config.negamax.horizon_frames;
  p.seed = c.config.seed;
  return std::make_unique<NegamaxStrategy>(c.game, p);
}

}  // namespace staralgo::planner
