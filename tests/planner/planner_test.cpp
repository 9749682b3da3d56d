// The Planner API contract: one legal order per squad for every algorithm, determinism under
// caps, the squad -> group rule, async begin/poll/update/collect, and every bad snapshot's error.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cctype>

#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

#include "model/test_graphs.h"
#include "staralgo/core/error.h"
#include "planner/planner_test_util.h"
#include "planner/squad_decisions.h"
#include "staralgo/planner/planner.h"

namespace staralgo::planner {
namespace {

using test_util::make_config;
using test_util::squad;
using test_util::unit;

using test_util::skirmish;  // Terran top-left, Protoss bottom-right, a skirmish in between

bool legal_target(const model::RegionGraph& g, const SquadOrder& o, bool flyer) {
  if (o.order != model::Order::kMove && o.order != model::Order::kRetreat) return o.target_region == o.region;
  if (o.order == model::Order::kRetreat) return o.target_region < g.size();
  for (RegionId n : flyer ? g.air_neighbours(o.region) : g.neighbours(o.region))
    if (n == o.target_region) return true;
  return false;
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, ReturnsOneLegalOrderPerSquad) {
  PlannerConfig cfg;
  cfg.algorithm = GetParam();
  Planner p(test::grid_graph(), cfg);
  const Snapshot s = skirmish();
  const Plan plan = p.plan(s, SearchBudget::capped(300));
  EXPECT_EQ(plan.algorithm, GetParam().substr(0, GetParam().find(':')));  // the name, without the spec's keys
  ASSERT_EQ(plan.orders.size(), s.squads.size());
  for (std::size_t i = 0; i < s.squads.size(); ++i) {
    const SquadOrder& o = plan.orders[i];
    EXPECT_EQ(o.squad, s.squads[i].id);
    EXPECT_EQ(o.region, s.squads[i].units[0].region);
    EXPECT_TRUE(legal_target(p.graph(), o, i == 2)) << "squad " << o.squad << " " << model::to_string(o.order) << " "
                                                   << o.region << " -> " << o.target_region;
    EXPECT_GE(o.expected_arrival, s.frame);
    EXPECT_EQ(o.target_position, p.graph().region(o.target_region).center);
  }
  // Squad 3 (vultures) shares region 5 with zealots: in contact, it may only attack or retreat.
  EXPECT_TRUE(plan.orders[1].order == model::Order::kAttack || plan.orders[1].order == model::Order::kRetreat);
  EXPECT_TRUE(std::isfinite(plan.value));
  EXPECT_GE(plan.value, -1.0);
  EXPECT_LE(plan.value, 1.0);
  EXPECT_EQ(plan.groups, 8);
}

INSTANTIATE_TEST_SUITE_P(Planner, EveryAlgorithm, ::testing::ValuesIn(Planner::algorithms()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(Planner, RegistryHasTheNamedAlgorithms) {
  const auto names = Planner::algorithms();
  const std::set<std::string> have(names.begin(), names.end());
  for (const char* n : {"mctscd", "negamax", "negamax-classic", "random", "hold", "attack-nearest", "simulate-retreat"})
    EXPECT_TRUE(have.count(n)) << n;
  EXPECT_FALSE(Planner::describe("mctscd").empty());
  EXPECT_THROW(Planner::describe("nope"), InvalidArgument);
}

TEST(Planner, CappedSearchesAreDeterministic) {
  for (const char* algo : {"mctscd", "negamax", "random"}) {
    PlannerConfig cfg;
    cfg.algorithm = algo;
    cfg.seed = 42;
    Planner a(test::grid_graph(), cfg), b(test::grid_graph(), cfg);
    const Plan pa = a.plan(skirmish(), SearchBudget::capped(500));
    const Plan pb = b.plan(skirmish(), SearchBudget::capped(500));
    ASSERT_EQ(pa.orders.size(), pb.orders.size());
    for (std::size_t i = 0; i < pa.orders.size(); ++i) {
      EXPECT_EQ(pa.orders[i].order, pb.orders[i].order) << algo;
      EXPECT_EQ(pa.orders[i].target_region, pb.orders[i].target_region) << algo;
    }
    EXPECT_EQ(pa.stats.iterations, pb.stats.iterations) << algo;
    EXPECT_EQ(pa.stats.nodes, pb.stats.nodes) << algo;
    EXPECT_DOUBLE_EQ(pa.value, pb.value) << algo;
  }
}

TEST(Planner, TheFightMemoChangesNoPlan) {
  // memo=0 simulates every fight again; the plans, values and trees must be the same. Each
  // planner plans twice, so the second search of the memo's planner meets fights it remembers.
  for (const char* algo : {"mctscd", "mctscd:actions=orders", "negamax", "simulate-retreat"}) {
    PlannerConfig with, without;
    with.algorithm = algo;
    without.algorithm = std::string(algo) + (std::string(algo).find(':') == std::string::npos ? ":" : ",") + "memo=0";
    with.seed = without.seed = 7;
    Planner a(test::grid_graph(), with), b(test::grid_graph(), without);
    for (int call = 0; call < 2; ++call) {
      const Plan pa = a.plan(skirmish(), SearchBudget::capped(300));
      const Plan pb = b.plan(skirmish(), SearchBudget::capped(300));
      ASSERT_EQ(pa.orders.size(), pb.orders.size()) << algo;
      for (std::size_t i = 0; i < pa.orders.size(); ++i) {
        EXPECT_EQ(pa.orders[i].order, pb.orders[i].order) << algo;
        EXPECT_EQ(pa.orders[i].target_region, pb.orders[i].target_region) << algo;
      }
      EXPECT_EQ(pa.stats.nodes, pb.stats.nodes) << algo;
      EXPECT_DOUBLE_EQ(pa.value, pb.value) << algo;
    }
  }
}

TEST(Planner, PrepareChangesNoPlan) {
  // prepare() builds the model and warms the search, then forgets that search: capped plans
  // after it are the plans of a planner that never prepared, call after call.
  for (const char* algo : {"mctscd", "mctscd:actions=orders", "negamax", "attack-nearest"}) {
    PlannerConfig cfg;
    cfg.algorithm = algo;
    cfg.seed = 7;
    Planner plain(test::grid_graph(), cfg), prepared(test::grid_graph(), cfg);
    Snapshot s = skirmish();
    s.own_upgrades.set(model::Upgrade::kTerranInfantryWeapons, 1);  // a model other than the game start's
    prepared.prepare(s);
    for (int call = 0; call < 2; ++call) {
      s.frame = 1000 + 48 * call;
      const Plan pa = plain.plan(s, SearchBudget::capped(300));
      const Plan pb = prepared.plan(s, SearchBudget::capped(300));
      ASSERT_EQ(pa.orders.size(), pb.orders.size()) << algo;
      for (std::size_t i = 0; i < pa.orders.size(); ++i) {
        EXPECT_EQ(pa.orders[i].order, pb.orders[i].order) << algo;
        EXPECT_EQ(pa.orders[i].target_region, pb.orders[i].target_region) << algo;
        EXPECT_EQ(pa.orders[i].script, pb.orders[i].script) << algo;
      }
      EXPECT_EQ(pa.stats.iterations, pb.stats.iterations) << algo;
      EXPECT_EQ(pa.stats.nodes, pb.stats.nodes) << algo;
      EXPECT_EQ(pa.stats.reused_nodes, pb.stats.reused_nodes) << algo;
      EXPECT_DOUBLE_EQ(pa.value, pb.value) << algo;
    }
  }
  // Bad input is refused as plan() refuses it; a running background search refuses the call.
  Planner p(test::grid_graph());
  Snapshot bad = skirmish();
  bad.squads[0].units[0].type = "Terran_Marin";
  EXPECT_THROW(p.prepare(bad), InvalidArgument);
  p.begin(skirmish());
  EXPECT_THROW(p.prepare(skirmish()), InvalidArgument);
  (void)p.collect();
  p.prepare(skirmish());
}

TEST(Planner, DeadlineIsHonouredLoosely) {
  for (const char* algo : {"mctscd", "negamax"}) {
    PlannerConfig cfg;
    cfg.algorithm = algo;
    Planner p(test::grid_graph(), cfg);
    const auto t0 = std::chrono::steady_clock::now();
    const Plan plan = p.plan(skirmish(), SearchBudget::millis(5));
    const auto ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(plan.orders.size(), 3u);
    EXPECT_LT(ms, 5 + 500) << algo;  // generous: the machine is shared (and sanitizers are slow)
    for (const auto& o : plan.orders) EXPECT_TRUE(legal_target(p.graph(), o, o.squad == 9)) << algo;
  }
}

TEST(Planner, TwoThreadsGiveALegalPlanInBothModes) {
  for (const char* spec : {"mctscd:parallel=root", "mctscd:parallel=tree"}) {
    PlannerConfig cfg;
    cfg.threads = 2;
    cfg.algorithm = spec;
    Planner p(test::grid_graph(), cfg);
    const Plan plan = p.plan(skirmish(), SearchBudget::capped(400));
    ASSERT_EQ(plan.orders.size(), 3u);
    EXPECT_EQ(plan.stats.workers, 2);
    for (const auto& o : plan.orders) EXPECT_TRUE(legal_target(p.graph(), o, o.squad == 9));
  }
}

TEST(Planner, SquadFollowsItsLargestGroupAndSharedGroupsShareOrders) {
  Snapshot s = skirmish();
  s.squads.clear();
  s.squads.push_back(squad(1, {unit("Terran_Marine", 3, 2), unit("Terran_Marine", 5, 4)}));  // follows region 4
  s.squads.push_back(squad(2, {unit("Terran_Marine", 2, 4)}));                               // shares region 4's group
  Planner p(test::grid_graph());
  const Plan plan = p.plan(s, SearchBudget::capped(200));
  ASSERT_EQ(plan.orders.size(), 2u);
  EXPECT_EQ(plan.orders[0].region, 4);
  EXPECT_EQ(plan.orders[1].region, 4);
  EXPECT_EQ(plan.orders[0].order, plan.orders[1].order);
  EXPECT_EQ(plan.orders[0].target_region, plan.orders[1].target_region);
}

TEST(Planner, EmptyArmiesGiveDocumentedPlans) {
  Planner p(test::grid_graph());
  Snapshot none = skirmish();
  none.squads.clear();
  EXPECT_TRUE(p.plan(none, SearchBudget::capped(10)).orders.empty());

  Snapshot no_enemy = skirmish();
  no_enemy.enemies.clear();
  const Plan hold = p.plan(no_enemy, SearchBudget::capped(10));
  ASSERT_EQ(hold.orders.size(), 3u);
  for (const auto& o : hold.orders) {
    EXPECT_EQ(o.order, model::Order::kIdle);
    EXPECT_EQ(o.target_region, o.region);
  }

  Snapshot empty_squad = skirmish();
  empty_squad.squads.push_back(squad(11, {}));
  const Plan e = p.plan(empty_squad, SearchBudget::capped(50));
  ASSERT_EQ(e.orders.size(), 4u);
  EXPECT_EQ(e.orders[3].squad, 11);
  EXPECT_EQ(e.orders[3].region, kNoRegion);
  EXPECT_EQ(e.orders[3].order, model::Order::kIdle);
}

TEST(Planner, PositionsMapToRegionsAndNonPlannableUnitsAreCounted) {
  Snapshot s = skirmish();
  UnitObservation u;
  u.type_id = 0;  // Terran_Marine by id
  u.position = Position{2512.0f, 520.0f};  // region 2's centre is (2512, 512)
  s.squads.push_back(squad(20, {u}));
  UnitObservation mine;
  mine.type = "Terran_Vulture_Spider_Mine";
  mine.region = 3;
  mine.count = 3;
  s.enemies.push_back(mine);
  Planner p(test::grid_graph(), make_config([](PlannerConfig& c) { c.algorithm = "hold"; }));
  const Plan plan = p.plan(s, SearchBudget::capped(10));
  EXPECT_EQ(plan.orders.back().region, 2);
  EXPECT_EQ(plan.ignored_units, 3);
  // A custom locator overrides the nearest-centre rule.
  p.set_region_locator([](Position) { return RegionId{6}; });
  EXPECT_EQ(p.plan(s, SearchBudget::capped(10)).orders.back().region, 6);
}

// Expects `f` to throw E whose message contains `needle`.
template <class E, class F>
void expect_error(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning '" << needle << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

TEST(Planner, BadSnapshotsAreNamedErrors) {
  Planner p(test::grid_graph());
  auto bad = [&](auto mutate, const std::string& needle) {
    Snapshot s = skirmish();
    mutate(s);
    expect_error<InvalidArgument>([&] { p.plan(s, SearchBudget::capped(10)); }, needle);
  };
  bad([](Snapshot& s) { s.squads[0].units[0].type = "Terran_Marin"; }, "nearest: Terran_Marine");
  bad([](Snapshot& s) { s.squads[0].units[0].type.clear(), s.squads[0].units[0].type_id = 250; }, "unknown unit type id 250");
  bad([](Snapshot& s) { s.squads[0].units[0].type.clear(); }, "no unit type");
  bad([](Snapshot& s) { s.squads[1].units[0].region = kNoRegion; }, "squad 3 unit 0: no region and no position");
  bad([](Snapshot& s) { s.squads[1].units[0].region = 99; }, "region 99 is out of range");
  bad([](Snapshot& s) { s.squads[0].units[0].hit_points = std::numeric_limits<float>::quiet_NaN(); }, "hit points nan");
  bad([](Snapshot& s) { s.squads[0].units[0].hit_points = -5.0f; }, "hit points -5");
  bad([](Snapshot& s) { s.squads[0].units[0].hit_points = 41.0f; }, "outside (0, 40]");
  bad([](Snapshot& s) { s.enemies[0].shields = -1.0f; }, "enemies[0]: shields -1");
  bad([](Snapshot& s) { s.squads[2].id = 7; }, "same id 7");
  bad([](Snapshot& s) { s.squads[0].units[0].count = 0; }, "count 0");
  bad([](Snapshot& s) { s.enemies[1].last_seen = 5000; }, "last_seen 5000");
  bad([](Snapshot& s) { s.frame = -3; }, "frame -3");
  bad([](Snapshot& s) { s.own_buildings[0].type = "Terran_Marine"; }, "is not a building");
  bad([](Snapshot& s) {
    s.squads[0].units[0].region = kNoRegion;
    s.squads[0].units[0].position = Position{std::nanf(""), 3.0f};
  }, "is not finite");
  bad([](Snapshot& s) {
    s.squads[0].units[0].region = kNoRegion;
    s.squads[0].units[0].position = Position{-50.0f, 3.0f};
  }, "outside the map");
  // More (type, region) groups than the model holds.
  Snapshot big = skirmish();
  for (int r = 0; r < 16; ++r)
    for (const char* t : {"Terran_Marine", "Terran_Firebat", "Terran_Ghost", "Terran_Goliath", "Terran_Vulture", "Terran_Wraith",
                          "Terran_Medic", "Terran_Valkyrie", "Terran_Battlecruiser"})
      big.squads.push_back(squad(100 + r * 10 + static_cast<int>(big.squads.size()), {unit(t, 1, static_cast<RegionId>(r))}));
  expect_error<CapacityError>([&] { p.plan(big, SearchBudget::capped(10)); }, "at most 128");
}

TEST(Planner, BadConfigurationsNameTheField) {
  expect_error<InvalidArgument>([] { Planner(test::grid_graph(), make_config([](PlannerConfig& c) { c.algorithm = "alphazero"; })); }, "alphazero");
  expect_error<InvalidArgument>([] { Planner(test::grid_graph(), make_config([](PlannerConfig& c) { c.threads = 0; })); }, "PlannerConfig.threads");
  expect_error<InvalidArgument>([] { Planner(test::grid_graph(), make_config([](PlannerConfig& c) { c.algorithm = "mctscd:c=-1"; })); },
                                "key 'c'");
  expect_error<InvalidArgument>([] { Planner(model::RegionGraph{}); }, "no regions");
}

// The spec parser checks every key against the algorithm's schema.
TEST(AlgorithmSpec, UnknownKeysAndBadValuesAreRejectedWithTheKeysName) {
  // A key another algorithm has is still unknown here, and the error lists the valid keys.
  expect_error<InvalidArgument>([] { parse_algorithm_spec("negamax:policy=ucb1"); }, "negamax has no key 'policy'");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("negamax:policy=ucb1"); }, "depth, children");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("hold:depth=3"); }, "its keys: none");
  // Out of range, wrong type, not a choice, not finite.
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:eps=1.5"); }, "key 'eps' = '1.5': out of range");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("negamax:depth=2.5"); }, "key 'depth' = '2.5': not an integer");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("negamax:tt_bits=28"); }, "key 'tt_bits' = '28': out of range");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:threads=1e12"); }, "key 'threads'");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:c=nan"); }, "key 'c'");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:policy=greedy"); }, "one of ucb1, egreedy, informed");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:scripts=hold+dance"); }, "'dance' is not a member");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:retreat=maybe"); }, "not a boolean");
  // Malformed items and unknown algorithms.
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:c"); }, "'c' is not key=value");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("mctscd:c=1,"); }, "ends with ','");
  expect_error<InvalidArgument>([] { parse_algorithm_spec("alphazero:c=1"); }, "unknown algorithm 'alphazero' (known: mctscd, negamax");
  // What is valid parses to the values written, and writes back the same.
  const AlgorithmSpec s = parse_algorithm_spec("mctscd:c=0.7,parallel=tree,scripts=hold+raid,seed=3000000000");
  EXPECT_EQ(s.algorithm, "mctscd");
  ASSERT_EQ(s.settings.size(), 4u);
  EXPECT_DOUBLE_EQ(s.find("c")->number, 0.7);
  EXPECT_EQ(s.find("parallel")->number, 1);
  EXPECT_EQ(s.find("scripts")->members, (std::vector<int>{0, 4}));
  EXPECT_EQ(s.find("seed")->integer, 3000000000LL);
  EXPECT_EQ(s.to_string(), "mctscd:c=0.7,parallel=tree,scripts=hold+raid,seed=3000000000");
}

