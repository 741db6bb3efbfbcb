// The generators: deterministic random maps, MovingAI's warehouse maps reproduced cell for cell,
// and random scenarios that satisfy every Instance check with MovingAI's optimal-length column.
#include "mapfbench/harness/generators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/instance.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

std::string map_text(const Grid& g) {
  std::ostringstream out;
  g.write(out);
  return out.str();
}

TEST(RandomMap, ExactObstacleCountAndDeterministic) {
  const Grid a = generate_random_map(32, 32, 0.1, 7);
  EXPECT_EQ(a.width(), 32);
  EXPECT_EQ(a.height(), 32);
  EXPECT_EQ(a.size() - a.num_passable(), 102);  // round(0.1 * 1024)
  EXPECT_EQ(a.name(), "random-32-32-10");
  EXPECT_EQ(map_text(a), map_text(generate_random_map(32, 32, 0.1, 7)));
  EXPECT_NE(map_text(a), map_text(generate_random_map(32, 32, 0.1, 8)));
  EXPECT_EQ(generate_random_map(5, 3, 0.0, 1).num_passable(), 15);
}

TEST(RandomMap, RejectsBadArguments) {
  EXPECT_THROW(generate_random_map(0, 5, 0.1, 1), Error);
  EXPECT_THROW(generate_random_map(5, 5, 1.0, 1), Error);
  EXPECT_THROW(generate_random_map(5, 5, -0.1, 1), Error);
  EXPECT_THROW(generate_random_map(100000, 100000, 0.1, 1), Error);
}

TEST(WarehouseMap, NameRoundTripAndSize) {
  const auto s = WarehouseSpec::from_name("warehouse-20-40-10-2-2");
  EXPECT_EQ(s.shelf_cols, 20);
  EXPECT_EQ(s.shelf_rows, 40);
  EXPECT_EQ(s.shelf_length, 10);
  EXPECT_EQ(s.shelf_width, 2);
  EXPECT_EQ(s.corridor, 2);
  EXPECT_EQ(s.name(), "warehouse-20-40-10-2-2");
  EXPECT_EQ(s.width(), 340);
  EXPECT_EQ(s.height(), 164);
  for (const char* bad : {"warehouse-1-2-3-4", "warehouse-1-2-3-4-0", "random-1-2-3-4-5",
                          "warehouse-1-2-x-4-5", "warehouse-1-2-3-4-5-6"})
    EXPECT_THROW(WarehouseSpec::from_name(bad), Error) << bad;
}

TEST(WarehouseMap, SmallLayoutByHand) {
  WarehouseSpec s;
  s.shelf_cols = 2;
  s.shelf_rows = 2;
  s.shelf_length = 3;
  s.shelf_width = 1;
  s.corridor = 1;
  s.border = 2;
  const Grid g = generate_warehouse_map(s);
  EXPECT_EQ(map_text(g),
            "type octile\nheight 7\nwidth 13\nmap\n"
            "@@@@@@@@@@@@@\n"
            "@...........@\n"
            "@..@@@.@@@..@\n"
            "@...........@\n"
            "@..@@@.@@@..@\n"
            "@...........@\n"
            "@@@@@@@@@@@@@\n");
  // Every free cell is in one component.
  for (int32_t c = 0; c < g.size(); ++c) {
    if (g.passable(c)) {
      EXPECT_EQ(g.component(c), g.largest_component());
    }
  }
}

// MovingAI's maps, compared cell by cell (passable vs blocked; they write 'T' for walls).
class WarehouseReproduction : public ::testing::TestWithParam<std::string> {};

TEST_P(WarehouseReproduction, MatchesMovingAiCellForCell) {
  const std::string dir = testing::bench_dir_or_empty();
  const std::string path = dir + "/maps/" + GetParam() + ".map";
  if (dir.empty() || !std::filesystem::exists(path))
    GTEST_SKIP() << "MovingAI map " << GetParam()
                 << ".map not found (set MAPF_BENCH_DIR or place ../shared/mapf-bench)";
  const Grid ref = Grid::load(path);
  const Grid gen = generate_warehouse_map(WarehouseSpec::from_name(GetParam()));
  ASSERT_EQ(gen.width(), ref.width());
  ASSERT_EQ(gen.height(), ref.height());
  int differing = 0;
  for (int32_t c = 0; c < ref.size(); ++c) differing += gen.passable(c) != ref.passable(c);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(map_text(gen), map_text(ref));
}

