// The `pibt` planner: small known instances solved and validated, and the swap option letting
// two agents pass head-on where plain PIBT pushes one back forever.
#include <gtest/gtest.h>

#include "mapfbench/harness/run.hpp"
#include "tests/baselines/planner_harness.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

using testing::grid_from_rows;
using testing::make_instance;
using testing::run_planner;
using testing::violation;

TEST(Pibt, CorridorWithSidePocketLetsTwoAgentsPass) {
  // Head-on in a corridor; the pocket above the middle is the only place to step aside. Classic
  // PIBT (the graph is not biconnected, so its reachability guarantee does not apply) always
  // pushes the lower-priority agent past the pocket to the dead end and livelocks there,
  // whatever the seed; with the swap operation the agents pass for every seed.
  Instance inst =
      Instance::load(testing::data_path("corridor.map"), testing::data_path("corridor.scen"), 2);
  int classic_solved = 0;
  for (uint64_t seed = 0; seed < 8; ++seed) {
    auto classic = run_planner("pibt", inst, Budget::seconds(5), {{"max_steps", "200"}}, seed);
    if (classic.result.status == Status::solved) ++classic_solved;
    auto out = run_planner("pibt", inst, Budget::seconds(5), {{"swap", "true"}}, seed);
    ASSERT_EQ(out.result.status, Status::solved) << "seed " << seed << ": " << out.result.message;
    EXPECT_EQ(violation(inst, out.result.solution), "");
  }
  EXPECT_EQ(classic_solved, 0);
}

TEST(Pibt, Empty8x8With20Agents) {
  auto grid = grid_from_rows(std::vector<std::string>(8, "........"));
  Instance inst = testing::random_instance(grid, 20, 7);
  auto out = run_planner("pibt", inst, Budget::seconds(5));
  ASSERT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_EQ(violation(inst, out.result.solution), "");
}

TEST(Pibt, Random32x32With200AgentsFromBenchmark) {
  const std::string dir = bench_dir();
  if (dir.empty()) GTEST_SKIP() << "no ../shared/mapf-bench (set MAPF_BENCH_DIR) to run this";
  Instance inst = Instance::load(dir + "/maps/random-32-32-10.map",
                                 dir + "/scen/random-32-32-10-random-1.scen", 200);
  auto out = run_planner("pibt", inst, Budget::seconds(20));
  ASSERT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_EQ(violation(inst, out.result.solution), "");
}

}  // namespace
}  // namespace mapfbench