// The catalogue is the schema: every key has a help text and a default that parses.
TEST(AlgorithmSpec, TheCatalogueListsEveryKeyWithAParsableDefault) {
  ASSERT_EQ(algorithm_catalog().size(), Planner::algorithms().size());
  for (const AlgorithmInfo& a : algorithm_catalog()) {
    EXPECT_FALSE(a.description.empty()) << a.name;
    for (const ParamInfo& p : a.params) {
      EXPECT_FALSE(p.help.empty()) << a.name << " " << p.key;
      if (p.default_value == "auto") continue;
      const std::string spec = fmt::format("{}:{}={}", a.name, p.key, p.default_value);
      EXPECT_NO_THROW(parse_algorithm_spec(spec)) << spec;
    }
  }
  const std::string help = algorithms_help();
  for (const char* needle : {"mctscd", "negamax-classic", "simulate-retreat", "tt_bits=16", "c=0.5", "threads=1", "per_squad=0"})
    EXPECT_NE(help.find(needle), std::string::npos) << needle;
}

// Planner keys in a spec override the config's fields; the plan names the algorithm.
TEST(AlgorithmSpec, PlannerKeysOverrideTheConfig) {
  PlannerConfig cfg;
  cfg.algorithm = "mctscd:threads=2";
  Planner p(test::grid_graph(), cfg);
  const Plan plan = p.plan(skirmish(), SearchBudget::capped(50));
  EXPECT_EQ(plan.stats.workers, 2);
  EXPECT_EQ(plan.algorithm, "mctscd");
}

