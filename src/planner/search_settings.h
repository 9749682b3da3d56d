// What the two search algorithms (mctscd, negamax) share in their settings: the action space
// and the squad-script portfolio. Their keys are declared here once, for both schemas.
#pragma once

#include "param_schema.h"
#include "staralgo/model/portfolio_game.h"

namespace staralgo::planner {

/// What the searches choose between. kScripts: one squad script per squad (hold, advance,
/// fall back, gather, raid, defend, engage, weakest; model/squad_scripts.h), playouts driven by scripts on
/// both sides. kOrders: the original abstraction, one order per group, with the learned prior.
enum class ActionSpace : std::uint8_t { kScripts, kOrders };

/// The keys `actions`, `scripts`, `keep`, `keep_opponent`, `stability`, `infer`, `raid_margin`,
/// `engage_margin` bound to an ActionSpace and a PortfolioParams inside S.
template <class S, class ActionsField, class PortfolioField>
void add_portfolio_keys(ParamSchema<S>& schema, ActionsField actions, PortfolioField portfolio) {
  schema.template choice<ActionSpace>("actions", "what the search chooses between: squad scripts or the original per-group orders",
                                      {{"scripts", ActionSpace::kScripts}, {"orders", ActionSpace::kOrders}}, actions);
  ParamInfo list;
  list.key = "scripts";
  list.type = ParamType::kList;
  list.help = "the scripts offered to each squad, '+'-separated (hold is always offered)";
  for (int sc = 1; sc < model::kScriptCount; ++sc) list.choices.emplace_back(model::to_string(static_cast<model::Script>(sc)));
  S defaults{};
  for (int sc = 1; sc < model::kScriptCount; ++sc)
    if (portfolio(defaults).scripts.enabled >> sc & 1) {
      if (!list.default_value.empty()) list.default_value += '+';
      list.default_value += list.choices[sc - 1];
    }
  schema.custom(std::move(list), [portfolio](S& s, const SpecSetting& v) {
    model::ScriptMask mask = 0;
    for (int m : v.members) mask = static_cast<model::ScriptMask>(mask | (1u << (m + 1)));
    portfolio(s).scripts.enabled = mask;
  });
  schema.number("keep", 0, 1, "playouts: probability that one of our squads keeps its script at a decision",
                [portfolio](S& s) -> auto& { return portfolio(s).keep; });
  schema.number("keep_opponent", 0, 1, "playouts: the same for the opponent's squads (1: it goes on as observed)",
                [portfolio](S& s) -> auto& { return portfolio(s).keep_opponent; });
  schema.number("stability", 0, 10, "a squad switches script only when the new one is better by this many standard errors",
                [portfolio](S& s) -> auto& { return portfolio(s).stability; });
  schema.number("stability_margin", 0, 2, "a squad switches script only when the new one is better by at least this much too",
                [portfolio](S& s) -> auto& { return portfolio(s).stability_margin; });
  schema.template choice<model::Script>("default", "the plan of a squad of ours no search has chosen yet: hold, or gather (join the largest army)",
                                        {{"hold", model::Script::kHold}, {"gather", model::Script::kGather}},
                                        [portfolio](S& s) -> auto& { return portfolio(s).default_script; });
  schema.flag("infer", "the opponent's scripts at the root are inferred from its observed orders",
              [portfolio](S& s) -> auto& { return portfolio(s).infer_opponent; });
  schema.flag("defends", "playouts: an opponent squad defends its bases when we attack them, else keeps its script",
              [portfolio](S& s) -> auto& { return portfolio(s).opponent_defends; });
  schema.flag("long_moves", "playouts: a squad walks on through regions without enemies in one order",
              [portfolio](S& s) -> auto& { return portfolio(s).long_moves; });
  schema.flag("steady", "playouts: an opponent squad that keeps holding out of contact holds to the end (no later decision; on)",
              [portfolio](S& s) -> auto& { return portfolio(s).steady_holds; });
  schema.flag("settle", "values are read after the fights under way are played to their end",
              [portfolio](S& s) -> auto& { return portfolio(s).settle_fights; });
  schema.template choice<model::ScriptParams::Merge>(
      "merge", "which scripts share one option: those whose actions now coincide, those with the same goal, or none",
      {{"actions", model::ScriptParams::Merge::kActions}, {"goals", model::ScriptParams::Merge::kGoals}, {"none", model::ScriptParams::Merge::kNone}},
      [portfolio](S& s) -> auto& { return portfolio(s).scripts.merge; });
  schema.number("raid_margin", 0.1, 100, "raid: our strength must exceed the defenders' by this factor",
                [portfolio](S& s) -> auto& { return portfolio(s).scripts.raid_margin; });
  schema.number("engage_margin", 0.1, 100, "engage: attack when our strength ratio is at least this",
                [portfolio](S& s) -> auto& { return portfolio(s).scripts.engage_margin; });
}

}  // namespace staralgo::planner
