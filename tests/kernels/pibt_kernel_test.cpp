// The shared PIBT kernel (one step of Okumura et al., AIJ 2022): steps are valid transitions, the
// swap operation passes two agents head-on where plain PIBT pushes one back forever, and
// LaCAM-style constraints are checked for vertex and swap conflicts.
#include "mapfbench/kernels/pibt_kernel.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/validator.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

using testing::grid_from_rows;
using testing::make_instance;

// Runs the kernel step by step with fixed priorities (agent 0 first); true when all arrive.
bool kernel_reaches_goals(const Instance& inst, bool swap, int steps) {
  DistanceTable dist(*inst.grid, inst.goals);
  kernels::PibtKernel kernel(*inst.grid);
  if (swap) kernel.set_swap(inst.goals);
  std::vector<int> order(static_cast<size_t>(inst.num_agents()));
  std::iota(order.begin(), order.end(), 0);
  auto d = [&](int i, int32_t c) { return dist.get(i, c); };
  Config cur = inst.starts;
  Config to(cur.size());
  for (int t = 0; t < steps; ++t) {
    if (cur == inst.goals) return true;
    std::fill(to.begin(), to.end(), kernels::PibtKernel::kUndecided);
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
  kernels::PibtKernel kernel(*grid);
  const Config from{0, 1};
  EXPECT_TRUE(kernel.constraints_consistent(from, Config{1, 2}));
  EXPECT_FALSE(kernel.constraints_consistent(from, Config{1, 0}));  // swap
  EXPECT_FALSE(kernel.constraints_consistent(from, Config{1, 1}));  // vertex
}

}  // namespace
}  // namespace mapfbench