std::string test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string n = param.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(MovingAi, WarehouseReproduction,
                         ::testing::Values("warehouse-10-20-10-2-1", "warehouse-20-40-10-2-2"),
                         test_name);

TEST(RandomScenario, DistinctInLargestComponentAndLoadable) {
  // Two components: a 3x3 room (largest) and a single isolated cell.
  auto grid = testing::grid_from_rows({"...@.", "...@@", "...@."});
  const Scenario scen = generate_random_scenario(*grid, 9, 3, "inline.map");
  ASSERT_EQ(scen.entries.size(), 9u);
  std::set<std::pair<int, int>> starts, goals;
  for (const auto& e : scen.entries) {
    EXPECT_EQ(e.map, "inline.map");
    EXPECT_EQ(e.width, 5);
    EXPECT_EQ(e.height, 3);
    EXPECT_LT(e.sx, 3);
    EXPECT_LT(e.gx, 3);
    EXPECT_FALSE(e.sx == e.gx && e.sy == e.gy);
    starts.emplace(e.sx, e.sy);
    goals.emplace(e.gx, e.gy);
    EXPECT_EQ(e.bucket, int(std::floor(e.optimal / 4)));
  }
  EXPECT_EQ(starts.size(), 9u);
  EXPECT_EQ(goals.size(), 9u);
  EXPECT_NO_THROW(Instance::from_scenario(grid, scen, 9));
  EXPECT_THROW(generate_random_scenario(*grid, 10, 3, "inline.map"), Error);
}

TEST(RandomScenario, DeterministicInSeedAndRoundTripsThroughTheFile) {
  const Grid g = generate_random_map(16, 16, 0.2, 1);
  const Scenario a = generate_random_scenario(g, 30, 5, "m.map");
  const Scenario b = generate_random_scenario(g, 30, 5, "m.map");
  const Scenario c = generate_random_scenario(g, 30, 6, "m.map");
  std::ostringstream sa, sb, sc;
  a.write(sa);
  b.write(sb);
  c.write(sc);
  EXPECT_EQ(sa.str(), sb.str());
  EXPECT_NE(sa.str(), sc.str());
  std::istringstream in(sa.str());
  const Scenario back = Scenario::parse(in, "m.scen");
  ASSERT_EQ(back.entries.size(), a.entries.size());
  std::ostringstream again;
  back.write(again);
  EXPECT_EQ(again.str(), sa.str());
}

TEST(OctileDistance, HandComputedNoCornerCutting) {
  auto grid = testing::grid_from_rows({"....", ".@..", "...."});
  // (0,0) -> (3,2): every diagonal touching (1,1) is forbidden, so (1,0), (2,0), then one
  // diagonal to (3,1) and down: 3 + sqrt 2 (with corner cutting it would be 1 + 2 sqrt 2).
  EXPECT_NEAR(octile_distance(*grid, grid->id(0, 0), grid->id(3, 2)), 3 + std::sqrt(2.0), 1e-9);
  // (0,1) -> (1,2) would cut the corner of (1,1): two straight steps instead of sqrt 2.
  EXPECT_NEAR(octile_distance(*grid, grid->id(0, 1), grid->id(1, 2)), 2.0, 1e-9);
  // (0,0) -> (1,2): (0,1) straight, then the corner rule again: 3 straight steps.
  EXPECT_NEAR(octile_distance(*grid, grid->id(0, 0), grid->id(1, 2)), 3.0, 1e-9);
  EXPECT_EQ(octile_distance(*grid, grid->id(2, 2), grid->id(2, 2)), 0.0);
}

TEST(OctileDistance, MatchesMovingAiOptimalColumn) {
  const std::string dir = testing::bench_dir_or_empty();
  const std::string map = dir + "/maps/random-32-32-10.map";
  const std::string scen = dir + "/scen/random-32-32-10-random-1.scen";
  if (dir.empty() || !std::filesystem::exists(map) || !std::filesystem::exists(scen))
    GTEST_SKIP() << "random-32-32-10 benchmark files not found (set MAPF_BENCH_DIR)";
  const Grid g = Grid::load(map);
  const Scenario s = Scenario::load(scen);
  for (size_t i = 0; i < 100 && i < s.entries.size(); ++i) {
    const auto& e = s.entries[i];
    const double d = octile_distance(g, g.id(e.sx, e.sy), g.id(e.gx, e.gy));
    EXPECT_NEAR(d, e.optimal, 1e-6) << "line " << e.line;
    EXPECT_EQ(e.bucket, int(std::floor(d / 4))) << "line " << e.line;
  }
}

}  // namespace
}  // namespace mapfbench
