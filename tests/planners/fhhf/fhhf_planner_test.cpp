// FHHF end to end: valid solutions, every component combination, failure reported honestly,
// determinism across thread counts.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <optional>

#include "tests/planners/fhhf/fhhf_test_support.hpp"

namespace mapfbench::fhhf {
namespace {

using testing::random_instance;
using testing::run_fhhf;
using testing::Sets;

TEST(FhhfPlanner, SolvesRandomInstancesWithValidSolutions) {
  for (uint64_t seed : {11u, 12u, 13u}) {
    const Instance inst = random_instance(32, 32, 0.15, 60, seed);
    for (const char* h : {"1", "5", "10"}) {
      const auto out = run_fhhf(inst, {{"horizon", h}}, seed);
      ASSERT_EQ(out.result.status, Status::solved) << out.result.message << " seed " << seed;
      EXPECT_FALSE(out.violation) << out.violation->message;
    }
  }
}

TEST(FhhfPlanner, EveryComponentCombinationSolvesASmallInstance) {
  const Instance inst = random_instance(20, 20, 0.1, 25, 5);
  for (const char* individual : {"balanced_greedy", "spacetime_astar"})
    for (const char* grouper : {"reachability", "conflict_components", "single_group"})
      for (const char* resolver : {"pibt", "prioritized", "first_then"})
        for (const char* congestion : {"enlarge", "none"}) {
          const Sets sets = {
              {"horizon", "4"},     {"individual", individual}, {"detector", "spatial_hash"},
              {"grouper", grouper}, {"resolver", resolver},     {"congestion", congestion}};
          const auto out = run_fhhf(inst, sets, 3);
          const std::string what =
              std::string(individual) + "/" + grouper + "/" + resolver + "/" + congestion;
          ASSERT_EQ(out.result.status, Status::solved) << what << ": " << out.result.message;
          EXPECT_FALSE(out.violation) << what << ": " << out.violation->message;
        }
}

TEST(FhhfPlanner, NestedParametersReachTheirComponents) {
  const Instance inst = random_instance(20, 20, 0.1, 20, 9);
  const auto out = run_fhhf(inst, {{"congestion", "enlarge"},
                                   {"congestion.max_rounds", "1"},
                                   {"congestion.radius", "3"},
                                   {"resolver", "prioritized"},
                                   {"resolver.planner", "balanced_greedy"},
                                   {"individual.max_expansions", "100"},
                                   {"individual", "spacetime_astar"}});
  EXPECT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_THROW(testing::make_fhhf({{"congestion.no_such_key", "1"}}), Error);
  EXPECT_THROW(testing::make_fhhf({{"grouper", "no_such_grouper"}}), Error);
  EXPECT_THROW(testing::make_fhhf({{"horizon", "0"}}), Error);
}

TEST(FhhfPlanner, UnfinishableRunSaysFailedNeverInvalid) {
  // Two agents that must swap in a dead-end corridor: impossible. The run must end failed at
  // the step limit with every executed step valid.
  auto grid = mapfbench::testing::grid_from_rows({"....."});
  const Instance inst = mapfbench::testing::make_instance(grid, {{0, 0}, {4, 0}}, {{4, 0}, {0, 0}});
  const auto out = run_fhhf(inst, {{"max_steps", "200"}, {"horizon", "3"}});
  EXPECT_EQ(out.result.status, Status::failed);
  EXPECT_EQ(out.result.solution.size(), 201u);
  TransitionChecker checker(*grid);
  for (size_t t = 0; t + 1 < out.result.solution.size(); ++t)
    ASSERT_FALSE(checker.check(out.result.solution[t], out.result.solution[t + 1], int(t)));
}

TEST(FhhfPlanner, SameSolutionForOneAndTwoThreads) {
  // 300 agents on a generated 64x64 map (always available), H = 10, default components.
  const Instance inst = random_instance(64, 64, 0.1, 300, 42);
  auto solve_in = [&](int threads) {
    PlanResult r;
    tbb::task_arena arena(threads);
    arena.execute([&] { r = run_fhhf(inst, {{"horizon", "10"}}, 7).result; });
    return r;
  };
  const PlanResult one = solve_in(1);
  const PlanResult two = solve_in(2);
  ASSERT_EQ(one.status, Status::solved) << one.message;
  ASSERT_EQ(two.status, Status::solved) << two.message;
  EXPECT_FALSE(validate(inst, one.solution));
  EXPECT_TRUE(one.solution == two.solution) << "solutions differ between 1 and 2 threads";
}

TEST(FhhfPlanner, SameSolutionAcrossThreadsOnTheBenchmarkWarehouse) {
  const std::string dir = mapfbench::testing::bench_dir_or_empty();
  if (dir.empty()) GTEST_SKIP() << "benchmark data not found (set MAPF_BENCH_DIR)";
  const Instance inst = Instance::load(dir + "/maps/warehouse-20-40-10-2-2.map",
                                       dir + "/scen/warehouse-20-40-10-2-2-random-1.scen", 300);
  auto solve_in = [&](int threads) {
    PlanResult r;
    tbb::task_arena arena(threads);
    arena.execute([&] { r = run_fhhf(inst, {{"horizon", "5"}}, 1).result; });
    return r;
  };
  const PlanResult one = solve_in(1);
  const PlanResult two = solve_in(2);
  ASSERT_EQ(one.status, Status::solved) << one.message;
  EXPECT_FALSE(validate(inst, one.solution));
  EXPECT_TRUE(one.solution == two.solution) << "solutions differ between 1 and 2 threads";
}

TEST(FhhfPlanner, PercolatedConflictsTakeOnePibtStepAroundTheCommitted) {
  // A dense instance (150 agents on 32x32) with the threshold lowered so that most steps count
  // as percolated: no giant group is formed (no groups at all on those steps), each such step is
  // one PIBT step around the committed agents, the solution is valid and the same at 1 and 2
  // threads.
  const Instance inst = random_instance(32, 32, 0.1, 150, 5);
  auto solve_in = [&](int threads) {
    PlanResult r;
    tbb::task_arena arena(threads);
    arena.execute([&] { r = run_fhhf(inst, {{"dense_agents", "10"}}, 3).result; });
    return r;
  };
  const PlanResult one = solve_in(1);
  const PlanResult two = solve_in(2);
  ASSERT_EQ(one.status, Status::solved) << one.message;
  EXPECT_FALSE(validate(inst, one.solution));
  EXPECT_TRUE(one.solution == two.solution) << "solutions differ between 1 and 2 threads";
  const Json& stats = one.stats;
  EXPECT_GT(stats["dense_steps"].get<int>(), 0) << stats.dump();
  EXPECT_LE(stats["dense_unconstrained_steps"].get<int>(), stats["dense_steps"].get<int>());
  // Off (0), the same instance goes through grouping on every step.
  const auto off = run_fhhf(inst, {{"dense_agents", "0"}}, 3);
  EXPECT_EQ(off.result.stats["dense_steps"].get<int>(), 0);
  EXPECT_EQ(stats["dense_skipped_steps"].get<int>(), 0);  // dense_recheck 1: every step checks
}

TEST(FhhfPlanner, DenseRecheckSkipsTheStagesBetweenChecks) {
  // With dense_recheck 4, each percolated step is followed by three steps of one PIBT step over
  // everyone without stages 1-5 (unless the run ends first); still valid and the same at 1 and
  // 2 threads.
  const Instance inst = random_instance(32, 32, 0.1, 150, 5);
  auto solve_in = [&](int threads) {
    PlanResult r;
    tbb::task_arena arena(threads);
    arena.execute([&] {
      r = run_fhhf(inst, {{"dense_agents", "10"}, {"dense_recheck", "4"}}, 3).result;
    });
    return r;
  };
  const PlanResult one = solve_in(1);
  const PlanResult two = solve_in(2);
  ASSERT_EQ(one.status, Status::solved) << one.message;
  EXPECT_FALSE(validate(inst, one.solution));
  EXPECT_TRUE(one.solution == two.solution) << "solutions differ between 1 and 2 threads";
  const int dense = one.stats["dense_steps"].get<int>();
  const int skipped = one.stats["dense_skipped_steps"].get<int>();
  EXPECT_GT(dense, 0) << one.stats.dump();
  EXPECT_GT(skipped, 0);
  EXPECT_LE(skipped, 3 * dense);
  EXPECT_GE(skipped, 3 * (dense - 1));
}

TEST(FhhfPlanner, StepTimeLimitFallsBackInTimeAndCountsIt) {
  // A step limit no stage can meet: every step after stage 1 is the fallback's, counted in
  // deadline_fallbacks; the solution stays valid. Without a limit nothing depends on the clock:
  // no deadline fallback at all.
  const Instance inst = random_instance(32, 32, 0.1, 40, 9);
  const auto rushed = run_fhhf(inst, {}, 1, Budget::seconds(60).with_step_time_limit(1e-6));
  ASSERT_EQ(rushed.result.status, Status::solved) << rushed.result.message;
  EXPECT_FALSE(rushed.violation) << rushed.violation->message;
  const Json& stats = rushed.result.stats;
  EXPECT_EQ(stats["deadline_fallbacks"].get<int>(),
            stats["steps"].get<int>() - stats["fallback_held_steps"].get<int>())
      << stats.dump();
  // The fallback ran out of time too: distances it did not know were estimated (and the
  // agents first in priority order still got exact ones, so the run was solved).
  EXPECT_GT(stats["fallback_estimates"].get<int64_t>(), 0) << stats.dump();
  const auto free_run = run_fhhf(inst, {}, 1);
  ASSERT_EQ(free_run.result.status, Status::solved) << free_run.result.message;
  EXPECT_EQ(free_run.result.stats["deadline_fallbacks"].get<int>(), 0);
  EXPECT_EQ(free_run.result.stats["fallback_estimates"].get<int64_t>(), 0);
}

TEST(FhhfPlanner, StepTimeLimitCutsTheFirstStageShort) {
  // Agents with far goals on a large open map: stage 1 of the first step is every agent's first
  // distance search. Under a limit already over when the stage starts, the stage stops at its
  // first clock check instead of searching for everyone, and the step is the fallback's, which
  // searches only for the agents first in priority order (the others' distances estimated).
  const Instance inst = random_instance(160, 160, 0.05, 320, 3);
  auto first_step = [&](std::optional<double> limit) {
    auto planner = testing::make_fhhf({{"stall_steps", "0"}});
    planner->reset(inst);
    Budget budget = Budget::seconds(60);
    if (limit) budget.with_step_time_limit(*limit);
    budget.begin_step(Clock::now());
    const Config next = planner->step(budget);
    EXPECT_FALSE(TransitionChecker(*inst.grid).check(inst.starts, next, 0).has_value());
    return planner->stats();
  };
  const Json rushed = first_step(1e-6), free_run = first_step(std::nullopt);
  EXPECT_EQ(rushed["deadline_fallbacks"].get<int>(), 1);
  EXPECT_EQ(free_run["deadline_fallbacks"].get<int>(), 0);
  EXPECT_LT(rushed["distance_expansions"].get<int64_t>() * 4,
            free_run["distance_expansions"].get<int64_t>())
      << rushed.dump() << free_run.dump();
}

}  // namespace
}  // namespace mapfbench::fhhf
