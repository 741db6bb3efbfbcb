// The one space-time A* in both forms: plan_to_goal (LaCAM*'s LNS re-planning) finds the
// cheapest complete path around reserved paths, waits for a goal a reserved agent still crosses,
// respects its bound; plan_window (FHHF) plans exactly H steps around a horizon table, stopping
// where the obstacles force it, and gives up at its node cap.
#include "mapfbench/kernels/space_time_astar.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <utility>
#include <vector>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "mapfbench/validator.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

Solution to_solution(const std::vector<Path>& paths) {
  size_t T = 0;
  for (const Path& p : paths) T = std::max(T, p.size() - 1);
  Solution sol(T + 1, Config(paths.size()));
  for (size_t t = 0; t <= T; ++t)
    for (size_t i = 0; i < paths.size(); ++i)
      sol[t][i] = kernels::PathReservationTable::position(paths[i], int(t));
  return sol;
}

// On an open 3x3 grid (cell = 3 y + x) agent 0 is reserved on `reserved` and parks on its last
// cell; agent 1 is planned from `start` to `goal` with plan_to_goal. A path found is checked by
// the validator together with agent 0's.
std::optional<Path> plan_around(const Path& reserved, int32_t start, int32_t goal, int max_cost) {
  const auto grid = testing::grid_from_rows({"...", "...", "..."});
  auto xy = [](int32_t c) { return std::pair<int, int>{c % 3, c / 3}; };
  const Instance inst = testing::make_instance(grid, {xy(reserved.front()), xy(start)},
                                               {xy(reserved.back()), xy(goal)});
  DistanceTable dist(*grid, inst.goals);
  std::vector<Path> paths = {reserved, Path{}};
  kernels::PathReservationTable table(*grid, paths);
  table.add(0);
  kernels::SpaceTimeAstar astar;
  auto d = [&](int32_t c) { return dist.get(1, c); };
  Path out;
  if (!astar.plan_to_goal(*grid, start, goal, d, table, max_cost, Budget::unlimited(), out))
    return std::nullopt;
  paths[1] = out;
  EXPECT_FALSE(validate(inst, to_solution(paths)).has_value());
  return out;
}

TEST(SpaceTimeAstar, ToGoalWaitsForAReservedAgentToPass) {
  // Agent 0 walks down the middle column and parks at its bottom; agent 1 crosses the middle
  // row. Going straight meets agent 0 in the centre at t = 1, the bottom row is blocked by the
  // parked agent: the cheapest is to wait once (cost 3), and a bound of 2 finds nothing.
  EXPECT_EQ(plan_around(Path{1, 4, 7}, 3, 5, 100), (Path{3, 3, 4, 5}));
  EXPECT_EQ(plan_around(Path{1, 4, 7}, 3, 5, 2), std::nullopt);
}

TEST(SpaceTimeAstar, ToGoalArrivesOnlyOnceTheGoalIsFreeForever) {
  // Agent 0 runs through agent 1's goal (the right middle cell) at t = 1; agent 1, one step
  // from it, waits and arrives at t = 2.
  EXPECT_EQ(plan_around(Path{2, 5, 8}, 4, 5, 100), (Path{4, 4, 5}));
}

// FHHF's view of a horizon table, as its SpaceTimeObstacles gives it.
struct TableObstacles {
  const kernels::HorizonReservationTable* table;
  bool allowed(int32_t from, int32_t to, int k) const { return table->move_allowed(from, to, k); }
};

// One agent on a corridor of 6 cells from cell 0 to cell 5, planned `horizon` steps deep around
// `table` (at most `max_expansions` nodes); the path, or nothing.
std::optional<std::vector<int32_t>> corridor_window(const kernels::HorizonReservationTable& table,
                                                    int horizon, int max_expansions = 4000) {
  const auto grid = testing::grid_from_rows({"......"});
  DistanceTable dist(*grid, std::vector<int32_t>{5});
  auto d = [&](int32_t c) { return dist.get(0, c); };
  kernels::WindowQuery q;
  q.start = 0;
  q.goal = 5;
  q.horizon = horizon;
  q.seed = 7;
  q.max_expansions = max_expansions;
  kernels::SpaceTimeAstar astar;
  std::vector<int32_t> path(size_t(horizon) + 1, -1);
  if (!astar.plan_window(*grid, q, d, TableObstacles{&table}, std::span<int32_t>(path)))
    return std::nullopt;
  return path;
}

TEST(SpaceTimeAstar, WindowPlansExactlyHStepsAndWaitsOnTheGoal) {
  kernels::HorizonReservationTable none;
  none.reset(7, 1);
  EXPECT_EQ(corridor_window(none, 4), (std::vector<int32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(corridor_window(none, 7), (std::vector<int32_t>{0, 1, 2, 3, 4, 5, 5, 5}));
}

TEST(SpaceTimeAstar, WindowStopsInFrontOfACommittedAgentAndHonoursItsCap) {
  // A committed agent stands on cell 3 for the whole horizon: the best window ends next to it.
  kernels::HorizonReservationTable committed;
  committed.reset(4, 1);
  committed.add(9, std::vector<int32_t>{3, 3, 3, 3, 3});
  const auto path = corridor_window(committed, 4);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ((*path)[0], 0);
  EXPECT_EQ((*path)[4], 2);
  EXPECT_TRUE(committed.path_allowed(*path));
  for (size_t k = 1; k <= 4; ++k) EXPECT_LE(std::abs((*path)[k] - (*path)[k - 1]), 1);
  // With a cap of one node (the start) the window cannot be completed.
  EXPECT_EQ(corridor_window(committed, 4, 1), std::nullopt);
}

}  // namespace
}  // namespace mapfbench