std::optional<Plan> wait_for_plan(Planner& p) {
  for (int i = 0; i < 5000; ++i) {
    if (auto plan = p.poll()) return plan;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::nullopt;
}

TEST(Planner, AsyncBeginPollUpdateCollect) {
  for (const char* algo : {"mctscd", "negamax", "attack-nearest"}) {
    PlannerConfig cfg;
    cfg.algorithm = algo;
    cfg.async_slice_ms = 2;
    Planner p(test::grid_graph(), cfg);
    expect_error<InvalidArgument>([&] { p.collect(); }, "no background search");
    p.begin(skirmish());
    expect_error<InvalidArgument>([&] { p.plan(skirmish(), SearchBudget::capped(1)); }, "background search is running");
    const auto first = wait_for_plan(p);
    ASSERT_TRUE(first.has_value()) << algo;
    EXPECT_EQ(first->orders.size(), 3u);

    Snapshot later = skirmish();
    later.frame = 1100;
    later.squads.pop_back();  // the wraiths died
    p.update(later);
    // The background search moves to the new observation: soon plans have two orders.
    bool moved = false;
    for (int i = 0; i < 5000 && !moved; ++i) {
      if (auto plan = p.poll()) moved = plan->orders.size() == 2;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(moved) << algo;
    const Plan last = p.collect();
    EXPECT_EQ(last.orders.size(), 2u) << algo;
    // After collect the planner is synchronous again.
    EXPECT_EQ(p.plan(skirmish(), SearchBudget::capped(50)).orders.size(), 3u);
  }
}

TEST(Planner, AsyncUpdateWithNewUpgradesRestartsCleanly) {
  Planner p(test::grid_graph(), make_config([](PlannerConfig& c) { c.async_slice_ms = 1; }));
  p.begin(skirmish());
  ASSERT_TRUE(wait_for_plan(p).has_value());
  Snapshot up = skirmish();
  up.own_upgrades.set(model::Upgrade::kTerranInfantryWeapons, 2);
  p.update(up);
  ASSERT_TRUE(wait_for_plan(p).has_value());
  EXPECT_EQ(p.collect().orders.size(), 3u);
}

TEST(Planner, AsyncBadSnapshotThrowsOnTheBotsThread) {
  Planner p(test::grid_graph(), make_config([](PlannerConfig& c) { c.async_slice_ms = 1; }));
  p.begin(skirmish());
  Snapshot s = skirmish();
  s.squads[0].units[0].count = -1;
  EXPECT_THROW(p.update(s), InvalidArgument);
  EXPECT_EQ(p.collect().orders.size(), 3u);  // the search went on with the last good snapshot
}

TEST(Planner, AsyncBadSnapshotWithNewUpgradesKeepsTheSearchRunning) {
  // It used to stop the worker first: poll() then kept returning a stale plan and collect()
  // said "no background search".
  Planner p(test::grid_graph(), make_config([](PlannerConfig& c) { c.async_slice_ms = 1; }));
  p.begin(skirmish());
  ASSERT_TRUE(wait_for_plan(p).has_value());
  Snapshot s = skirmish();
  s.own_upgrades.set(model::Upgrade::kTerranInfantryWeapons, 1);
  s.squads[0].units[0].count = -1;
  EXPECT_THROW(p.update(s), InvalidArgument);
  ASSERT_TRUE(wait_for_plan(p).has_value());
  EXPECT_EQ(p.collect().orders.size(), 3u);
}

TEST(Planner, AsyncCallsInAnyOrderAreDefined) {
  Planner p(test::grid_graph(), make_config([](PlannerConfig& c) { c.async_slice_ms = 1; }));
  EXPECT_FALSE(p.poll().has_value());                                                     // poll before begin
  expect_error<InvalidArgument>([&] { p.collect(); }, "no background search");            // collect before begin
  p.update(skirmish());                                                                   // update before begin: begins
  ASSERT_TRUE(wait_for_plan(p).has_value());
  p.begin(skirmish());                                                                    // begin while running: an update
  expect_error<InvalidArgument>([&] { p.observe(skirmish()); }, "background search is running");
  EXPECT_EQ(p.collect().orders.size(), 3u);
  EXPECT_FALSE(p.poll().has_value());                                                     // collected: nothing pending
  expect_error<InvalidArgument>([&] { p.collect(); }, "no background search");            // collect twice
  Snapshot bad = skirmish();
  bad.squads[0].units[0].count = -1;
  EXPECT_THROW(p.begin(bad), InvalidArgument);                                            // a bad first snapshot
  EXPECT_FALSE(p.poll().has_value());
  expect_error<InvalidArgument>([&] { p.collect(); }, "no background search");            // nothing started
  EXPECT_EQ(p.plan(skirmish(), SearchBudget::capped(20)).orders.size(), 3u);              // synchronous again
  p.begin(skirmish());                                                                    // and async again
  ASSERT_TRUE(wait_for_plan(p).has_value());
}

TEST(Planner, AFailureInsideTheWorkerSurfacesOnTheNextCall) {
  for (int call = 0; call < 3; ++call) {
    Planner p(test::grid_graph(), make_config([](PlannerConfig& c) { c.async_slice_ms = 1; }));
    p.begin(skirmish());
    ASSERT_TRUE(wait_for_plan(p).has_value());
    testing::fail_next_worker_slice();
    // The worker fails on its next slice (1 ms slices: well within the wait); the next call,
    // whichever it is, rethrows the failure on the bot's thread.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    bool surfaced = false;
    try {
      if (call == 0) (void)p.poll();
      else if (call == 1) p.update(skirmish());
      else (void)p.collect();
    } catch (const Error& e) {
      surfaced = std::string(e.what()).find("injected worker failure") != std::string::npos;
      EXPECT_TRUE(surfaced) << e.what();
    }
    EXPECT_TRUE(surfaced) << "call " << call;
    // Afterwards the planner is usable: no search runs, and both modes work.
    expect_error<InvalidArgument>([&] { p.collect(); }, "no background search");
    EXPECT_EQ(p.plan(skirmish(), SearchBudget::capped(20)).orders.size(), 3u);
    p.begin(skirmish());
    ASSERT_TRUE(wait_for_plan(p).has_value());
    EXPECT_EQ(p.collect().orders.size(), 3u);
  }
}

TEST(Planner, TheMemoryCapHoldsForAllWorkersTogether) {
  // Each worker used to take at least 1 MiB, so memory_mb=1 with 2 workers used 2 MiB.
  // passive=0: this enemy never moves, and a passive one's root-frame decisions follow its
  // script (one child a node), a tree too narrow to fill 1 MiB in 20,000 iterations.
  for (int threads : {1, 2}) {
    Planner p(test::grid_graph(),
              make_config([&](PlannerConfig& c) { c.algorithm = "mctscd:memory_mb=1,reuse=false,passive=0"; c.threads = threads; }));
    const Plan plan = p.plan(skirmish(), SearchBudget::capped(20000));
    EXPECT_LE(plan.stats.arena_bytes, std::size_t{1} << 20) << threads << " workers";
    EXPECT_TRUE(plan.stats.memory_capped) << threads << " workers";
    EXPECT_EQ(plan.orders.size(), 3u);
  }
}

TEST(Planner, DestructorStopsARunningSearch) {
  auto p = std::make_unique<Planner>(test::grid_graph(), make_config([](PlannerConfig& c) { c.threads = 2; c.async_slice_ms = 1; }));
  p->begin(skirmish());
  ASSERT_TRUE(wait_for_plan(*p).has_value());  // the worker is searching
  p.reset();  // must stop and join it mid-search (TSan and ASan watch the rest)
}

// Plan stability's test. Far apart, every playout gives nearly the same value: the standard
// error is then near zero, and without a margin a noise-sized difference passes.
TEST(PlanStability, AChallengerMustBeBetterByZStandardErrorsAndByTheMargin) {
  // Spread values: the z-test decides (a difference of 0.1 with standard errors of ~0.06).
  EXPECT_TRUE(clearly_better(0.3, 0.5, 200, 0.2, 0.5, 200, 1.0, 0.0));
  EXPECT_FALSE(clearly_better(0.3, 0.5, 200, 0.2, 0.5, 200, 2.5, 0.0));
  // Almost no spread: 0.0002 passes two standard errors; a margin of 0.01 does not let it.
  EXPECT_TRUE(clearly_better(-0.0010, 1e-5, 300, -0.0012, 1e-5, 300, 2.0, 0.0));
  EXPECT_FALSE(clearly_better(-0.0010, 1e-5, 300, -0.0012, 1e-5, 300, 2.0, 0.01));
  EXPECT_TRUE(clearly_better(0.05, 1e-5, 300, 0.0, 1e-5, 300, 2.0, 0.01));
  // Equal means never switch; one visit is no evidence.
  EXPECT_FALSE(clearly_better(0.1, 0.0, 300, 0.1, 0.0, 300, 2.0, 0.0));
  EXPECT_FALSE(clearly_better(0.9, 0.0, 1, 0.0, 0.0, 300, 0.0, 0.0));
}

TEST(PlanStability, TheMarginIsAKeyOfBothScriptSearches) {
  for (const char* spec : {"mctscd:stability_margin=0.02", "mctscd:root=naive,stability_margin=0.02"}) {
    auto cfg = test_util::make_config([&](PlannerConfig& c) { c.algorithm = spec; });
    Planner p(test::grid_graph(), cfg);
    EXPECT_EQ(p.plan(skirmish(), SearchBudget::capped(100)).orders.size(), 3u) << spec;
  }
  auto bad = test_util::make_config([&](PlannerConfig& c) { c.algorithm = "mctscd:stability_margin=3"; });
  EXPECT_THROW(Planner(test::grid_graph(), bad), InvalidArgument);
}

}  // namespace
}  // namespace staralgo::planner

