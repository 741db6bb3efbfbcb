// Distance tables against hand-computed BFS distances, including lazy partial expansion,
// resumed queries, complete_all, unreachable cells and concurrent queries for different agents.
#include "mapfbench/distance_table.hpp"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <vector>

#include "mapfbench/harness/generators.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

// 5x3 with a wall in the middle row; cell (x,y):
//   .....
//   .@@@.
//   .....
// From the goal (0,0): row 0 is x; (0,1)=1, (4,1)=5; row 2 is 2 + x.
const std::vector<std::string> kRing = {".....", ".@@@.", "....."};

int hand_distance(int x, int y) {
  if (y == 0) return x;
  if (y == 2) return 2 + x;
  return x == 0 ? 1 : 5;
}

TEST(DistanceTable, MatchesHandComputedDistances) {
  auto g = testing::grid_from_rows(kRing);
  const std::vector<int32_t> goals = {g->id(0, 0)};
  DistanceTable d(*g, goals);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      if (!g->passable(g->id(x, y))) continue;
      EXPECT_EQ(d.get(0, g->id(x, y)), hand_distance(x, y)) << "(" << x << "," << y << ")";
    }
}

TEST(DistanceTable, LazyExpandsOnlyAsFarAsNeededThenResumes) {
  auto g = testing::grid_from_rows(kRing);
  const std::vector<int32_t> goals = {g->id(0, 0), g->id(4, 2)};
  DistanceTable d(*g, goals);
  EXPECT_EQ(d.settled(0), 0);  // nothing queried, nothing allocated
  EXPECT_EQ(d.get(0, g->id(1, 0)), 1);
  const int64_t near = d.settled(0);
  EXPECT_GT(near, 0);
  EXPECT_LT(near, g->num_passable());
  EXPECT_EQ(d.settled(1), 0);  // other agents untouched
  // Querying a settled cell again costs no expansion.
  EXPECT_EQ(d.get(0, g->id(1, 0)), 1);
  EXPECT_EQ(d.settled(0), near);
  // The farthest cell: the BFS resumes from its frontier and gets the exact answer.
  EXPECT_EQ(d.get(0, g->id(4, 2)), 6);
  EXPECT_GT(d.settled(0), near);
  // Cells settled on the way keep their exact values.
  EXPECT_EQ(d.get(0, g->id(4, 1)), 5);
  EXPECT_EQ(d.get(0, g->id(2, 2)), 4);
}

TEST(DistanceTable, CompleteAllSettlesEveryReachableCell) {
  auto g = testing::grid_from_rows(kRing);
  const std::vector<int32_t> goals = {g->id(0, 0), g->id(4, 2), g->id(2, 0)};
  DistanceTable d(*g, goals);
  EXPECT_EQ(d.get(1, g->id(4, 1)), 1);  // partially expanded before complete_all
  d.complete_all();
  for (int a = 0; a < 3; ++a) EXPECT_EQ(d.settled(a), g->num_passable());
  EXPECT_EQ(d.get(0, g->id(4, 2)), 6);
  EXPECT_EQ(d.get(1, g->id(0, 0)), 6);
  EXPECT_EQ(d.get(2, g->id(0, 2)), 4);
  EXPECT_EQ(d.get(2, g->id(4, 2)), 4);
}

TEST(DistanceTable, UnreachableIsInf) {
  auto g = testing::grid_from_rows({"..@.."});
  const std::vector<int32_t> goals = {g->id(0, 0)};
  DistanceTable d(*g, goals);
  EXPECT_EQ(d.get(0, g->id(1, 0)), 1);
  EXPECT_EQ(d.get(0, g->id(4, 0)), DistanceTable::kInf);
  EXPECT_EQ(d.get(0, g->id(3, 0)), DistanceTable::kInf);
  EXPECT_EQ(d.settled(0), 2);
  DistanceTable e(*g, goals);
  e.complete_all();
  EXPECT_EQ(e.get(0, g->id(3, 0)), DistanceTable::kInf);
  EXPECT_EQ(e.get(0, g->id(1, 0)), 1);
}

