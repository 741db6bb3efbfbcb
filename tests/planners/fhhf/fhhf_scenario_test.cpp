// Hand-made instances where FHHF's factorization matters: independent groups, a corridor that
// only the congestion module unblocks, an agent that must step off its goal.
#include <gtest/gtest.h>

#include "tests/planners/fhhf/fhhf_test_support.hpp"

namespace mapfbench::fhhf {
namespace {

using mapfbench::testing::grid_from_rows;
using mapfbench::testing::make_instance;
using testing::make_fhhf;
using testing::run_fhhf;

TEST(FhhfScenario, TwoHeadOnPairsFarApartAreTwoIndependentGroups) {
  // Two head-on pairs 22 cells apart: within H = 3 their reachable regions cannot meet, so the
  // reachability grouper must give two groups of two, not one group of four.
  auto grid = grid_from_rows(std::vector<std::string>(5, std::string(40, '.')));
  const Instance inst =
      make_instance(grid, {{2, 2}, {8, 2}, {30, 2}, {36, 2}}, {{8, 2}, {2, 2}, {36, 2}, {30, 2}});
  auto planner = make_fhhf({{"horizon", "3"}});
  planner->reset(inst);
  planner->step(Budget::unlimited());
  const Json stats = planner->stats();
  EXPECT_EQ(stats["groups_max"].get<int>(), 2) << stats.dump();
  EXPECT_EQ(stats["largest_group_max"].get<int>(), 2) << stats.dump();

  // single_group puts all four into one group: the no-factorization ablation.
  auto single = make_fhhf({{"horizon", "3"}, {"grouper", "single_group"}});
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

  // Without the module every such step goes to the one-step PIBT fallback, which keeps
  // pushing the same way (PIBT is not complete on dead ends): the run cannot finish, and says
  // so instead of returning anything invalid.
  const auto none =
      run_fhhf(inst, {{"horizon", "5"}, {"congestion", "none"}, {"max_steps", "500"}});
  EXPECT_EQ(none.result.status, Status::failed) << none.result.message;
  EXPECT_EQ(none.result.stats["congestion_rounds"].get<int>(), 0);
  EXPECT_GT(none.result.stats["fallbacks"].get<int>(), 0) << none.result.stats.dump();
  TransitionChecker checker(*grid);
  for (size_t t = 0; t + 1 < none.result.solution.size(); ++t)
    ASSERT_FALSE(checker.check(none.result.solution[t], none.result.solution[t + 1], int(t)));
}

TEST(FhhfScenario, APassedStepDeadlineEndsTheCongestionStageWithAValidFallback) {
  // The corridor deadlock above needs the congestion module. With the step's deadline already
  // passed, the module gives up before its first group: the step is the one-step fallback's,
  // still valid, and counted as a deadline fallback. Without a deadline it works as usual.
  auto grid = grid_from_rows({"@@@@.@@@@", "@@@@.@@@@", "........."});
  const Instance inst = make_instance(grid, {{0, 2}, {8, 2}, {4, 1}}, {{8, 2}, {0, 2}, {4, 1}});
  TransitionChecker checker(*grid);
  for (const bool passed : {true, false}) {
    SCOPED_TRACE(passed ? "deadline passed" : "no deadline");
    auto planner = make_fhhf({{"horizon", "5"}, {"congestion", "enlarge"}});
    planner->reset(inst);
    const Budget budget = passed ? Budget::milliseconds(0) : Budget::unlimited();
    ASSERT_EQ(budget.expired(), passed);
    for (int t = 0; t < 12; ++t) {
      const Config before = planner->current();
      const Config& after = planner->step(budget);
      ASSERT_FALSE(checker.check(before, after, t)) << "t=" << t;
    }
    const Json stats = planner->stats();
    if (passed) {
      // Every step that needed the module was the fallback's, before any enlargement.
      EXPECT_GT(stats["deadline_fallbacks"].get<int>(), 0) << stats.dump();
      EXPECT_EQ(stats["deadline_fallbacks"], stats["fallbacks"]) << stats.dump();
      EXPECT_EQ(stats["congestion_rounds"].get<int>(), 0) << stats.dump();
    } else {
      EXPECT_GT(stats["congestion_events"].get<int>(), 0) << stats.dump();
      EXPECT_EQ(stats["deadline_fallbacks"].get<int>(), 0) << stats.dump();
    }
  }
}

}  // namespace
}  // namespace mapfbench::fhhf
