// Instance construction: every scenario-against-map check the planners rely on, each with the
// exact message (file and line of the offending scenario line).
#include "mapfbench/instance.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mapfbench/error.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

// The corridor map: a 7-cell corridor in row 1 with a pocket at (3,0).
std::shared_ptr<const Grid> corridor() {
  return std::make_shared<const Grid>(Grid::load(testing::data_path("corridor.map")));
}

std::string instance_error(std::shared_ptr<const Grid> grid, const std::string& lines, int agents) {
  std::istringstream in("version 1\n" + lines);
  try {
    // Parsing already refuses a coordinate outside the size the line names.
    Instance::from_scenario(grid, Scenario::parse(in, "s.scen"), agents);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Instance, LoadsTheFirstNAgents) {
  const Instance inst =
      Instance::load(testing::data_path("corridor.map"), testing::data_path("corridor.scen"), 1);
  ASSERT_EQ(inst.num_agents(), 1);
  EXPECT_EQ(inst.starts[0], inst.grid->id(0, 1));
  EXPECT_EQ(inst.goals[0], inst.grid->id(6, 1));
  EXPECT_EQ(inst.map_path, testing::data_path("corridor.map"));
  EXPECT_EQ(inst.scen_path, testing::data_path("corridor.scen"));
}

TEST(Instance, AgentCountErrors) {
  const auto g = corridor();
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t1\t6\t1\t6\n", 2),
            "s.scen: 2 agents requested but the scenario has only 1");
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t1\t6\t1\t6\n", 0),
            "s.scen: number of agents must be positive, got 0");
}

TEST(Instance, MapSizeDiffers) {
  EXPECT_EQ(instance_error(corridor(), "0\tc.map\t8\t3\t0\t1\t6\t1\t6\n", 1),
            "s.scen:2: scenario map size 8x3 differs from the map's 7x3");
}

TEST(Instance, StartOrGoalBlockedOrOutside) {
  const auto g = corridor();
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t0\t6\t1\t6\n", 1),
            "s.scen:2: agent 0 start (0,0) is on a blocked cell");
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t1\t6\t2\t6\n", 1),
            "s.scen:2: agent 0 goal (6,2) is on a blocked cell");
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t1\t6\t1\t6\n0\tc.map\t7\t3\t7\t1\t1\t1\t6\n", 2),
            "s.scen:3: start (7,1) is outside the 7x3 map this line names");
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t1\t6\t-1\t6\n", 1),
            "s.scen:2: goal y -1 is out of range (expects an int >= 0)");
}

TEST(Instance, DuplicateStartOrGoal) {
  const auto g = corridor();
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t1\t6\t1\t6\n0\tc.map\t7\t3\t0\t1\t5\t1\t5\n", 2),
            "s.scen:3: agents 0 and 1 have the same start");
  EXPECT_EQ(instance_error(g, "0\tc.map\t7\t3\t0\t1\t6\t1\t6\n0\tc.map\t7\t3\t1\t1\t6\t1\t5\n", 2),
            "s.scen:3: agents 0 and 1 have the same goal");
}

TEST(Instance, UnreachableGoal) {
  const auto g = testing::grid_from_rows({"..@.."});
  EXPECT_EQ(instance_error(g, "0\tm.map\t5\t1\t0\t0\t1\t0\t1\n0\tm.map\t5\t1\t1\t0\t4\t0\t3\n", 2),
            "s.scen:3: agent 1: goal is unreachable from its start");
}

TEST(Instance, OnlyTheFirstNLinesAreChecked) {
  // Line 3 is bad, but an instance of one agent never looks at it (MovingAI's convention).
  EXPECT_EQ(instance_error(corridor(),
                           "0\tc.map\t7\t3\t0\t1\t6\t1\t6\n0\tc.map\t7\t3\t0\t0\t6\t1\t6\n", 1),
            "no error");
}

TEST(Instance, MissingMapFile) {
  try {
    Instance::load("/nonexistent/m.map", testing::data_path("corridor.scen"), 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/m.map: cannot open map file");
  }
}

}  // namespace
}  // namespace mapfbench
