// The FHHF distance oracle must be exact: it is compared with a full BFS on random maps, over
// queries in an order that forces many re-aimings of each agent's search. Both engines answer
// through the framework's Distances interface, with the one infinity it defines.
#include <gtest/gtest.h>

#include <algorithm>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/rng.hpp"
#include "planners/fhhf/distance_oracle.hpp"
#include "tests/planners/fhhf/fhhf_test_support.hpp"
#include "tests/test_support.hpp"

namespace mapfbench::fhhf {
namespace {

class FhhfDistanceOracleLandmarks : public ::testing::TestWithParam<int> {};

// Exact with the Manhattan heuristic alone (0 landmarks) and with the landmarks' differential
// heuristic (on maps with several components, whose cells the landmarks do not reach).
TEST_P(FhhfDistanceOracleLandmarks, MatchesFullBfsOnRandomQueries) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const Instance inst = testing::random_instance(40, 30, 0.25, 20, seed);
    const Grid& g = *inst.grid;
    DistanceOracle oracle_engine(g, inst.goals, GetParam(), /*bfs_first_cells=*/0);
    DistanceTable bfs_engine(g, inst.goals);
    Distances& oracle = oracle_engine;
    Distances& bfs = bfs_engine;
    ASSERT_EQ(oracle.num_agents(), bfs.num_agents());
    SplitMix64 rng(seed);
    int unreachable = 0;
    for (int q = 0; q < 4000; ++q) {
      const int a = int(rng.below(uint64_t(inst.num_agents())));
      const int32_t c = int32_t(rng.below(uint64_t(g.size())));
      if (!g.passable(c)) continue;
      const int32_t want = bfs.get(a, c);
      const int32_t got = oracle.get(a, c);
      EXPECT_EQ(got, want) << "agent " << a << " cell " << c;
      unreachable += want == Distances::kInf ? 1 : 0;
      const int32_t known = oracle_engine.peek(a, c);
      EXPECT_EQ(known, got);
    }
    // 25 % obstacles leave pockets cut off from the goals: kInf is exercised too.
    EXPECT_GT(unreachable, 0) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Heuristics, FhhfDistanceOracleLandmarks, ::testing::Values(0, 1, 8));

TEST(FhhfDistanceOracle, LandmarksCutTheExpansionsOnAMaze) {
  // A serpentine corridor: Manhattan points through the walls, the landmarks along the corridor.
  std::vector<std::string> rows;
  for (int y = 0; y < 21; ++y) {
    std::string r(41, '.');
    if (y % 2 == 1)
      for (int x = 0; x < 41; ++x)
        if (x != ((y / 2) % 2 == 0 ? 40 : 0)) r[size_t(x)] = '@';
    rows.push_back(r);
  }
  const Instance inst = mapfbench::testing::make_instance(mapfbench::testing::grid_from_rows(rows),
                                                          {{0, 0}}, {{0, 20}});
  DistanceOracle manhattan(*inst.grid, inst.goals, 0, 0), landmarks(*inst.grid, inst.goals, 8, 0);
  const int32_t start = inst.starts[0];
  ASSERT_EQ(manhattan.get(0, start), landmarks.get(0, start));
  EXPECT_LT(landmarks.expansions(0), manhattan.expansions(0));
}

// What FHHF asks after an agent's first query: cells around where it stands, a few steps off the
// path its search closed. Most are answered by the local forward search (no re-aiming), and the
// answers, and what they leave in the agent's table, stay exact: later queries (of any kind)
// still match the BFS.
TEST(FhhfDistanceOracle, LocalAnswersAroundTheStartAreExact) {
  for (uint64_t seed : {4u, 5u}) {
    const Instance inst = testing::random_instance(64, 64, 0.2, 30, seed);
    const Grid& g = *inst.grid;
    DistanceOracle oracle(g, inst.goals, 8, /*bfs_first_cells=*/0);
    DistanceTable bfs(g, inst.goals);
    SplitMix64 rng(seed);
    for (int a = 0; a < inst.num_agents(); ++a) {
      const int32_t s = inst.starts[size_t(a)];
      ASSERT_EQ(oracle.get(a, s), bfs.get(a, s));
      for (int q = 0; q < 60; ++q) {
        const int dx = int(rng.below(13)) - 6, dy = int(rng.below(13)) - 6;
        const int x = g.x(s) + dx, y = g.y(s) + dy;
        if (!g.inside(x, y)) continue;
        const int32_t c = g.id(x, y);
        if (!g.passable(c)) continue;
        EXPECT_EQ(oracle.get(a, c), bfs.get(a, c)) << "seed " << seed << " agent " << a;
        EXPECT_EQ(oracle.peek(a, c), bfs.get(a, c));
      }
      for (int q = 0; q < 40; ++q) {  // then anywhere: the reverse search resumes exactly
        const int32_t c = int32_t(rng.below(uint64_t(g.size())));
        if (g.passable(c)) {
          EXPECT_EQ(oracle.get(a, c), bfs.get(a, c));
        }
      }
    }
    EXPECT_GT(oracle.local_answers(), 100) << "seed " << seed;
    EXPECT_GT(oracle.local_expansions(), 0);
  }
}

TEST(FhhfDistanceOracle, ExploresFarLessThanBfsForOneQuery) {
  const Instance inst = testing::random_instance(64, 64, 0.1, 50, 7);
  DistanceOracle oracle(*inst.grid, inst.goals, 8, /*bfs_first_cells=*/0);
  int64_t total = 0;
  for (int a = 0; a < inst.num_agents(); ++a) {
    oracle.get(a, inst.starts[size_t(a)]);
    total += oracle.expansions(a);
  }
  // A full BFS would settle every passable cell for every agent.
  EXPECT_LT(total, int64_t(inst.num_agents()) * inst.grid->num_passable() / 4);
}

// Lifelong goal changes: the new goal's search is a lazy BFS, exact (against a full BFS of the
// new goals, unreachable cells included), and a goal that comes back takes its cached search.
TEST(FhhfDistanceOracle, GoalChangesStayExact) {
  const Instance inst = testing::random_instance(48, 40, 0.25, 16, 11);
  const Grid& g = *inst.grid;
  DistanceOracle oracle(g, inst.goals, 8, /*bfs_first_cells=*/0);  // goal changes start a BFS
  SplitMix64 rng(11);
  std::vector<int32_t> goals(inst.goals.begin(), inst.goals.end());
  for (int round = 0; round < 3; ++round) {
    // Each agent takes another agent's goal (a rotation), then its own again.
    std::vector<int32_t> next(goals.size());
    for (size_t a = 0; a < goals.size(); ++a)
      next[a] = round == 2 ? inst.goals[a] : goals[(a + 1) % goals.size()];
    for (size_t a = 0; a < goals.size(); ++a) oracle.set_goal(int(a), next[a]);
    goals = next;
    DistanceTable bfs(g, goals);
    int unreachable = 0;
    for (int q = 0; q < 3000; ++q) {
      const int a = int(rng.below(uint64_t(goals.size())));
      const int32_t c = int32_t(rng.below(uint64_t(g.size())));
      if (!g.passable(c)) continue;
      const int32_t want = bfs.get(a, c);
      EXPECT_EQ(oracle.get(a, c), want) << "round " << round << " agent " << a << " cell " << c;
      EXPECT_EQ(oracle.peek(a, c), want);
      EXPECT_LE(oracle.estimate(a, c), want);
      unreachable += want == Distances::kInf ? 1 : 0;
    }
    EXPECT_GT(unreachable, 0);
  }
  // Rounds 1 and 2 found the searches of goals used before in the cache.
  EXPECT_GT(oracle.goal_cache_hits(), 0);
  EXPECT_GT(oracle.bfs_searches(), 0);
}

// An agent's reverse A* that has expanded past the switch point is replaced by a lazy BFS
// (random queries all over the map force it), and its answers stay exact. 128 x 128: on a
// 64 x 64 map some reverse searches close every cell (their queries then cost nothing, there
// is nothing to switch for) before the random queries push them past the switch point.
TEST(FhhfDistanceOracle, ExpensiveSearchesBecomeBfsAndStayExact) {
  const Instance inst = testing::random_instance(128, 128, 0.2, 8, 12);
  const Grid& g = *inst.grid;
  DistanceOracle oracle(g, inst.goals, 8, /*bfs_first_cells=*/0);
  DistanceTable bfs(g, inst.goals);
  SplitMix64 rng(12);
  EXPECT_EQ(oracle.bfs_searches(), 0);
  for (int q = 0; q < 4000; ++q) {
    const int a = int(rng.below(uint64_t(inst.num_agents())));
    const int32_t c = int32_t(rng.below(uint64_t(g.size())));
    if (!g.passable(c)) continue;
    EXPECT_EQ(oracle.get(a, c), bfs.get(a, c));
  }
  EXPECT_EQ(oracle.bfs_searches(), inst.num_agents());
}

// A query whose rectangle to the goal holds no blocked cell is answered by Manhattan without a
// search: on an empty map no agent ever searches (in either mode); beside a wall the shortcut
// does not apply across it, and every answer still matches the BFS.
TEST(FhhfDistanceOracle, FreeRectanglesNeedNoSearch) {
  const Instance open_map = testing::random_instance(24, 20, 0.0, 12, 21);
  for (int32_t bfs_first_cells : {0, DistanceOracle::kBfsFirstCells}) {
    DistanceOracle oracle(*open_map.grid, open_map.goals, 8, bfs_first_cells);
    DistanceTable bfs(*open_map.grid, open_map.goals);
    for (int a = 0; a < open_map.num_agents(); ++a)
      for (int32_t c = 0; c < open_map.grid->size(); c += 3) {
        ASSERT_EQ(oracle.get(a, c), bfs.get(a, c));
        EXPECT_EQ(oracle.peek(a, c), bfs.get(a, c));
      }
    EXPECT_EQ(oracle.total_expansions(), 0);
    EXPECT_EQ(oracle.bfs_searches(), 0);
  }
  // A wall across the middle with one gap at the left end: the cells right of the gap on the
  // other side are farther than Manhattan.
  std::vector<std::string> rows(9, std::string(15, '.'));
  for (int x = 1; x < 15; ++x) rows[4][size_t(x)] = '@';
  const Instance walled = mapfbench::testing::make_instance(
      mapfbench::testing::grid_from_rows(rows), {{14, 0}, {3, 1}}, {{14, 8}, {5, 2}});
  for (int32_t bfs_first_cells : {0, DistanceOracle::kBfsFirstCells}) {
    DistanceOracle oracle(*walled.grid, walled.goals, 8, bfs_first_cells);
    DistanceTable bfs(*walled.grid, walled.goals);
    const Grid& g = *walled.grid;
    EXPECT_EQ(oracle.get(0, g.id(14, 0)), 8 + 2 * 14);
    for (int a = 0; a < 2; ++a)
      for (int32_t c = 0; c < g.size(); ++c)
        if (g.passable(c)) {
          EXPECT_EQ(oracle.get(a, c), bfs.get(a, c)) << a << " " << c;
        }
  }
}

// On a small map every search is a BFS from the first query on (kBfsFirstCells): exact too.
TEST(FhhfDistanceOracle, SmallMapsSearchByBfsFromTheStart) {
  const Instance inst = testing::random_instance(40, 30, 0.25, 20, 13);
  const Grid& g = *inst.grid;
  DistanceOracle oracle(g, inst.goals);
  DistanceTable bfs(g, inst.goals);
  for (int a = 0; a < inst.num_agents(); ++a) {
    for (int32_t c = 0; c < g.size(); c += 7)
      if (g.passable(c)) {
        EXPECT_EQ(oracle.get(a, c), bfs.get(a, c)) << a << " " << c;
      }
  }
  EXPECT_EQ(oracle.bfs_searches(), inst.num_agents());
}

// Above the small-map bound, a sparse map (at most a quarter of its cells passable: corridors,
// as orz900d or w_woundedcoast) also searches by BFS from the start, and a dense one starts with
// the reverse A*; the bound is lowered here so that small maps stand for large ones.
TEST(FhhfDistanceOracle, SparseMapsSearchByBfsFromTheStartDenseOnesByReverseAStar) {
  std::vector<std::string> rows;
  for (int y = 0; y < 41; ++y) {
    std::string row(41, y % 5 == 0 ? '.' : '@');
    row[0] = '.';  // the spine joining the corridors
    rows.push_back(row);
  }
  auto comb = mapfbench::testing::grid_from_rows(rows);
  ASSERT_LE(comb->num_passable() * 4, comb->size());
  const std::vector<int32_t> goals = {comb->id(40, 0), comb->id(40, 40), comb->id(0, 20)};
  DistanceOracle sparse(*comb, goals, 8, /*bfs_first_cells=*/100);
  DistanceTable reference(*comb, goals);
  for (int a = 0; a < 3; ++a)
    for (int32_t c = 0; c < comb->size(); ++c)
      if (comb->passable(c)) {
        EXPECT_EQ(sparse.get(a, c), reference.get(a, c)) << a << " " << c;
      }
  EXPECT_EQ(sparse.bfs_searches(), 3);

  const Instance inst = testing::random_instance(40, 30, 0.25, 20, 13);
  DistanceOracle dense(*inst.grid, inst.goals, 8, /*bfs_first_cells=*/100);
  for (int a = 0; a < inst.num_agents(); ++a) dense.get(a, inst.starts[size_t(a)]);
  EXPECT_EQ(dense.bfs_searches(), 0);
}

// A long thin map (wide rows, few of them per cell) takes the queue BFS instead of the
// bit-parallel one; both are exact, and goal changes move searches between the modes' memory.
TEST(FhhfDistanceOracle, WideSmallMapsSearchByQueueBfsAndStayExact) {
  const Instance inst = testing::random_instance(300, 12, 0.2, 12, 5);
  const Grid& g = *inst.grid;
  DistanceOracle oracle(g, inst.goals);
  DistanceTable bfs(g, inst.goals);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int32_t c = 0; c < g.size(); c += 5)
      if (g.passable(c)) {
        EXPECT_EQ(oracle.get(a, c), bfs.get(a, c)) << a << " " << c;
      }
  EXPECT_EQ(oracle.bfs_searches(), inst.num_agents());
  // New goals (a cached old one comes back), queried part-way, then in full.
  std::vector<int32_t> goals(inst.goals.begin(), inst.goals.end());
  std::rotate(goals.begin(), goals.begin() + 1, goals.end());
  for (int a = 0; a < inst.num_agents(); ++a) {
    oracle.set_goal(a, goals[size_t(a)]);
    oracle.get(a, inst.starts[size_t(a)]);
  }
  DistanceTable rotated(g, goals);
  for (int a = 0; a < inst.num_agents(); ++a) oracle.set_goal(a, inst.goals[size_t(a)]);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int32_t c = 0; c < g.size(); c += 3)
      if (g.passable(c)) {
        EXPECT_EQ(oracle.get(a, c), bfs.get(a, c)) << a << " " << c;
      }
  for (int a = 0; a < inst.num_agents(); ++a) oracle.set_goal(a, goals[size_t(a)]);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int32_t c = 0; c < g.size(); c += 3)
      if (g.passable(c)) {
        EXPECT_EQ(oracle.get(a, c), rotated.get(a, c)) << a << " " << c;
      }
}

