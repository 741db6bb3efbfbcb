// FHHF's guide (plan_guide.hpp): the `lacam` / `lacam_star` guides give conflict-free windows of
// a whole plan, fhhf with a guide solves validly and the same at any thread count, a guide that
// does not fit its node budget is absent (the run is the one without it), and on a crowded small
// map the guide's plan past the window beats the window.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "mapfbench/metrics.hpp"
#include "planners/fhhf/plan_guide.hpp"
#include "tests/planners/fhhf/fhhf_test_support.hpp"

namespace mapfbench::fhhf {
namespace {

using testing::make_fhhf;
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
// conflict-free; following it step by step keeps the same guide (one search in all). The
// one-step search (search_steps = 0): the guide alone, without the planner's windows.
TEST(LacamGuide, GivesConflictFreeWindowsOfOnePlanWhileFollowed) {
  for (const char* name : {"lacam", "lacam_star"}) {
    const Instance inst = random_instance(24, 24, 0.15, 80, 4);
    DistanceOracle dist(*inst.grid, inst.goals);
    const int h = 6;
    PathTable paths;
    paths.resize(inst.num_agents(), h);
    auto guide = make_guide(name, {{"max_nodes", "5000"}, {"search_steps", "0"}});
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
  // The search was spread (the default): the steps of its kept window, then the guide; every
  // kept step was the kept window's (none dropped), and both are the planner's guided steps.
  const Json g = one.stats["guide"];
  EXPECT_EQ(g["searches"].get<int64_t>(), 1);
  EXPECT_EQ(g["searches_dropped"].get<int64_t>(), 0);
  EXPECT_EQ(g["kept_steps"].get<int64_t>(), 3);  // search_steps 4: the first share on step t0
  EXPECT_GT(g["guided_steps"].get<int64_t>(), 0);
  EXPECT_EQ(one.stats["guided_steps"].get<int64_t>(),
            g["kept_steps"].get<int64_t>() + g["guided_steps"].get<int64_t>());
  EXPECT_EQ(g.dump(), two.stats["guide"].dump());
}

// The spread search alone (the planner's part played by the test): on step 0 the stages' window
// is handed over (a stretch of LaCAM's solution); steps 1-5 get exactly that window back, from
// where they stand; on step 6, where it ends, the search's plan takes over and brings everyone
// home. 120 nodes over 6 steps, 20 a step: LaCAM's first solution needs more than one share.
TEST(LacamGuide, SpreadSearchKeepsTheWindowThenItsPlanTakesOver) {
  const Instance inst = random_instance(24, 24, 0.15, 80, 4);
  Params lp;
  auto lacam = Registry<Planner>::instance().create("lacam", lp, Context{0, 1});
  lp.finish();
  Observer obs;
  const PlanResult first = lacam->solve(inst, Budget::unlimited(), obs);
  ASSERT_EQ(first.status, Status::solved);
  const int h = 6;
  ASSERT_GT(first.solution.size(), size_t(h) + 1);
  DistanceOracle dist(*inst.grid, inst.goals);
  PathTable window, paths;
  window.resize(inst.num_agents(), h);
  paths.resize(inst.num_agents(), h);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int k = 0; k <= h; ++k) window.row(a)[size_t(k)] = first.solution[size_t(k)][size_t(a)];
  auto guide = make_guide("lacam", {{"max_nodes", "120"}, {"search_steps", "-1"}});
  guide->begin_run(inst);
  TransitionChecker checker(*inst.grid);
  Config current = inst.starts, from(current.size()), to(current.size());
  auto ctx_at = [&](int t) {
    return StageContext{inst.grid.get(), inst.goals, current, &dist, {}, h, t, 0, nullptr};
  };
  ASSERT_FALSE(guide->window(ctx_at(0), paths, Budget::unlimited()));  // the stages' step
  guide->planned(ctx_at(0), window, Budget::unlimited());
  current = first.solution[1];
  int t = 1;
  for (; t < h; ++t) {
    ASSERT_TRUE(guide->window(ctx_at(t), paths, Budget::unlimited())) << "t " << t;
    for (int a = 0; a < inst.num_agents(); ++a)
      for (int k = 0; k <= h; ++k)
        ASSERT_EQ(paths.row(a)[size_t(k)], window.row(a)[size_t(std::min(t + k, h))])
            << "t " << t << " agent " << a << " offset " << k;
    for (int a = 0; a < inst.num_agents(); ++a) current[size_t(a)] = paths.row(a)[1];
  }
  EXPECT_EQ(guide->stats()["kept_steps"].get<int64_t>(), h - 1);
  EXPECT_EQ(guide->stats()["guided_steps"].get<int64_t>(), 0);
  for (; t < 400 && current != inst.goals; ++t) {
    ASSERT_TRUE(guide->window(ctx_at(t), paths, Budget::unlimited())) << "t " << t;
    for (int a = 0; a < inst.num_agents(); ++a) ASSERT_EQ(paths.row(a)[0], current[size_t(a)]);
    for (int k = 0; k < h; ++k) {
      for (int a = 0; a < inst.num_agents(); ++a) {
        from[size_t(a)] = paths.row(a)[size_t(k)];
        to[size_t(a)] = paths.row(a)[size_t(k + 1)];
      }
      const auto v = checker.check(from, to, k);
      ASSERT_FALSE(v) << "t " << t << ": " << v->message;
    }
    for (int a = 0; a < inst.num_agents(); ++a) current[size_t(a)] = paths.row(a)[1];
  }
  EXPECT_EQ(current, inst.goals);
  const Json s = guide->stats();
  EXPECT_EQ(s["searches"].get<int64_t>(), 1);
  EXPECT_EQ(s["searches_failed"].get<int64_t>(), 0);
  EXPECT_EQ(s["searches_dropped"].get<int64_t>(), 0);
  EXPECT_EQ(s["guided_steps"].get<int64_t>(), t - h);
  EXPECT_GT(s["search_nodes"].get<int64_t>(), 20) << "the search fitted one step's share";
  EXPECT_LE(s["search_nodes"].get<int64_t>(), 120);
}

// Shares the deadline cut (here a deadline already passed: no node at all) and no plan where the
// stretch ends: the search is tried again at once over twice the steps, 2 -> 4 -> 8; at
// max_search_steps it fails and the back-off starts.
TEST(LacamGuide, ASearchTheDeadlineCutIsRetriedOverTwiceTheSteps) {
  const Instance inst = random_instance(16, 16, 0.1, 20, 7);
  DistanceOracle dist(*inst.grid, inst.goals);
  const int h = 10;
  PathTable paths;
  paths.resize(inst.num_agents(), h);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int k = 0; k <= h; ++k) paths.row(a)[size_t(k)] = inst.starts[size_t(a)];  // all wait
  auto guide = make_guide("lacam", {{"search_steps", "2"}, {"max_search_steps", "8"}});
  guide->begin_run(inst);
  Budget late = Budget::unlimited();
  late.with_deadline(Clock::now() - std::chrono::seconds(1));
  StageContext ctx{inst.grid.get(), inst.goals, inst.starts, &dist, {}, h, 0, 0, nullptr};
  PathTable out;
  out.resize(inst.num_agents(), h);
  std::vector<int> spans;
  for (int t = 0; t < 40; ++t) {
    ctx.t = t;
    if (!guide->window(ctx, out, late)) {
      const int64_t before = guide->stats()["searches"].get<int64_t>();
      guide->planned(ctx, paths, late);
      if (guide->stats()["searches"].get<int64_t>() > before) spans.push_back(t);
    }
  }
  const Json s = guide->stats();
  // Spans 2, 4, 8 (ending on steps 2, 6, 14); the third fails at the most, the back-off (8
  // steps) holds the next to step 22 (span 8 again, failing on step 30).
  EXPECT_EQ(spans, (std::vector<int>{0, 2, 6, 22}));
  EXPECT_EQ(s["span_doublings"].get<int64_t>(), 2);
  EXPECT_EQ(s["searches_failed"].get<int64_t>(), 2);
  EXPECT_EQ(s["search_nodes"].get<int64_t>(), 0);
  EXPECT_EQ(s["kept_steps"].get<int64_t>(), 1 + 3 + 7 + 7);
}

// Leaving the kept window (here: a step elsewhere) drops the search; nothing is guided.
TEST(LacamGuide, LeavingTheKeptWindowDropsTheSearch) {
  const Instance inst = random_instance(24, 24, 0.15, 40, 6);
  DistanceOracle dist(*inst.grid, inst.goals);
  const int h = 4;
  PathTable paths;
  paths.resize(inst.num_agents(), h);
  for (int a = 0; a < inst.num_agents(); ++a)
    for (int k = 0; k <= h; ++k) paths.row(a)[size_t(k)] = inst.starts[size_t(a)];  // all wait
  auto guide = make_guide("lacam_star", {{"max_nodes", "400"}});
  guide->begin_run(inst);
  StageContext ctx{inst.grid.get(), inst.goals, inst.starts, &dist, {}, h, 0, 0, nullptr};
  guide->planned(ctx, paths, Budget::unlimited());
  ctx.t = 2;  // step 1 was skipped: the guide never saw it, C_2 is still the window's
  ASSERT_TRUE(guide->window(ctx, paths, Budget::unlimited()));
  Config moved = inst.starts;
  for (int32_t c : inst.grid->neighbors(moved[0]))
    if (std::find(moved.begin(), moved.end(), c) == moved.end()) {
      moved[0] = c;
      break;
    }
  ASSERT_NE(moved, inst.starts);
  ctx.current = moved;
  ctx.t = 3;
  EXPECT_FALSE(guide->window(ctx, paths, Budget::unlimited()));
  const Json s = guide->stats();
  EXPECT_EQ(s["searches_dropped"].get<int64_t>(), 1);
  EXPECT_EQ(s["kept_steps"].get<int64_t>(), 1);
  EXPECT_EQ(s["guided_steps"].get<int64_t>(), 0);
}

// One search iteration finds no plan for 150 agents: the guide is absent, retried after its
// back-off, and the run is exactly the run without a guide. (The one-step search: a spread one
// executes the windows it kept, see SpreadSearchThatFindsNothingKeepsTheRunValid.)
TEST(FhhfGuide, AGuideThatDoesNotFitItsNodeBudgetIsAbsent) {
  const Instance inst = random_instance(32, 32, 0.1, 150, 2);
  const auto without =
      run_fhhf(inst, {{"horizon", "10"}, {"guide", "none"}}, 1, Budget::seconds(60), "fhhf_plus");
  const auto with = run_fhhf(inst,
                             {{"horizon", "10"},
                              {"guide", "lacam_star"},
                              {"guide.max_nodes", "1"},
                              {"guide.search_steps", "0"}},
                             1, Budget::seconds(60), "fhhf_plus");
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

// A spread search that finds nothing (one node in all): the kept window is executed, the search
// dropped where it ends, retried after the back-off; the run stays valid and ends.
TEST(FhhfGuide, SpreadSearchThatFindsNothingKeepsTheRunValid) {
  const Instance inst = random_instance(32, 32, 0.1, 150, 2);
  const auto with =
      run_fhhf(inst, {{"horizon", "10"}, {"guide", "lacam_star"}, {"guide.max_nodes", "1"}}, 1,
               Budget::seconds(60), "fhhf_plus");
  ASSERT_EQ(with.result.status, Status::solved) << with.result.message;
  EXPECT_FALSE(with.violation);
  const Json g = with.result.stats["guide"];
  EXPECT_GE(g["searches_failed"].get<int64_t>(), 1);
  // Each search failed where its window ended, or was dropped, or (one) still ran at the end.
  const int64_t ended = g["searches_failed"].get<int64_t>() + g["searches_dropped"].get<int64_t>();
  EXPECT_GE(g["searches"].get<int64_t>(), ended);
  EXPECT_LE(g["searches"].get<int64_t>(), ended + 1);
  EXPECT_EQ(g["guided_steps"].get<int64_t>(), 0);
  EXPECT_EQ(with.result.stats["guided_steps"].get<int64_t>(), g["kept_steps"].get<int64_t>());
  EXPECT_LE(g["search_nodes"].get<int64_t>(), g["searches"].get<int64_t>());
  EXPECT_LT(g["searches"].get<int64_t>(), with.result.stats["steps"].get<int64_t>() / 4);
}

// Lifelong: new goals while a spread search runs drop it (its window and its start were for the
// old goals), new goals while a guide is followed void it; every step stays valid and the agents
// reach the last goals.
TEST(FhhfGuide, NewGoalsDropTheSearchAndTheGuide) {
  const Instance inst = random_instance(24, 24, 0.1, 60, 12);
  auto planner = make_fhhf({{"horizon", "8"}, {"guide", "lacam_star"}, {"guide.max_nodes", "400"}},
                           3, "fhhf_plus");
  planner->reset(inst);
  TransitionChecker checker(*inst.grid);
  const Config second = inst.starts;  // distinct cells of the largest component
  const Config& third = inst.goals;
  int changes = 0;
  Config before;
  int t = 0;
  for (; t < 2000; ++t) {
    const Json g = planner->stats()["guide"];
    if (changes == 0 && g["kept_steps"].get<int64_t>() >= 2) {
      planner->set_goals(second);
      changes = 1;
    } else if (changes == 1 && g["guided_steps"].get<int64_t>() >= 3) {
      planner->set_goals(third);
      changes = 2;
    } else if (changes == 2 && planner->done()) {
      break;
    }
    before = planner->current();
    const Config& next = planner->step(Budget::unlimited());
    const auto v = checker.check(before, next, t);
    ASSERT_FALSE(v) << "t " << t << ": " << v->message;
  }
  ASSERT_EQ(changes, 2);
  EXPECT_TRUE(planner->done());
  EXPECT_EQ(planner->current(), third);
  const Json g = planner->stats()["guide"];
  EXPECT_GE(g["searches_dropped"].get<int64_t>(), 1);
  EXPECT_GE(g["searches"].get<int64_t>(), 2);  // a new search for the new goals, after a wait
  EXPECT_EQ(g["goal_changes"].get<int64_t>(), 2);
}

// A crowd on a small map (a third of the cells taken) and a short window: the agents' detours and
// departures from reached goals that the window cannot see cost more than the guide's plan.
TEST(FhhfGuide, BeatsTheWindowInACrowd) {
  int64_t soc_window = 0, soc_guided = 0;
  for (uint64_t seed : {31u, 32u, 33u}) {
    const Instance inst = random_instance(16, 16, 0.1, 75, seed);
    const auto window = run_fhhf(inst, {{"horizon", "5"}, {"guide", "none"}}, seed,
                                 Budget::seconds(60), "fhhf_plus");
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

// The guide's work per step is a count: each LNS pass of a step spends at most `lns_expansions`
// space-time A* expansions (one more where a search reaches it), 0 leaves the guide unrefined,
// and the bounds inside its search (`search_refine_expansions`) leave the run valid.
TEST(FhhfGuide, TheLnsOfAStepSpendsAtMostItsExpansions) {
  const Instance inst = random_instance(32, 32, 0.1, 150, 2);
  auto with = [&](const char* lns, const char* search) {
    auto out = run_fhhf(inst,
                        {{"horizon", "10"},
                         {"guide", "lacam_star"},
                         {"guide.lns_expansions", lns},
                         {"guide.search_refine_expansions", search}},
                        1, Budget::seconds(60), "fhhf_plus");
    EXPECT_EQ(out.result.status, Status::solved) << out.result.message;
    EXPECT_FALSE(out.violation);
    return out.result.stats["guide"];
  };
  const Json free = with("-1", "-1");
  const Json bounded = with("300", "300");
  const Json none = with("0", "0");
  ASSERT_GT(free["lns_rounds"].get<int64_t>(), 0);
  ASSERT_GT(free["lns_pass_expansions_max"].get<int64_t>(), 301)
      << "the instance must need more than the bound";
  EXPECT_GT(bounded["lns_rounds"].get<int64_t>(), 0);
  EXPECT_LE(bounded["lns_pass_expansions_max"].get<int64_t>(), 301);
  EXPECT_GT(bounded["lns_expansions"].get<int64_t>(), 0);
  EXPECT_GT(none["lns_rounds"].get<int64_t>(), 0);
  EXPECT_EQ(none["lns_expansions"].get<int64_t>(), 0);
  EXPECT_EQ(none["lns_improvements"].get<int64_t>(), 0);
}

}  // namespace
}  // namespace mapfbench::fhhf
