// LaCAM*'s LNS refiner under a count of space-time A* expansions: the pass stops once it has
// spent them (the subset whose searches ran out rolled back), the same way on every call, and
// without a bound it is the published pass.
#include "baselines/lacam/lns_refiner.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "baselines/lacam/lacam_search.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/rng.hpp"
#include "mapfbench/validator.hpp"
#include "tests/baselines/planner_harness.hpp"

namespace mapfbench {
namespace {

using baselines::LnsRefiner;

// A 32x32 grid with 15 % random walls, 120 agents: crowded enough that LaCAM's first solution
// leaves the LNS much to do.
Instance crowded_instance() {
  SplitMix64 rng(9);
  std::vector<std::string> rows(32, std::string(32, '.'));
  for (auto& row : rows)
    for (char& c : row)
      if (rng.below(100) < 15) c = '@';
  return testing::random_instance(testing::grid_from_rows(rows), 120, 9);
}

TEST(LnsRefiner, AnExpansionBoundEndsThePassTheSameWayEveryTime) {
  const Instance inst = crowded_instance();
  auto dist = std::make_shared<DistanceTable>(*inst.grid, inst.goals);
  dist->complete_all();
  baselines::LacamSearch lacam(inst, baselines::LacamOptions{}, 0, dist);
  Observer quiet;
  const PlanResult first = lacam.run(Budget::seconds(60), quiet);
  ASSERT_EQ(first.status, Status::solved) << first.message;
  const std::vector<Path> paths = LnsRefiner::to_paths(inst, first.solution);
  const int64_t soc = sum_of_costs(inst, first.solution);

  LnsRefiner lns(inst, *dist);
  const auto free = lns.refine(paths, 5, 1000, 4, Budget::unlimited());
  const auto unbounded =
      lns.refine(paths, 5, 1000, 4, Budget::unlimited(), std::numeric_limits<int64_t>::max());
  EXPECT_TRUE(free.paths == unbounded.paths);
  EXPECT_EQ(free.expansions, unbounded.expansions);
  ASSERT_GT(free.expansions, 2000) << "the instance must need more than the bound below";
  EXPECT_LT(free.soc, soc);

  const int64_t bound = free.expansions / 4;
  const auto capped = lns.refine(paths, 5, 1000, 4, Budget::unlimited(), bound);
  const auto again = lns.refine(paths, 5, 1000, 4, Budget::unlimited(), bound);
  EXPECT_LE(capped.expansions, bound + 1);  // the search that reached it may expand one more
  EXPECT_LT(capped.iterations, free.iterations);
  EXPECT_LE(capped.soc, soc);
  EXPECT_TRUE(capped.paths == again.paths);
  EXPECT_EQ(capped.expansions, again.expansions);
  EXPECT_FALSE(validate(inst, LnsRefiner::to_solution(capped.paths)));
  // The bound is counted per pass: a pass starts with all of it.
  EXPECT_GT(again.expansions, 0);

  const auto none = lns.refine(paths, 5, 1000, 4, Budget::unlimited(), 0);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_EQ(none.expansions, 0);
  EXPECT_TRUE(none.paths == paths);
}

}  // namespace
}  // namespace mapfbench