namespace staralgo::planner {
namespace {

// Orders in the snapshot: a squad under way is not re-planned (the plan echoes its order and
// arrival), an idle one is; the enemy's move is seen as a move.
TEST(PlannerOrders, CommittedSquadsKeepTheirOrders) {
  for (const char* algo : {"mctscd", "negamax", "attack-nearest"}) {
    Planner planner(test::grid_graph(), test_util::make_config([&](PlannerConfig& c) { c.algorithm = algo; }));
    Snapshot s = skirmish();
    s.squads[0].order = OrderObservation{model::Order::kMove, 2, std::nullopt, s.frame + 100, s.frame - 20};
    UnitObservation moving = unit("Protoss_Dragoon", 2, 10);
    moving.order = OrderObservation{model::Order::kMove, 9, std::nullopt, s.frame + 50, -1};
    s.enemies.push_back(moving);
    const Plan p = planner.plan(s, SearchBudget::capped(50));
    ASSERT_EQ(p.orders.size(), s.squads.size());
    EXPECT_EQ(p.orders[0].order, model::Order::kMove) << algo;
    EXPECT_EQ(p.orders[0].target_region, 2) << algo;
    EXPECT_EQ(p.orders[0].expected_arrival, s.frame + 100) << algo;
    const model::GameState root = planner.observe(s);
    int committed = 0;
    for (const model::Group& g : root.groups())
      if (!g.is_building() && g.end > root.frame()) {
        ++committed;
        EXPECT_EQ(g.order, model::Order::kMove);
      }
    EXPECT_EQ(committed, 3) << algo;  // marines, medics and the moving dragoons
  }
}

// While every squad of ours is under way there is nothing to decide: with `ponder=1` MCTSCD
// spends the call searching ahead (the orders stay as they are), and the call where the
// squads have arrived starts from that tree; without it such a call searches nothing.
TEST(PlannerPonder, SearchesAheadWhileEverySquadIsUnderWayAndTheNextCallReusesIt) {
  Snapshot moving;
  moving.frame = 1000;
  moving.squads.push_back(squad(7, {unit("Terran_Marine", 10, 1), unit("Terran_Medic", 2, 1)}));
  moving.squads.push_back(squad(3, {unit("Terran_Vulture", 4, 4)}));
  moving.squads[0].order = OrderObservation{model::Order::kMove, 2, std::nullopt, 1060, 990};
  moving.squads[1].order = OrderObservation{model::Order::kMove, 8, std::nullopt, 1060, 990};
  moving.own_buildings.push_back(unit("Terran_Command_Center", 1, 0));
  UnitObservation zealots = unit("Protoss_Zealot", 4, 10), dragoons = unit("Protoss_Dragoon", 3, 14);
  zealots.order = OrderObservation{model::Order::kMove, 11, std::nullopt, 1500, 990};  // the enemy is under way too
  dragoons.order = OrderObservation{model::Order::kMove, 13, std::nullopt, 1500, 990};
  moving.enemies.push_back(zealots);
  moving.enemies.push_back(dragoons);
  moving.enemies.push_back(unit("Protoss_Nexus", 1, 15));
  Snapshot arrived = moving;
  arrived.frame = 1060;
  for (auto& sq : arrived.squads) {
    for (auto& u : sq.units) u.region = sq.order->target;
    sq.order.reset();
  }
  for (const bool ponder : {false, true}) {
    Planner planner(test::grid_graph(), make_config([&](PlannerConfig& c) { c.algorithm = ponder ? "mctscd:ponder=1" : "mctscd"; }));
    const Plan waiting = planner.plan(moving, SearchBudget::capped(200));
    ASSERT_EQ(waiting.orders.size(), 2u);
    for (const SquadOrder& o : waiting.orders) EXPECT_EQ(o.order, model::Order::kMove) << "ponder " << ponder;
    EXPECT_EQ(waiting.orders[0].target_region, 2);
    EXPECT_EQ(waiting.orders[1].target_region, 8);
    const Plan next = planner.plan(arrived, SearchBudget::capped(200));
    ASSERT_EQ(next.orders.size(), 2u);
    if (ponder) {
      EXPECT_EQ(waiting.stats.iterations, 200u);
      EXPECT_GT(next.stats.reused_nodes, 0u);
    } else {
      EXPECT_EQ(waiting.stats.iterations, 0u);
      EXPECT_EQ(next.stats.reused_nodes, 0u);
    }
  }
}

// Over scripts a tree is reused for one observation (a repeated call, async slices), not from
// one decision to the next: a call 24 frames later starts a fresh tree unless `reuse_age=0`
// lifts the bound (docs/algorithms.md, tree reuse). `reuse_same=1` keeps a tree past the bound
// only while the observation is unchanged: the same units in the same regions (with
// `reuse_frozen=1` searched from the frame the tree was built at).
TEST(PlannerTreeReuse, ATreeServesOneObservationNotTheNextDecision) {
  for (const char* spec : {"mctscd", "mctscd:reuse_age=0", "mctscd:reuse_same=1", "mctscd:reuse_same=1,reuse_frozen=1"}) {
    const std::string algo = spec;
    Planner planner(test::grid_graph(), make_config([&](PlannerConfig& c) { c.algorithm = algo; }));
    Snapshot s = skirmish();
    const Plan first = planner.plan(s, SearchBudget::capped(200));
    EXPECT_EQ(first.stats.reused_nodes, 0u) << algo;
    const Plan again = planner.plan(s, SearchBudget::capped(200));
    EXPECT_GT(again.stats.reused_nodes, 0u) << algo;
    s.frame += 24;  // the same units a decision later
    const Plan later = planner.plan(s, SearchBudget::capped(200));
    if (algo == "mctscd") EXPECT_EQ(later.stats.reused_nodes, 0u);
    else EXPECT_GT(later.stats.reused_nodes, 0u) << algo;
    if (algo.find("reuse_same") == std::string::npos) continue;
    s.frame += 24;
    s.enemies[1].region = 9;  // the Dragoons moved on: a new observation, past the bound
    const Plan moved = planner.plan(s, SearchBudget::capped(200));
    EXPECT_EQ(moved.stats.reused_nodes, 0u) << algo;
    s.frame += 24;  // unchanged since the fresh tree, which is now past the bound in its turn
    const Plan still = planner.plan(s, SearchBudget::capped(200));
    EXPECT_GT(still.stats.reused_nodes, 0u) << algo;
  }
}

TEST(PlannerOrders, BadOrdersAreNamedErrors) {
  Planner planner(test::grid_graph());
  Snapshot s = skirmish();
  s.squads[0].order = OrderObservation{model::Order::kMove, 99, std::nullopt, s.frame + 100, -1};
  try {
    planner.plan(s, SearchBudget::capped(5));
    FAIL() << "accepted a move to region 99";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("order target region 99"), std::string::npos) << e.what();
  }
  s.squads[0].order = OrderObservation{model::Order::kMove, kNoRegion, std::nullopt, s.frame + 100, -1};
  EXPECT_THROW(planner.plan(s, SearchBudget::capped(5)), InvalidArgument);
  s.squads[0].order = OrderObservation{model::Order::kMove, 2, std::nullopt, s.frame + 100, s.frame + 5};
  EXPECT_THROW(planner.plan(s, SearchBudget::capped(5)), InvalidArgument);
}

TEST(PlannerProduction, SnapshotProductionIsValidatedAndUsed) {
  Planner planner(test::grid_graph());
  Snapshot s = skirmish();
  ProductionObservation p;
  p.enemy = true;
  p.type = "Protoss_Zealot";
  p.count = 2;
  p.region = 15;
  p.start = 1200;
  p.every = 480;
  s.production.push_back(p);
  const Plan ok = planner.plan(s, SearchBudget::capped(50));
  EXPECT_EQ(ok.orders.size(), s.squads.size());
  s.production[0].type = "Protoss_Zealotte";
  try {
    planner.plan(s, SearchBudget::capped(5));
    FAIL() << "accepted an unknown production type";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("production[0]"), std::string::npos) << e.what();
  }
  s.production[0].type = "Protoss_Zealot";
  s.production[0].every = 5;
  EXPECT_THROW(planner.plan(s, SearchBudget::capped(5)), InvalidArgument);
}

