// The one space-time A* in both forms: plan_to_goal (LaCAM*'s LNS re-planning) finds the
// cheapest complete path around reserved paths, waits for a goal a reserved agent still crosses,
// respects its bound; plan_window (FHHF) plans exactly H steps around a horizon table, stopping
// where the obstacles force it, and gives up at its node cap.
#include "mapfbench/kernels/space_time_astar.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "mapfbench/kernels/space_time_closed_set.hpp"
#include "mapfbench/rng.hpp"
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

// The goal search's closed set is a set: random (cell, t) against std::set, times in the bit
// array and beyond it, over several searches (a reset forgets everything before it).
TEST(SpaceTimeAstar, TheClosedSetIsASetAcrossResets) {
  const auto grid = testing::grid_from_rows({"..@..@..", "........", "@.....@.", "....@..."});
  std::vector<int32_t> cells;
  for (int32_t c = 0; c < grid->size(); ++c)
    if (grid->passable(c)) cells.push_back(c);
  kernels::SpaceTimeClosedSet closed;
  SplitMix64 rng(3);
  for (int search = 0; search < 6; ++search) {
    const int max_t = search % 2 == 0 ? 200 : 3 * kernels::SpaceTimeClosedSet::kMaxTimes;
    closed.reset(*grid, max_t);
    ASSERT_EQ(closed.times(), kernels::SpaceTimeClosedSet::kMaxTimes);
    std::set<std::pair<int32_t, int>> truth;
    for (int k = 0; k < 4000; ++k) {
      const int32_t c = cells[size_t(rng.below(cells.size()))];
      const int t = int(rng.below(uint64_t(max_t) + 1));
      ASSERT_EQ(closed.contains(c, t), truth.count({c, t}) == 1);
      ASSERT_EQ(closed.insert(c, t), truth.insert({c, t}).second) << c << " " << t;
      ASSERT_TRUE(closed.contains(c, t));
    }
    for (int32_t c : cells) {
      for (int t = 0; t <= max_t; t += 7) {
        ASSERT_EQ(closed.contains(c, t), truth.count({c, t}) == 1);
      }
    }
    if (max_t >= closed.times()) {
      EXPECT_GT(closed.overflow_size(), 0u);
    }
  }
}

// The earliest arrival on `goal`, from `start`, at a time from which the goal stays free, over
// moves the table allows: breadth-first over (cell, t) up to max_t, the reference plan_to_goal's
// optimum must meet.
std::optional<int> earliest_arrival(const Grid& grid, const kernels::PathReservationTable& table,
                                    int32_t start, int32_t goal, int max_t) {
  const int free_from = table.free_from(goal);
  std::vector<bool> here(size_t(grid.size()), false), next(size_t(grid.size()), false);
  here[size_t(start)] = true;
  for (int t = 0; t <= max_t; ++t) {
    if (here[size_t(goal)] && t >= free_from) return t;
    std::fill(next.begin(), next.end(), false);
    for (int32_t c = 0; c < grid.size(); ++c) {
      if (!here[size_t(c)]) continue;
      if (table.move_free(c, c, t)) next[size_t(c)] = true;
      for (int32_t u : grid.neighbors(c))
        if (table.move_free(c, u, t)) next[size_t(u)] = true;
    }
    std::swap(here, next);
  }
  return std::nullopt;
}

// Random reserved walks on a 6x6 grid with walls (their last cells distinct), one agent planned
// between random free cells: plan_to_goal's arrival is the breadth-first optimum, its path moves
// only where the table allows. Some walks are long (up to 1500 steps, crossing the planned
// agent's goal late), so the search closes times beyond the closed set's bit array.
TEST(SpaceTimeAstar, ToGoalFindsTheEarliestArrivalOnRandomReservations) {
  const auto grid =
      testing::grid_from_rows({"......", ".@..@.", "......", "..@...", "......", "@....."});
  std::vector<int32_t> free_cells;
  for (int32_t c = 0; c < grid->size(); ++c)
    if (grid->passable(c)) free_cells.push_back(c);
  SplitMix64 rng(11);
  kernels::SpaceTimeAstar astar;
  int found = 0, long_waits = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + int(rng.below(8));
    std::vector<Path> paths(size_t(n) + 1);
    std::set<int32_t> ends;
    const int32_t start = free_cells[size_t(rng.below(free_cells.size()))];
    int32_t goal = free_cells[size_t(rng.below(free_cells.size()))];
    for (int a = 1; a <= n; ++a) {
      Path& p = paths[size_t(a)];
      do {
        p = Path{free_cells[size_t(rng.below(free_cells.size()))]};
        const int len = trial % 5 == 0 && a == 1 ? 1100 + int(rng.below(400)) : int(rng.below(30));
        for (int k = 0; k < len; ++k) {
          const auto nb = grid->neighbors(p.back());
          const uint64_t pick = rng.below(uint64_t(nb.size()) + 1);
          p.push_back(pick == nb.size() ? p.back() : nb[size_t(pick)]);
        }
      } while (ends.count(p.back()) == 1 || p.back() == goal);
      ends.insert(p.back());
    }
    paths[0] = Path{start};
    kernels::PathReservationTable table(*grid, paths);
    for (int a = 1; a <= n; ++a) table.add(a);
    DistanceTable dist(*grid, std::vector<int32_t>{goal});
    auto d = [&](int32_t c) { return dist.get(0, c); };
    Path out;
    const bool ok =
        astar.plan_to_goal(*grid, start, goal, d, table, 3000, Budget::unlimited(), out);
    const auto best = earliest_arrival(*grid, table, start, goal, 3000);
    ASSERT_EQ(ok, best.has_value()) << "trial " << trial;
    if (!ok) continue;
    ++found;
    if (*best >= kernels::SpaceTimeClosedSet::kMaxTimes) ++long_waits;
    ASSERT_EQ(int(out.size()) - 1, *best) << "trial " << trial;
    ASSERT_EQ(out.front(), start);
    ASSERT_EQ(out.back(), goal);
    for (int t = 0; t + 1 < int(out.size()); ++t)
      ASSERT_TRUE(table.move_free(out[size_t(t)], out[size_t(t + 1)], t)) << "trial " << trial;
  }
  EXPECT_GT(found, 30);
  EXPECT_GT(long_waits, 0);
}

}  // namespace
}  // namespace mapfbench