// A small map for the queue BFS on which Manhattan is the true distance from the first
// landmark (an open warehouse: short shelves, wide aisles) starts with the reverse A* instead,
// without landmarks, and stays exact; the map of the test above (random obstacles) does not.
TEST(FhhfDistanceOracle, SmallOpenWarehousesSearchByReverseAStar) {
  std::vector<std::string> rows;
  for (int y = 0; y < 12; ++y) {
    std::string row(300, '.');
    if (y % 3 == 1)
      for (int x = 2; x + 3 < 300; x += 6) row.replace(size_t(x), 3, "@@@");
    rows.push_back(row);
  }
  auto grid = mapfbench::testing::grid_from_rows(rows);
  std::vector<int32_t> goals, starts;
  for (int a = 0; a < 12; ++a) {
    goals.push_back(grid->id((a * 53) % 300, (a * 5) % 12 == 1 ? 0 : (a * 5) % 12));
    starts.push_back(grid->id((a * 97 + 150) % 300, (a * 7) % 12 == 1 ? 2 : (a * 7) % 12));
  }
  DistanceOracle oracle(*grid, goals);
  DistanceTable reference(*grid, goals);
  for (int a = 0; a < 12; ++a)
    EXPECT_EQ(oracle.get(a, starts[size_t(a)]), reference.get(a, starts[size_t(a)]));
  EXPECT_EQ(oracle.bfs_searches(), 0);
  EXPECT_EQ(oracle.num_landmarks(), 0);
  for (int a = 0; a < 12; ++a)
    for (int32_t c = 0; c < grid->size(); c += 7)
      if (grid->passable(c)) {
        EXPECT_EQ(oracle.get(a, c), reference.get(a, c)) << a << " " << c;
      }
}

