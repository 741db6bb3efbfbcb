// FHHF's refinement stage: the window_lns refiner keeps the joint plan conflict-free and its
// window cost never higher, and fhhf_plus (fhhf with it) solves validly and deterministically.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "mapfbench/metrics.hpp"
#include "planners/fhhf/plan_refiner.hpp"
#include "tests/planners/fhhf/fhhf_test_support.hpp"

namespace mapfbench::fhhf {
namespace {

using testing::random_instance;
using testing::run_fhhf;

std::unique_ptr<PlanRefiner> make_refiner(const std::string& name, const testing::Sets& sets) {
  Params p;
  for (const auto& [k, v] : sets) p.set(k, v);
  auto r = Registry<PlanRefiner>::instance().create(name, p, Context{0, 1});
  p.finish();
  return r;
}

// The window cost the refiner minimises: one per step except waiting on the goal, plus the goal
// distance at offset H.
int64_t window_cost(const StageContext& ctx, const PathTable& paths) {
  int64_t c = 0;
  for (int a = 0; a < paths.agents(); ++a) {
    const auto row = paths.row(a);
    const int32_t g = ctx.goals[size_t(a)];
    for (int k = 0; k < ctx.horizon; ++k)
      if (!(row[size_t(k)] == g && row[size_t(k + 1)] == g)) ++c;
    c += ctx.dist->get(a, row[size_t(ctx.horizon)]);
  }
  return c;
}

// Every move of the joint plan valid under the model (vertex, swap, adjacency).
std::optional<Violation> joint_plan_violation(const Grid& grid, const PathTable& paths) {
  TransitionChecker checker(grid);
  Config from(size_t(paths.agents())), to(size_t(paths.agents()));
  for (int k = 0; k < paths.horizon(); ++k) {
    for (int a = 0; a < paths.agents(); ++a) {
      from[size_t(a)] = paths.row(a)[size_t(k)];
      to[size_t(a)] = paths.row(a)[size_t(k + 1)];
    }
    if (auto v = checker.check(from, to, k)) return v;
  }
  return std::nullopt;
}

struct Window {
  Instance inst;
  DistanceOracle dist;
  PathTable paths;
  StageContext ctx;
  Window(Instance i, int horizon) : inst(std::move(i)), dist(*inst.grid, inst.goals) {
    paths.resize(inst.num_agents(), horizon);
    ctx.grid = inst.grid.get();
    ctx.goals = inst.goals;
    ctx.current = inst.starts;
    ctx.dist = &dist;
    ctx.horizon = horizon;
    ctx.seed = 3;
  }
};

TEST(WindowLns, ImprovesAllWaitingPlansAndKeepsThemConflictFree) {
  for (uint64_t seed : {1u, 2u, 3u, 4u}) {
    Window w(random_instance(24, 24, 0.15, 80, seed), 8);
    // Everyone waits in place: trivially conflict-free and as bad as a window plan gets.
    for (int a = 0; a < w.inst.num_agents(); ++a)
      for (auto& c : w.paths.row(a)) c = w.inst.starts[size_t(a)];
    const int64_t before = window_cost(w.ctx, w.paths);
    auto refiner = make_refiner("window_lns", {{"iterations", "40"}});
    refiner->begin_run(w.inst.num_agents(), 8);
    refiner->refine(w.ctx, w.paths, Budget::unlimited());
    const int64_t after = window_cost(w.ctx, w.paths);
    EXPECT_LT(after, before) << "seed " << seed;
    for (int a = 0; a < w.inst.num_agents(); ++a)
      ASSERT_EQ(w.paths.row(a)[0], w.inst.starts[size_t(a)]) << "row[0] moved, seed " << seed;
    const auto v = joint_plan_violation(*w.inst.grid, w.paths);
    EXPECT_FALSE(v) << v->message << ", seed " << seed;
    EXPECT_GT(refiner->stats()["improved"].get<int64_t>(), 0);
  }
}

TEST(WindowLns, NeverRaisesTheCostOfAnOptimalOrCrowdedPlan) {
  // One agent alone already on its optimal plan: nothing to gain, nothing may change.
  auto grid = mapfbench::testing::grid_from_rows({"......"});
  Window w(mapfbench::testing::make_instance(grid, {{0, 0}}, {{3, 0}}), 5);
  const std::vector<int32_t> best = {0, 1, 2, 3, 3, 3};
  std::copy(best.begin(), best.end(), w.paths.row(0).begin());
  auto refiner = make_refiner("window_lns", {});
  refiner->begin_run(1, 5);
  refiner->refine(w.ctx, w.paths, Budget::unlimited());
  EXPECT_TRUE(std::equal(best.begin(), best.end(), w.paths.row(0).begin()));
  // Crowded random windows refined repeatedly: the cost is monotone from call to call.
  Window c(random_instance(16, 16, 0.1, 90, 9), 6);
  for (int a = 0; a < c.inst.num_agents(); ++a)
    for (auto& cell : c.paths.row(a)) cell = c.inst.starts[size_t(a)];
  auto r = make_refiner("window_lns", {{"iterations", "5"}, {"neighborhood", "3"}});
  r->begin_run(c.inst.num_agents(), 6);
  int64_t last = window_cost(c.ctx, c.paths);
  for (int call = 0; call < 6; ++call) {
    c.ctx.t = call;
    r->refine(c.ctx, c.paths, Budget::unlimited());
    const int64_t now = window_cost(c.ctx, c.paths);
    EXPECT_LE(now, last) << "call " << call;
    last = now;
    ASSERT_FALSE(joint_plan_violation(*c.inst.grid, c.paths));
  }
}

TEST(WindowLns, AnExpiredDeadlineStopsItAndIsReported) {
  Window w(random_instance(16, 16, 0.1, 40, 5), 6);
  for (int a = 0; a < w.inst.num_agents(); ++a)
    for (auto& c : w.paths.row(a)) c = w.inst.starts[size_t(a)];
  const int64_t before = window_cost(w.ctx, w.paths);
  auto refiner = make_refiner("window_lns", {});
  refiner->begin_run(w.inst.num_agents(), 6);
  refiner->refine(w.ctx, w.paths, Budget::milliseconds(-1));
  EXPECT_EQ(window_cost(w.ctx, w.paths), before);
  EXPECT_EQ(refiner->stats()["deadline_hits"].get<int64_t>(), 1);
  EXPECT_EQ(refiner->stats()["iterations"].get<int64_t>(), 0);
}

TEST(WindowLns, UnderAStepLimitItStopsTheReserveBeforeTheDeadline) {
  // A tenth of the step limit is kept for what runs after the refiner: a deadline 2 s away is
  // inside the reserve of a 1000 s limit, outside that of a 1 s limit (no timing involved).
  for (const double limit_ms : {1e6, 1e3}) {
    Window w(random_instance(16, 16, 0.1, 40, 5), 6);
    for (int a = 0; a < w.inst.num_agents(); ++a)
      for (auto& c : w.paths.row(a)) c = w.inst.starts[size_t(a)];
    const int64_t before = window_cost(w.ctx, w.paths);
    auto refiner = make_refiner("window_lns", {});
    refiner->begin_run(w.inst.num_agents(), 6);
    Budget budget = Budget::seconds(2);
    budget.with_step_time_limit(limit_ms);
    refiner->refine(w.ctx, w.paths, budget);
    const auto stats = refiner->stats();
    if (limit_ms > 1e4) {
      EXPECT_EQ(window_cost(w.ctx, w.paths), before);
      EXPECT_EQ(stats["deadline_hits"].get<int64_t>(), 1);
      EXPECT_EQ(stats["iterations"].get<int64_t>(), 0);
    } else {
      EXPECT_LT(window_cost(w.ctx, w.paths), before);
      EXPECT_EQ(stats["deadline_hits"].get<int64_t>(), 0);
      EXPECT_GT(stats["iterations"].get<int64_t>(), 0);
    }
  }
}

TEST(FhhfPlus, SolvesRandomInstancesValidlyAndNoWorseThanFhhf) {
  int64_t soc_fhhf = 0, soc_plus = 0;
  for (uint64_t seed : {21u, 22u, 23u}) {
    const Instance inst = random_instance(32, 32, 0.15, 120, seed);
    const auto base = run_fhhf(inst, {{"horizon", "8"}}, seed);
    const auto plus = run_fhhf(inst, {{"horizon", "8"}}, seed, Budget::seconds(60), "fhhf_plus");
    ASSERT_EQ(plus.result.status, Status::solved) << plus.result.message << " seed " << seed;
    ASSERT_EQ(base.result.status, Status::solved) << base.result.message << " seed " << seed;
    EXPECT_FALSE(plus.violation) << plus.violation->message << " seed " << seed;
    soc_fhhf += sum_of_costs(inst, base.result.solution);
    soc_plus += sum_of_costs(inst, plus.result.solution);
  }
  // Not a per-instance guarantee (a better window can still lead somewhere worse), but over
  // these instances the refinement must pay off.
  EXPECT_LT(soc_plus, soc_fhhf);
}

TEST(FhhfPlus, IsFhhfWithTheRefinerAndTheSameAcrossThreadCounts) {
  const Instance inst = random_instance(48, 48, 0.1, 250, 17);
  auto solve_in = [&](int threads, const char* name, const testing::Sets& sets) {
    PlanResult r;
    tbb::task_arena arena(threads);
    arena.execute([&] { r = run_fhhf(inst, sets, 7, Budget::seconds(60), name).result; });
    return r;
  };
  const PlanResult one = solve_in(1, "fhhf_plus", {{"horizon", "10"}});
  const PlanResult two = solve_in(2, "fhhf_plus", {{"horizon", "10"}});
  // fhhf_plus's defaults, the `lacam_star` guide among them since its per-step work is bounded.
  const PlanResult named = solve_in(2, "fhhf",
                                    {{"horizon", "10"},
                                     {"resolver", "first_then"},
                                     {"refiner", "window_lns"},
                                     {"refiner.iterations", "128"},
                                     {"ramp_horizon", "2"},
                                     {"guide", "lacam_star"}});
  ASSERT_EQ(one.status, Status::solved) << one.message;
  EXPECT_FALSE(validate(inst, one.solution));
  EXPECT_TRUE(one.solution == two.solution) << "fhhf_plus differs between 1 and 2 threads";
  EXPECT_TRUE(one.solution == named.solution) << "fhhf_plus is not fhhf with its defaults";
  EXPECT_GT(one.stats["refiner"]["improved"].get<int64_t>(), 0);
}

TEST(FhhfRamp, PlansTheFirstStepAtTheShortHorizonAndSkipsTheRefinerWhileRamping) {
  const Instance inst = random_instance(40, 40, 0.1, 200, 5);
  const testing::Sets plus = {
      {"horizon", "10"}, {"resolver", "first_then"}, {"refiner", "window_lns"}};
  auto with = [&](testing::Sets sets, const testing::Sets& more) {
    sets.insert(sets.end(), more.begin(), more.end());
    auto out = run_fhhf(inst, sets, 3);
    EXPECT_EQ(out.result.status, Status::solved) << out.result.message;
    EXPECT_FALSE(out.violation);
    return out.result;
  };
  const PlanResult defaults = with(plus, {});
  const PlanResult one = with(plus, {{"ramp_horizon", "1"}});
  const PlanResult off = with(plus, {{"ramp_horizon", "0"}});         // every step plans H
  const PlanResult long_ramp = with(plus, {{"ramp_horizon", "10"}});  // starts at H: no ramp
  const PlanResult ramp = with(plus, {{"ramp_horizon", "2"}});        // H = 2, 4, 8, then 10
  const PlanResult short_h =
      with(plus, {{"horizon", "2"}, {"refiner", "none"}, {"ramp_horizon", "0"}});
  ASSERT_GT(ramp.solution.size(), 4u);
  EXPECT_TRUE(defaults.solution == one.solution) << "ramp_horizon 1 is not the default";
  EXPECT_FALSE(one.solution == ramp.solution);
  EXPECT_TRUE(off.solution == long_ramp.solution) << "a ramp starting at H changed the run";
  EXPECT_FALSE(off.solution == ramp.solution) << "the ramp changed nothing";
  // The first step is the one a 2-step horizon without refinement plans.
  EXPECT_TRUE(ramp.solution[1] == short_h.solution[1]);
  EXPECT_FALSE(ramp.solution[1] == off.solution[1]);
  // Three ramp steps (H = 2, 4, 8) without the refiner; from then on it runs as before.
  const auto calls = [](const PlanResult& r) { return r.stats["refiner"]["calls"].get<int64_t>(); };
  const int64_t steps_ramp = ramp.stats["steps"].get<int64_t>();
  EXPECT_LE(calls(ramp), steps_ramp - 3);
  EXPECT_GT(calls(ramp), 0);
  EXPECT_GE(calls(off), 1);
}

TEST(FhhfRamp, IsTheSameAcrossThreadCountsAndAcrossResets) {
  const Instance inst = random_instance(40, 40, 0.1, 200, 9);
  auto solve_in = [&](int threads) {
    PlanResult r;
    tbb::task_arena arena(threads);
    arena.execute([&] {
      auto planner = testing::make_fhhf({{"horizon", "12"}}, 4, "fhhf_plus");
      Observer obs;
      const PlanResult first = planner->solve(inst, Budget::seconds(60), obs);
      r = planner->solve(inst, Budget::seconds(60), obs);  // reset() restarts the ramp
      EXPECT_TRUE(first.solution == r.solution) << "a second solve differs";
    });
    return r;
  };
  const PlanResult one = solve_in(1);
  const PlanResult two = solve_in(2);
  ASSERT_EQ(one.status, Status::solved) << one.message;
  EXPECT_FALSE(validate(inst, one.solution));
  EXPECT_TRUE(one.solution == two.solution) << "the ramp differs between 1 and 2 threads";
}

TEST(FhhfPlus, DoesNotStallWhereKeepingAgentsHomeDid) {
  // random-64-64-10, scenario 2, N = 500, H = 10: a refiner that kept resting agents on their
  // goals against the window cost blocked the agents the congestion module had released them
  // for, until the step limit. Now solved in about 110 steps.
  const std::string dir = mapfbench::testing::bench_dir_or_empty();
  if (dir.empty()) GTEST_SKIP() << "benchmark data not found (set MAPF_BENCH_DIR)";
  const Instance inst = Instance::load(dir + "/maps/random-64-64-10.map",
                                       dir + "/scen/random-64-64-10-random-2.scen", 500);
  const auto out = run_fhhf(inst, {{"horizon", "10"}, {"max_steps", "1000"}}, 0,
                            Budget::seconds(120), "fhhf_plus");
  ASSERT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_FALSE(out.violation) << out.violation->message;
}

}  // namespace
}  // namespace mapfbench::fhhf