TEST(DistanceTable, LazyAndCompleteAgreeOnAGeneratedMap) {
  const Grid g = generate_random_map(40, 30, 0.25, 11);
  std::vector<int32_t> goals;
  for (int32_t c = 0; c < g.size() && goals.size() < 16; c += 37)
    if (g.passable(c) && g.component(c) == g.largest_component()) goals.push_back(c);
  DistanceTable lazy(g, goals), full(g, goals);
  full.complete_all();
  // Lazy queries run concurrently, one agent per task (the documented thread-safety contract).
  std::vector<int> mismatches(goals.size(), 0);
  tbb::parallel_for(0, int(goals.size()), [&](int a) {
    for (int32_t c = g.size() - 1; c >= 0; --c)
      if (g.passable(c)) mismatches[size_t(a)] += lazy.get(a, c) != full.get(a, c);
  });
  for (size_t a = 0; a < goals.size(); ++a) EXPECT_EQ(mismatches[a], 0) << "agent " << a;
}

// Plain BFS from `goal`, written independently of DistanceTable (the reference).
std::vector<int32_t> reference_bfs(const Grid& g, int32_t goal) {
  std::vector<int32_t> d(size_t(g.size()), DistanceTable::kInf);
  std::vector<int32_t> queue = {goal};
  d[size_t(goal)] = 0;
  for (size_t h = 0; h < queue.size(); ++h)
    for (int32_t v : g.neighbors(queue[h]))
      if (d[size_t(v)] == DistanceTable::kInf) {
        d[size_t(v)] = d[size_t(queue[h])] + 1;
        queue.push_back(v);
      }
  return d;
}

TEST(DistanceTable, SparseMapsIndexTheirTablesByPassableCellAndStayExact) {
  // Mostly wall (as orz900d, where a tenth of the cells pass), with a walled-off pocket at the
  // right: the tables hold passable cells only, blocked and unreachable cells are kInf.
  auto g = testing::grid_from_rows(
      {"@@@@@@@@@@", "@......@.@", "@.@@@@.@.@", "@......@@@", "@@@@@@@@@@"});
  ASSERT_LT(g->num_passable() * 4, g->size() * 3);
  const std::vector<int32_t> goals = {g->id(1, 1), g->id(6, 3), g->id(8, 1)};
  DistanceTable lazy(*g, goals), full(*g, goals);
  EXPECT_TRUE(lazy.indexed());
  full.complete_all();
  for (int a = 0; a < 3; ++a) {
    const auto want = reference_bfs(*g, goals[size_t(a)]);
    for (int32_t c = 0; c < g->size(); ++c) {
      EXPECT_EQ(lazy.get(a, c), want[size_t(c)]) << "agent " << a << " cell " << c;
      EXPECT_EQ(full.get(a, c), want[size_t(c)]) << "agent " << a << " cell " << c;
    }
  }
  EXPECT_EQ(lazy.get(0, g->id(6, 1)), 5);
  EXPECT_EQ(lazy.get(0, g->id(8, 2)), DistanceTable::kInf);  // the pocket
  EXPECT_EQ(lazy.get(0, g->id(0, 0)), DistanceTable::kInf);  // a wall
  // A dense map keeps one entry per cell.
  EXPECT_FALSE(DistanceTable(*testing::grid_from_rows(kRing), {}).indexed());
}

TEST(DistanceTable, SparseGeneratedMapAgreesWithTheReference) {
  const Grid g = generate_random_map(60, 40, 0.45, 3);
  std::vector<int32_t> goals;
  for (int32_t c = 0; c < g.size() && goals.size() < 12; c += 53)
    if (g.passable(c)) goals.push_back(c);
  DistanceTable lazy(g, goals);
  ASSERT_TRUE(lazy.indexed());
  for (size_t a = 0; a < goals.size(); ++a) {
    const auto want = reference_bfs(g, goals[a]);
    int mismatches = 0;
    for (int32_t c = g.size() - 1; c >= 0; --c)
      mismatches += lazy.get(int(a), c) != want[size_t(c)];
    EXPECT_EQ(mismatches, 0) << "agent " << a;
  }
}

}  // namespace
}  // namespace mapfbench
