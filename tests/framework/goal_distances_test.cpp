// GoalDistances: exact distances (checked against the framework's DistanceTable) through goal
// changes, shared goals, the idle-table cache and its bound, and unreachable cells.
#include "mapfbench/goal_distances.hpp"

#include <gtest/gtest.h>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/generators.hpp"
#include "mapfbench/rng.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

std::vector<int32_t> free_cells(const Grid& g) {
  std::vector<int32_t> out;
  for (int32_t c = 0; c < g.size(); ++c)
    if (g.passable(c) && g.component(c) == g.largest_component()) out.push_back(c);
  return out;
}

TEST(GoalDistances, ExactThroughGoalChanges) {
  const Grid g = generate_random_map(24, 20, 0.2, 5);
  const auto cells = free_cells(g);
  SplitMix64 rng(7);
  auto pick = [&] { return cells[size_t(rng.below(cells.size()))]; };
  std::vector<int32_t> goals = {pick(), pick(), pick()};
  goals.push_back(goals[0]);  // two agents share a goal
  GoalDistances dist(g, goals, /*cache_bytes=*/0);
  for (int round = 0; round < 30; ++round) {
    DistanceTable ref(g, goals);
    // Query in an order that makes the lazy tables resume several times.
    for (int k = 0; k < 40; ++k)
      for (int a = 0; a < int(goals.size()); ++a) {
        const int32_t c = pick();
        ASSERT_EQ(dist.get(a, c), ref.get(a, c)) << "round " << round << " agent " << a;
      }
    const int a = int(rng.below(goals.size()));
    goals[size_t(a)] = round % 3 == 0 ? goals[size_t((a + 1) % goals.size())] : pick();
    dist.set_goal(a, goals[size_t(a)]);
    EXPECT_EQ(dist.goal(a), goals[size_t(a)]);
  }
}

TEST(GoalDistances, IdleTablesAreReusedAndBounded) {
  const auto grid = testing::grid_from_rows({"........", "........"});
  // One table is 16 cells x 2 bytes: a budget of 0 bytes still keeps the minimum of 16.
  GoalDistances dist(*grid, std::vector<int32_t>{0}, 0);
  EXPECT_EQ(dist.idle_capacity(), 16u);
  EXPECT_EQ(dist.get(0, 15), 8);
  dist.set_goal(0, 15);  // a miss; goal 0's table becomes idle
  EXPECT_EQ(dist.get(0, 0), 8);
  dist.set_goal(0, 0);  // goal 0's idle table: a hit
  auto c = dist.counters();
  EXPECT_EQ(c.hits, 1);
  EXPECT_EQ(c.misses, 1);
  EXPECT_EQ(c.tables, 2u);
  EXPECT_EQ(c.idle, 1u);
  // Walk the agent over every cell: at most 16 idle tables stay, the oldest leave first.
  for (int32_t goal = 1; goal < 16; ++goal) dist.set_goal(0, goal);
  for (int32_t goal = 0; goal < 16; ++goal) dist.set_goal(0, goal);
  c = dist.counters();
  EXPECT_LE(c.idle, 16u);
  EXPECT_EQ(c.tables, c.idle + 1);
  EXPECT_EQ(dist.get(0, 8), 7);  // still exact: goal 15 is (7,1), cell 8 is (0,1)
}

TEST(GoalDistances, UnreachableCellsAreInfinite) {
  const auto grid = testing::grid_from_rows({"..@..", "..@.."});
  GoalDistances dist(*grid, std::vector<int32_t>{0});
  EXPECT_EQ(dist.get(0, 1), 1);
  EXPECT_EQ(dist.get(0, 4), Distances::kInf);
  dist.set_goal(0, 4);
  EXPECT_EQ(dist.get(0, 0), Distances::kInf);
  EXPECT_EQ(dist.get(0, 9), 1);  // (4,1), below the goal (4,0)
  EXPECT_EQ(dist.get(0, 8), 2);
}

TEST(GoalDistances, RefusesABlockedGoal) {
  const auto grid = testing::grid_from_rows({"..@.."});
  GoalDistances dist(*grid, std::vector<int32_t>{0});
  EXPECT_THROW(dist.set_goal(0, 2), Error);
}

}  // namespace
}  // namespace mapfbench
