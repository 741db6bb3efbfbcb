// Hand-made instances where FHHF's factorization matters: independent groups, a corridor that
// only the congestion module unblocks, an agent that must step off its goal.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "tests/baselines/planner_harness.hpp"
#include "tests/planners/fhhf/fhhf_test_support.hpp"

namespace mapfbench::fhhf {
namespace {

using mapfbench::testing::grid_from_rows;
using mapfbench::testing::make_instance;
using testing::make_fhhf;
using testing::Outcome;
using testing::run_fhhf;

TEST(FhhfScenario, TwoHeadOnPairsFarApartAreTwoIndependentGroups) {
  // Two head-on pairs 22 cells apart: within H = 3 their reachable regions cannot meet, so the
  // reachability grouper must give two groups of two, not one group of four. The first step
  // plans all H steps (no ramp), so it is the step whose groups are counted.
  auto grid = grid_from_rows(std::vector<std::string>(5, std::string(40, '.')));
  const Instance inst =
      make_instance(grid, {{2, 2}, {8, 2}, {30, 2}, {36, 2}}, {{8, 2}, {2, 2}, {36, 2}, {30, 2}});
  auto planner = make_fhhf({{"horizon", "3"}, {"ramp_horizon", "0"}});
  planner->reset(inst);
  planner->step(Budget::unlimited());
  const Json stats = planner->stats();
  EXPECT_EQ(stats["groups_max"].get<int>(), 2) << stats.dump();
  EXPECT_EQ(stats["largest_group_max"].get<int>(), 2) << stats.dump();

  // single_group puts all four into one group: the no-factorization ablation.
  auto single = make_fhhf({{"horizon", "3"}, {"ramp_horizon", "0"}, {"grouper", "single_group"}});
  single->reset(inst);
  single->step(Budget::unlimited());
  EXPECT_EQ(single->stats()["largest_group_max"].get<int>(), 4);

  const auto out = run_fhhf(inst, {{"horizon", "3"}});
  ASSERT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_FALSE(out.violation) << out.violation->message;
}

TEST(FhhfScenario, AgentStepsOffItsGoalToLetAnotherPass) {
  // Agent 1 rests on its goal in a one-wide corridor; agent 0 can only pass if agent 1 steps
  // into the side cell (3, 0) and comes back.
  auto grid = grid_from_rows({"@@@.@@@", "......."});
  const Instance inst = make_instance(grid, {{0, 1}, {3, 1}}, {{6, 1}, {3, 1}});
  for (const char* h : {"3", "5", "10"}) {
    const auto out = run_fhhf(inst, {{"horizon", h}});
    ASSERT_EQ(out.result.status, Status::solved) << "H=" << h << ": " << out.result.message;
    EXPECT_FALSE(out.violation) << out.violation->message;
    bool left_goal = false;
    for (const Config& c : out.result.solution) left_goal |= c[1] != inst.goals[1];
    EXPECT_TRUE(left_goal) << "H=" << h;
  }
}

TEST(FhhfScenario, CorridorDeadlockIsResolvedByTheCongestionModule) {
  // Agents 0 and 1 face each other in a one-wide corridor. The only passing place is a
  // two-deep siding whose lower cell holds agent 2, resting on its goal and therefore
  // committed: their group cannot progress until the congestion module releases agent 2.
  // (Enlarged PIBT then needs several attempts, some steps still end in the fallback.)
  auto grid = grid_from_rows({"@@@@.@@@@", "@@@@.@@@@", "........."});
  const Instance inst = make_instance(grid, {{0, 2}, {8, 2}, {4, 1}}, {{8, 2}, {0, 2}, {4, 1}});
  const auto out = run_fhhf(inst, {{"horizon", "5"}, {"congestion", "enlarge"}});
  ASSERT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_FALSE(out.violation) << out.violation->message;
  const Json& stats = out.result.stats;
  EXPECT_GT(stats["congestion_events"].get<int>(), 0) << stats.dump();
  // Every congestion event either ends in an enlarged group that progresses or in a fallback.
  EXPECT_LE(stats["fallbacks"].get<int>(), stats["congestion_events"].get<int>());

  // Without the module every such step goes to the one-step PIBT fallback. Plain PIBT keeps
  // pushing the same way (it is not complete on dead ends, and FHHF's plans in between undo
  // what it started): with neither the swap operation nor the fallback keeping control, the
  // run cannot finish, and says so instead of returning anything invalid.
  const auto none = run_fhhf(inst, {{"horizon", "5"},
                                    {"congestion", "none"},
                                    {"fallback_swap", "false"},
                                    {"fallback_hold", "0"},
                                    {"max_steps", "500"}});
  EXPECT_EQ(none.result.status, Status::failed) << none.result.message;
  EXPECT_EQ(none.result.stats["congestion_rounds"].get<int>(), 0);
  EXPECT_GT(none.result.stats["fallbacks"].get<int>(), 0) << none.result.stats.dump();
  TransitionChecker checker(*grid);
  for (size_t t = 0; t + 1 < none.result.solution.size(); ++t)
    ASSERT_FALSE(checker.check(none.result.solution[t], none.result.solution[t + 1], int(t)));

  // The default fallback (PIBT with swap, keeping control for H steps) passes the corridor
  // even without the congestion module.
  const auto fallback_only =
      run_fhhf(inst, {{"horizon", "5"}, {"congestion", "none"}, {"max_steps", "500"}});
  ASSERT_EQ(fallback_only.result.status, Status::solved) << fallback_only.result.message;
  EXPECT_FALSE(fallback_only.violation) << fallback_only.violation->message;
  EXPECT_GT(fallback_only.result.stats["fallback_held_steps"].get<int>(), 0);
}

TEST(FhhfScenario, ARunThatStopsProgressingIsHandedToTheFallback) {
  // Two agents that must swap in a dead-end corridor: impossible, so the sum of goal distances
  // never reaches a new minimum after the first steps. (At 10,000 agents on
  // warehouse-20-40-10-2-2 the same happened to a solvable run: two agents behind agents resting
  // on their goals swapped cells forever while every group plan "progressed" over its horizon.)
  // The livelock guard hands control to the PIBT fallback every stall_steps such steps; the run
  // still ends as failed at its step limit, with every step valid.
  auto grid = grid_from_rows({"....."});
  const Instance inst = make_instance(grid, {{0, 0}, {1, 0}}, {{1, 0}, {0, 0}});
  const auto guarded =
      run_fhhf(inst, {{"horizon", "3"}, {"stall_steps", "5"}, {"max_steps", "100"}});
  EXPECT_EQ(guarded.result.status, Status::failed);
  const int handed = guarded.result.stats["stall_fallbacks"].get<int>();
  EXPECT_GE(handed, 100 / (5 + 3) - 1) << guarded.result.stats.dump();
  TransitionChecker checker(*grid);
  for (size_t t = 0; t + 1 < guarded.result.solution.size(); ++t)
    ASSERT_FALSE(checker.check(guarded.result.solution[t], guarded.result.solution[t + 1], int(t)));
  const auto off = run_fhhf(inst, {{"horizon", "3"}, {"stall_steps", "0"}, {"max_steps", "100"}});
  EXPECT_EQ(off.result.stats["stall_fallbacks"].get<int>(), 0);
}

TEST(FhhfScenario, OneWideAislesDoNotLivelock) {
  // Shelves with one-wide aisles (warehouse-10-20-10-2-1 in miniature). Two agents that must
  // change order in an aisle can only do so at a junction; plain PIBT pushes them back and forth,
  // and FHHF's plans between fallback steps undo the fallback's progress. The fallback with
  // swap, keeping control for H steps, passes every such meeting.
  const auto grid = mapfbench::testing::one_wide_aisles_grid();
  int old_failed = 0;
  for (uint64_t seed : {1, 2, 3, 4}) {
    const Instance inst = mapfbench::testing::random_instance(grid, 40, seed);
    const auto out = run_fhhf(inst, {{"max_steps", "2000"}});
    ASSERT_EQ(out.result.status, Status::solved) << seed << ": " << out.result.message;
    EXPECT_FALSE(out.violation) << out.violation->message;
    const auto swapping = run_fhhf(inst, {{"max_steps", "2000"}, {"resolver.swap", "true"}});
    ASSERT_EQ(swapping.result.status, Status::solved) << seed << ": " << swapping.result.message;
    EXPECT_FALSE(swapping.violation) << swapping.violation->message;
    // The fallback as it was (no swap, one step at a time) livelocks on every one of them
    // (without the LaCAM rescue, see the next test).
    const auto old = run_fhhf(inst, {{"max_steps", "1000"},
                                     {"fallback_swap", "false"},
                                     {"fallback_hold", "0"},
                                     {"rescue_after", "0"}});
    old_failed += old.result.status == Status::failed;
    EXPECT_EQ(old.result.stats["rescue_searches"].get<int>(), 0);
  }
  EXPECT_EQ(old_failed, 4);
}

TEST(FhhfScenario, ALivelockedRunIsRescuedByLacam) {
  // The livelocks of the test above (one-wide aisles, the fallback without swap): after the
  // livelock guard has fired rescue_after (here 4) times, one LaCAM search from where the
  // agents stand plans the rest, and the run ends solved, every step valid, the same at any
  // thread count.
  const auto grid = mapfbench::testing::one_wide_aisles_grid();
  const testing::Sets old_fallback = {{"max_steps", "1000"},
                                      {"fallback_swap", "false"},
                                      {"fallback_hold", "0"},
                                      {"rescue_after", "4"}};
  for (uint64_t seed : {1, 2}) {
    const Instance inst = mapfbench::testing::random_instance(grid, 40, seed);
    Outcome out, two;
    tbb::task_arena(1).execute([&] { out = run_fhhf(inst, old_fallback); });
    tbb::task_arena(2).execute([&] { two = run_fhhf(inst, old_fallback); });
    ASSERT_EQ(out.result.status, Status::solved) << seed << ": " << out.result.message;
    EXPECT_FALSE(out.violation) << out.violation->message;
    const Json& st = out.result.stats;
    EXPECT_EQ(st["rescue_searches"].get<int>(), 1) << st.dump();
    EXPECT_EQ(st["stall_fallbacks"].get<int>(), 4) << st.dump();
    EXPECT_GT(st["rescue_steps"].get<int>(), 0);
    EXPECT_TRUE(two.result.solution == out.result.solution) << seed;
    // A higher rescue_after waits for more of the guard's firings.
    testing::Sets later = old_fallback;
    later.back() = {"rescue_after", "6"};
    const auto late = run_fhhf(inst, later);
    ASSERT_EQ(late.result.status, Status::solved) << late.result.message;
    EXPECT_EQ(late.result.stats["stall_fallbacks"].get<int>(), 6);
  }
}

}  // namespace
}  // namespace mapfbench::fhhf