// The portfolio search and the orders search both give one legal order per squad, and
// iteration-capped portfolio runs are deterministic.
// The selectable variants of MCTSCD over scripts plan as the default does.
INSTANTIATE_TEST_SUITE_P(PlannerVariants, EveryAlgorithm,
                         ::testing::Values("mctscd:root=naive", "mctscd:root=naive,stability=0", "mctscd:defends=1", "mctscd:settle=1", "mctscd:minimax=0", "mctscd:minimax_at=both,line_visits=3", "mctscd:crn=1",
                                           "mctscd:long_moves=1", "mctscd:quiet=480,quiet_max=1440", "negamax:long_moves=1",
                                           "mctscd:line_stability=1,stability_margin=0.01", "mctscd:concentration=0.1",
                                           "negamax:concentration=0.1", "mctscd:default=gather", "negamax:default=gather",
                                           "mctscd:root=naive,default=gather", "mctscd:kept_line=0,line_stability=0", "mctscd:merge=goals",
                                           "mctscd:merge=none", "negamax:merge=none"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(PlannerScripts, BothActionSpacesPlanAndScriptsAreDeterministic) {
  for (const char* spec : {"mctscd:actions=scripts", "mctscd:actions=orders", "mctscd:root=naive"}) {
    auto cfg = test_util::make_config([&](PlannerConfig& c) { c.algorithm = spec; });
    Planner p1(test::grid_graph(), cfg), p2(test::grid_graph(), cfg);
    const Plan x = p1.plan(skirmish(), SearchBudget::capped(200));
    const Plan y = p2.plan(skirmish(), SearchBudget::capped(200));
    ASSERT_EQ(x.orders.size(), 3u);
    for (std::size_t i = 0; i < x.orders.size(); ++i) {
      EXPECT_EQ(x.orders[i].order, y.orders[i].order);
      EXPECT_EQ(x.orders[i].target_region, y.orders[i].target_region);
    }
    EXPECT_EQ(x.stats.iterations, 200u);
  }
}

// Two squads of six Marines in regions 0 and 2 of a line of ten, the enemy's base in 9: no
// fight within the horizon's reach, so material alone values every plan the same.
Snapshot split_army() {
  Snapshot s;
  s.frame = 1000;
  s.squads.push_back(squad(1, {unit("Terran_Marine", 6, 0)}));
  s.squads.push_back(squad(2, {unit("Terran_Marine", 6, 2)}));
  s.own_buildings.push_back(unit("Terran_Command_Center", 1, 0));
  s.enemies.push_back(unit("Protoss_Nexus", 1, 9));
  s.enemies.push_back(unit("Protoss_Zealot", 2, 9));
  return s;
}

// Plans `s` on `graph` with `algorithm` for seeds 1..8 (400 iterations each) and sums
// `count(plan, seed)`: counted over seeds, as one seed's tie-break is not a property of what is
// tested.
template <class Count>
int count_over_seeds(const model::RegionGraph& graph, const Snapshot& s, const std::string& algorithm, Count&& count) {
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    auto cfg = make_config([&](PlannerConfig& c) {
      c.algorithm = algorithm;
      c.seed = seed;
    });
    Planner p(graph, cfg);
    const Plan plan = p.plan(s, SearchBudget::capped(400));
    EXPECT_EQ(plan.orders.size(), s.squads.size());
    n += count(plan, seed);
  }
  return n;
}

// Plans split_army() over the seeds and counts the plans in which a squad closes in: region
// ids are positions on the line, so the squad in 2 joins the one in 0 through 1. `check(plan)`
// sees each plan.
template <class Check>
int plans_closing_in(const std::string& algorithm, Check&& check) {
  return count_over_seeds(test::line_graph(10), split_army(), algorithm, [&](const Plan& plan, std::uint64_t) {
    check(plan);
    bool joins = false;
    for (const SquadOrder& o : plan.orders) joins |= o.order == model::Order::kMove && o.target_region == 1;
    return static_cast<int>(joins);
  });
}

// The concentration term of the evaluation. On material alone whether the squads close in is
// left to chance and plan stability (with hold as the default plan: gather, MCTSCD's default,
// closes in by itself); valued by concentration as well, they close in always.
TEST(PlannerEvaluation, ConcentrationBringsASplitArmyTogether) {
  EXPECT_EQ(plans_closing_in("mctscd:concentration=1,default=hold", [](const Plan&) {}), 8);
  EXPECT_LE(plans_closing_in("mctscd:concentration=0,default=hold", [](const Plan&) {}), 3);
}

// A squad no search has chosen a plan for follows `default`: with gather, and a margin that
// keeps noise-sized differences from overturning it, the squads of the split army come
// together; with hold they close in only where a searched move happened to win (at most 3 of
// 8 seeds).
TEST(PlannerDefaultScript, GatherBringsASplitArmyTogetherHoldLeavesItToChance) {
  EXPECT_EQ(plans_closing_in("mctscd:default=gather,stability_margin=0.01",
                             [](const Plan& plan) {
                               for (const SquadOrder& o : plan.orders) EXPECT_EQ(o.script, "gather");
                             }),
            8);
  EXPECT_LE(plans_closing_in("mctscd:default=hold,stability_margin=0.01", [](const Plan&) {}), 3);
  auto bad = make_config([&](PlannerConfig& c) { c.algorithm = "mctscd:default=advance"; });
  EXPECT_THROW(Planner(test::line_graph(10), bad), InvalidArgument);
}

// Negamax over scripts has gather as its default plan too, and keeps it where no option is
// valued higher (a tie goes to the script a squad follows): the split army comes together in
// every seed. With hold as the default plan it stays apart (a tie keeps hold).
TEST(PlannerDefaultScript, NegamaxKeepsGatherWhereNoOptionIsBetter) {
  // The split army against its mirror image out of reach of any playout (27 regions away):
  // the material is even, so every option is worth 0 (and the time discount changes no 0).
  Snapshot s = split_army();
  s.enemies = {unit("Terran_Command_Center", 1, 29), unit("Terran_Marine", 12, 29)};
  auto joins = [&](const std::string& algorithm) {
    return count_over_seeds(test::line_graph(30), s, algorithm, [&](const Plan& plan, std::uint64_t seed) {
      bool closes_in = false;
      for (const SquadOrder& o : plan.orders) {
        closes_in |= o.order == model::Order::kMove && o.target_region == 1;
        if (algorithm == "negamax") {
          EXPECT_EQ(o.script, "gather") << "seed " << seed;
        }
      }
      EXPECT_DOUBLE_EQ(plan.value, 0.0) << algorithm << " seed " << seed;  // every option ties
      return static_cast<int>(closes_in);
    });
  };
  EXPECT_EQ(joins("negamax"), 8);
  EXPECT_EQ(joins("negamax:default=hold"), 0);
}

// Two squads, each beside an undefended Pylon; plan stability keeps the large squad's hold
// whatever the search prefers (a margin of 2: never overturned; line_stability off, as the
// margin would hold the later squad too). With kept_line the small squad takes the tree's
// answer below the kept hold — it goes for its Pylon — in every seed; without, it keeps its
// hold too wherever the search preferred another move for the first.
TEST(PlannerKeptLine, LaterSquadsTakeTheTreesAnswerBelowAKeptScript) {
  Snapshot s;
  s.frame = 1000;
  s.squads.push_back(squad(1, {unit("Terran_Marine", 12, 0)}));
  s.squads.push_back(squad(2, {unit("Terran_Marine", 6, 9)}));
  s.own_buildings.push_back(unit("Terran_Command_Center", 1, 0));
  s.enemies.push_back(unit("Protoss_Pylon", 1, 2));
  s.enemies.push_back(unit("Protoss_Pylon", 1, 10));
  s.enemies.push_back(unit("Protoss_Nexus", 1, 11));
  const model::RegionGraph line = test::line_graph(12);
  auto raids = [&](const std::string& algorithm) {
    return count_over_seeds(line, s, algorithm, [&](const Plan& plan, std::uint64_t seed) {
      int n = 0;
      for (const SquadOrder& o : plan.orders) {
        if (o.squad == 1) {
          EXPECT_EQ(o.script, "hold") << algorithm << " seed " << seed;
        }
        if (o.squad == 2) n += o.target_region == 10;
      }
      // The plan is valued by the option it keeps (hold), not by the one the search preferred.
      int chosen = 0;
      for (const PlanOption& opt : plan.options)
        if (opt.chosen) {
          ++chosen;
          EXPECT_EQ(opt.script, "hold") << algorithm << " seed " << seed;
          EXPECT_DOUBLE_EQ(plan.value, opt.mean) << algorithm << " seed " << seed;
        }
      EXPECT_EQ(chosen, 1) << algorithm << " seed " << seed;
      return n;
    });
  };
  EXPECT_GE(raids("mctscd:default=hold,stability_margin=2,line_stability=0,kept_line=1"), 7);
  EXPECT_LE(raids("mctscd:default=hold,stability_margin=2,line_stability=0,kept_line=0"), 2);
}

}  // namespace
}  // namespace staralgo::planner