// The bit-parallel BFS, with goal changes: a search part-way through is cached and taken back.
TEST(FhhfDistanceOracle, BitParallelBfsSurvivesGoalChangesExactly) {
  const Instance inst = testing::random_instance(60, 40, 0.2, 16, 9);
  const Grid& g = *inst.grid;
  DistanceOracle oracle(g, inst.goals);
  std::vector<int32_t> goals(inst.goals.begin(), inst.goals.end());
  std::rotate(goals.begin(), goals.begin() + 3, goals.end());
  for (int a = 0; a < inst.num_agents(); ++a) oracle.get(a, inst.starts[size_t(a)]);
  for (int a = 0; a < inst.num_agents(); ++a) oracle.set_goal(a, goals[size_t(a)]);
  for (int a = 0; a < inst.num_agents(); ++a) oracle.get(a, inst.starts[size_t(a)]);
  for (int a = 0; a < inst.num_agents(); ++a) oracle.set_goal(a, inst.goals[size_t(a)]);
  DistanceTable bfs(g, inst.goals), rotated(g, goals);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int32_t c = 0; c < g.size(); c += 3)
      if (g.passable(c)) {
        EXPECT_EQ(oracle.get(a, c), bfs.get(a, c)) << a << " " << c;
      }
  for (int a = 0; a < inst.num_agents(); ++a) oracle.set_goal(a, goals[size_t(a)]);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int32_t c = 0; c < g.size(); c += 3)
      if (g.passable(c)) {
        EXPECT_EQ(oracle.get(a, c), rotated.get(a, c)) << a << " " << c;
      }
}

}  // namespace
}  // namespace mapfbench::fhhf
