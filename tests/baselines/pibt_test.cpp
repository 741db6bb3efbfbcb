// PIBT: small known instances solved and validated, the kernel's invariants, and the
// swap option letting two agents pass head-on where plain PIBT pushes one back forever.
#include <gtest/gtest.h>

#include <numeric>

#include "baselines/pibt/pibt_kernel.hpp"
#include "mapfbench/distance_table.hpp"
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

// Runs the kernel step by step with fixed priorities (agent 0 first); true when all arrive.
bool kernel_reaches_goals(const Instance& inst, bool swap, int steps) {
  DistanceTable dist(*inst.grid, inst.goals);
  baselines::PibtKernel kernel(*inst.grid);
  if (swap) kernel.set_swap(inst.goals);
  std::vector<int> order(static_cast<size_t>(inst.num_agents()));
  std::iota(order.begin(), order.end(), 0);
  auto d = [&](int i, int32_t c) { return dist.get(i, c); };
  Config cur = inst.starts;
  Config to(cur.size());
  for (int t = 0; t < steps; ++t) {
    if (cur == inst.goals) return true;
    std::fill(to.begin(), to.end(), baselines::PibtKernel::kUndecided);
    EXPECT_TRUE(kernel.step(cur, to, order, d, 1, t));
    // Each transition on its own is checked with the validator's rules.
    TransitionChecker check(*inst.grid);
    EXPECT_FALSE(check.check(cur, to, t).has_value());
    cur = to;
  }
  return cur == inst.goals;
}

TEST(PibtKernel, SwapOperationPassesHeadOnInCorridorWithBranch) {
  // Agent 0 (higher priority) must go right, agent 1 left; the only branching cell is the
  // junction at x=1. Plain PIBT with fixed priorities keeps pushing agent 1 back; with swap
  // agent 0 backs into the branch and pulls agent 1 through.
  auto grid = grid_from_rows({"@.@@@", "....."});
  Instance inst = make_instance(grid, {{2, 1}, {3, 1}}, {{4, 1}, {0, 1}});
  EXPECT_FALSE(kernel_reaches_goals(inst, false, 30));
  EXPECT_TRUE(kernel_reaches_goals(inst, true, 30));
}

TEST(PibtKernel, ConstraintsConsistencyDetectsVertexAndSwapConflicts) {
  auto grid = grid_from_rows({"...."});
  baselines::PibtKernel kernel(*grid);
  const Config from{0, 1};
  EXPECT_TRUE(kernel.constraints_consistent(from, Config{1, 2}));
  EXPECT_FALSE(kernel.constraints_consistent(from, Config{1, 0}));  // swap
  EXPECT_FALSE(kernel.constraints_consistent(from, Config{1, 1}));  // vertex
}

}  // namespace
}  // namespace mapfbench
