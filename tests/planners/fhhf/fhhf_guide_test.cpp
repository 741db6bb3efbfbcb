// FHHF's guide (plan_guide.hpp): the `lacam` / `lacam_star` guides give conflict-free windows of
// a whole plan, fhhf with a guide solves validly and the same at any thread count, a guide that
// does not fit its node budget is absent (the run is the one without it), and on a crowded small
// map the guide's plan past the window beats the window.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "mapfbench/metrics.hpp"
#include "planners/fhhf/plan_guide.hpp"
#include "tests/planners/fhhf/fhhf_test_support.hpp"

namespace mapfbench::fhhf {
namespace {

using testing::random_instance;
using testing::run_fhhf;

std::unique_ptr<PlanGuide> make_guide(const std::string& name, const testing::Sets& sets) {
  Params p;
  for (const auto& [k, v] : sets) p.set(k, v);
  auto g = Registry<PlanGuide>::instance().create(name, p, Context{0, 1});
  p.finish();
  return g;
}

TEST(PlanGuide, NoneLeavesEveryStepToTheStages) {
  const Instance inst = random_instance(16, 16, 0.1, 20, 1);
  DistanceOracle dist(*inst.grid, inst.goals);
  PathTable paths;
  paths.resize(inst.num_agents(), 5);
  StageContext ctx{inst.grid.get(), inst.goals, inst.starts, &dist, {}, 5, 0, 0, nullptr};
  auto guide = make_guide("none", {});
  guide->begin_run(inst);
  EXPECT_FALSE(guide->window(ctx, paths, Budget::unlimited()));
}

// The window is the guide's plan from C_t: row 0 the current cells, every move valid and
// conflict-free; following it step by step keeps the same guide (one search in all).
TEST(LacamGuide, GivesConflictFreeWindowsOfOnePlanWhileFollowed) {
  for (const char* name : {"lacam", "lacam_star"}) {
    const Instance inst = random_instance(24, 24, 0.15, 80, 4);
    DistanceOracle dist(*inst.grid, inst.goals);
    const int h = 6;
    PathTable paths;
    paths.resize(inst.num_agents(), h);
    auto guide = make_guide(name, {{"max_nodes", "5000"}});
    guide->begin_run(inst);
    TransitionChecker checker(*inst.grid);
    Config current = inst.starts, from(current.size()), to(current.size());
    int t = 0;
    for (; t < 200 && current != inst.goals; ++t) {
      StageContext ctx{inst.grid.get(), inst.goals, current, &dist, {}, h, t, 0, nullptr};
      ASSERT_TRUE(guide->window(ctx, paths, Budget::unlimited())) << name << " t " << t;
      for (int a = 0; a < inst.num_agents(); ++a)
        ASSERT_EQ(paths.row(a)[0], current[size_t(a)]) << name;
      for (int k = 0; k < h; ++k) {
        for (int a = 0; a < inst.num_agents(); ++a) {
          from[size_t(a)] = paths.row(a)[size_t(k)];
          to[size_t(a)] = paths.row(a)[size_t(k + 1)];
        }
        const auto v = checker.check(from, to, k);
        ASSERT_FALSE(v) << name << " t " << t << ": " << v->message;
      }
      for (int a = 0; a < inst.num_agents(); ++a) current[size_t(a)] = paths.row(a)[1];
    }
    EXPECT_EQ(current, inst.goals) << name;
    const Json s = guide->stats();
    EXPECT_EQ(s["searches"].get<int64_t>(), 1) << name;
    EXPECT_EQ(s["abandoned"].get<int64_t>(), 0) << name;
    EXPECT_EQ(s["guided_steps"].get<int64_t>(), t) << name;
  }
}

TEST(FhhfGuide, SolvesValidlyAndTheSameAtOneAndTwoThreads) {
  const Instance inst = random_instance(24, 24, 0.1, 120, 9);
  auto solve_in = [&](int threads) {
    PlanResult r;
    tbb::task_arena arena(threads);
    arena.execute([&] {
      r = run_fhhf(inst, {{"horizon", "10"}, {"guide", "lacam_star"}, {"guide.max_nodes", "500"}},
                   5, Budget::seconds(60), "fhhf_plus")
              .result;
    });
    return r;
  };
  const PlanResult one = solve_in(1);
  const PlanResult two = solve_in(2);
  ASSERT_EQ(one.status, Status::solved) << one.message;
  EXPECT_FALSE(validate(inst, one.solution));
  EXPECT_TRUE(one.solution == two.solution) << "the guided run differs between 1 and 2 threads";
  EXPECT_GT(one.stats["guided_steps"].get<int64_t>(), 0);
  EXPECT_GT(one.stats["guide"]["lns_rounds"].get<int64_t>(), 0);
}

// One search iteration finds no plan for 150 agents: the guide is absent, retried after its
// back-off, and the run is exactly the run without a guide.
TEST(FhhfGuide, AGuideThatDoesNotFitItsNodeBudgetIsAbsent) {
  const Instance inst = random_instance(32, 32, 0.1, 150, 2);
  const auto without = run_fhhf(inst, {{"horizon", "10"}}, 1, Budget::seconds(60), "fhhf_plus");
  const auto with =
      run_fhhf(inst, {{"horizon", "10"}, {"guide", "lacam_star"}, {"guide.max_nodes", "1"}}, 1,
               Budget::seconds(60), "fhhf_plus");
  ASSERT_EQ(with.result.status, Status::solved) << with.result.message;
  EXPECT_FALSE(with.violation);
  EXPECT_TRUE(with.result.solution == without.result.solution);
  EXPECT_EQ(with.result.stats["guided_steps"].get<int64_t>(), 0);
  const Json g = with.result.stats["guide"];
  EXPECT_GE(g["searches_failed"].get<int64_t>(), 1);
  EXPECT_EQ(g["searches"].get<int64_t>(), g["searches_failed"].get<int64_t>());
  // Back-off 8, 16, 32, ...: a handful of searches over the run, not one per step.
  EXPECT_LT(g["searches"].get<int64_t>(), with.result.stats["steps"].get<int64_t>() / 4);
}

// A crowd on a small map (a third of the cells taken) and a short window: the agents' detours and
// departures from reached goals that the window cannot see cost more than the guide's plan.
TEST(FhhfGuide, BeatsTheWindowInACrowd) {
  int64_t soc_window = 0, soc_guided = 0;
  for (uint64_t seed : {31u, 32u, 33u}) {
    const Instance inst = random_instance(16, 16, 0.1, 75, seed);
    const auto window = run_fhhf(inst, {{"horizon", "5"}}, seed, Budget::seconds(60), "fhhf_plus");
    const auto guided = run_fhhf(inst, {{"horizon", "5"}, {"guide", "lacam_star"}}, seed,
                                 Budget::seconds(60), "fhhf_plus");
    ASSERT_EQ(window.result.status, Status::solved) << window.result.message;
    ASSERT_EQ(guided.result.status, Status::solved) << guided.result.message;
    EXPECT_FALSE(guided.violation) << guided.violation->message;
    EXPECT_GT(guided.result.stats["guided_steps"].get<int64_t>(), 0);
    const int64_t w = sum_of_costs(inst, window.result.solution);
    const int64_t g = sum_of_costs(inst, guided.result.solution);
    EXPECT_LT(g, w) << "seed " << seed;
    soc_window += w;
    soc_guided += g;
  }
  EXPECT_LT(soc_guided, soc_window);
}

}  // namespace
}  // namespace mapfbench::fhhf
