// FHHF's `lacam` group resolver (baselines/lacam's search in its windowed mode): valid group plans
// around committed agents, the dead-end cases where PIBT and prioritized planning fail, and the
// same solutions at any thread count.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <numeric>

#include "planners/fhhf/conflict_resolver.hpp"
#include "tests/planners/fhhf/fhhf_test_support.hpp"

namespace mapfbench::fhhf {
namespace {

using testing::random_instance;
using testing::run_fhhf;

std::unique_ptr<ConflictResolver> make_resolver(const std::string& name,
                                                const testing::Sets& sets = {}) {
  Params p;
  for (const auto& [k, v] : sets) p.set(k, v);
  auto r = Registry<ConflictResolver>::instance().create(name, p, Context{0, 1});
  p.finish();
  return r;
}

// One step's window: the instance's starts as C_t, agents' priorities by id (lower id first).
struct Window {
  Instance inst;
  DistanceOracle dist;
  PathTable paths;
  StageContext ctx;
  std::vector<double> priority;
  kernels::HorizonReservationTable committed;
  Window(Instance i, int horizon) : inst(std::move(i)), dist(*inst.grid, inst.goals) {
    const int n = inst.num_agents();
    paths.resize(n, horizon);
    for (int a = 0; a < n; ++a) priority.push_back(double(n - a));
    ctx.grid = inst.grid.get();
    ctx.goals = inst.goals;
    ctx.current = inst.starts;
    ctx.dist = &dist;
    ctx.priority = priority;
    ctx.horizon = horizon;
    ctx.seed = 5;
    committed.reset(horizon, size_t(n));
  }
  // Fixes agent a's window path (x, y per offset 0..H) as a committed obstacle.
  void commit(int a, const std::vector<std::pair<int, int>>& cells) {
    auto row = paths.row(a);
    for (size_t k = 0; k < row.size(); ++k)
      row[k] = inst.grid->id(cells[std::min(k, cells.size() - 1)].first,
                             cells[std::min(k, cells.size() - 1)].second);
    committed.add(a, row);
  }
  int64_t goal_distance_at_end(std::span<const int> group) {
    int64_t d = 0;
    for (int a : group) d += dist.get(a, paths.row(a)[size_t(ctx.horizon)]);
    return d;
  }
};

// The group's rows: start at C_t, valid moves, no vertex or swap conflict among the members,
// and every move allowed by the committed table.
::testing::AssertionResult valid_group_plan(const Window& w, std::span<const int> group) {
  TransitionChecker checker(*w.inst.grid);
  const size_t m = group.size();
  Config from(m), to(m);
  for (int a : group)
    if (w.paths.row(a)[0] != w.inst.starts[size_t(a)])
      return ::testing::AssertionFailure() << "agent " << a << " does not start at C_t";
  for (int k = 0; k < w.ctx.horizon; ++k) {
    for (size_t i = 0; i < m; ++i) {
      from[i] = w.paths.row(group[i])[size_t(k)];
      to[i] = w.paths.row(group[i])[size_t(k + 1)];
    }
    if (auto v = checker.check(from, to, k)) return ::testing::AssertionFailure() << v->message;
  }
  for (int a : group)
    if (!w.committed.path_allowed(w.paths.row(a)))
      return ::testing::AssertionFailure() << "agent " << a << " runs into a committed agent";
  return ::testing::AssertionSuccess();
}

// A dead-end corridor east of a 3 x 3 room: x = 3..6 on row 1, closed at (6, 1).
std::shared_ptr<const Grid> dead_end() {
  return mapfbench::testing::grid_from_rows({"...@@@@", ".......", "...@@@@"});
}

TEST(LacamResolver, PlansValidGroupsAroundCommittedAgents) {
  // One resolver for every window, on maps of two sizes: its per-thread scratch follows the grid.
  auto lacam = make_resolver("lacam");
  for (uint64_t seed : {1u, 2u, 3u}) {
    Window w(random_instance(20, 20, 0.1, 60, seed), 8);
    // The first half plans with the paper's PIBT around the rest waiting in place, and is
    // committed (so waiting is one valid plan of the rest); the rest is one group.
    std::vector<int> first(30), rest(30);
    std::iota(first.begin(), first.end(), 0);
    std::iota(rest.begin(), rest.end(), 30);
    kernels::HorizonReservationTable waiting;
    waiting.reset(8, 30);
    for (int a : rest) {
      std::fill(w.paths.row(a).begin(), w.paths.row(a).end(), w.inst.starts[size_t(a)]);
      waiting.add(a, w.paths.row(a));
    }
    ASSERT_TRUE(make_resolver("pibt")->resolve(w.ctx, first, waiting, w.paths));
    for (int a : first) w.committed.add(a, w.paths.row(a));
    ASSERT_TRUE(lacam->resolve(w.ctx, rest, w.committed, w.paths)) << "seed " << seed;
    EXPECT_TRUE(valid_group_plan(w, rest)) << "seed " << seed;
  }
  Window small(mapfbench::testing::make_instance(dead_end(), {{0, 0}, {6, 1}}, {{6, 1}, {0, 0}}),
               12);
  const std::vector<int> both = {0, 1};
  ASSERT_TRUE(lacam->resolve(small.ctx, both, small.committed, small.paths));
  EXPECT_TRUE(valid_group_plan(small, both));
}

TEST(LacamResolver, WaitsOutsideTheDeadEndWherePibtWalksIntoIt) {
  // Agent 0 at the corridor's mouth wants the dead end; committed agent 1 walks in behind it
  // and parks there. PIBT steps greedily in and is trapped when agent 1 arrives (no step is
  // then possible); the search backtracks to a plan that lets agent 1 pass first.
  Window w(mapfbench::testing::make_instance(dead_end(), {{2, 1}, {0, 1}}, {{6, 1}, {0, 0}}), 8);
  w.commit(1, {{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {6, 1}});
  const std::vector<int> group = {0};
  EXPECT_FALSE(make_resolver("pibt")->resolve(w.ctx, group, w.committed, w.paths));
  EXPECT_FALSE(
      make_resolver("pibt", {{"swap", "true"}})->resolve(w.ctx, group, w.committed, w.paths));
  ASSERT_TRUE(make_resolver("lacam")->resolve(w.ctx, group, w.committed, w.paths));
  EXPECT_TRUE(valid_group_plan(w, group));
  // Through first_then, PIBT's failure falls through to the search.
  auto chain = make_resolver("first_then", {{"first", "pibt"}, {"second", "lacam"}});
  ASSERT_TRUE(chain->resolve(w.ctx, group, w.committed, w.paths));
  EXPECT_TRUE(valid_group_plan(w, group));
}

TEST(LacamResolver, SolvesTheDeadEndOrderPrioritizedPlanningCannot) {
  // Agent 0 (first by priority) at the mouth wants the dead end, agent 1 inside wants out.
  // Prioritized planning routes agent 0 straight in and then finds no path for agent 1; the
  // search lets agent 0 step aside, and both are on their goals within the window.
  Window w(mapfbench::testing::make_instance(dead_end(), {{3, 1}, {4, 1}}, {{6, 1}, {0, 1}}), 10);
  const std::vector<int> group = {0, 1};
  EXPECT_FALSE(make_resolver("prioritized")->resolve(w.ctx, group, w.committed, w.paths));
  auto lacam = make_resolver("lacam");
  ASSERT_TRUE(lacam->resolve(w.ctx, group, w.committed, w.paths));
  EXPECT_TRUE(valid_group_plan(w, group));
  EXPECT_EQ(w.goal_distance_at_end(group), 0);
  auto chain = make_resolver("first_then", {{"first", "prioritized"},
                                            {"second", "first_then"},
                                            {"second.first", "lacam"},
                                            {"second.second", "pibt"}});
  ASSERT_TRUE(chain->resolve(w.ctx, group, w.committed, w.paths));
  EXPECT_EQ(w.goal_distance_at_end(group), 0);
}

TEST(LacamResolver, ReportsFailureWhenNoWindowPlanExists) {
  // Agent 0 in the dead end, committed agent 1 walking in to its cell: nowhere to go.
  Window w(mapfbench::testing::make_instance(dead_end(), {{6, 1}, {4, 1}}, {{6, 1}, {5, 1}}), 4);
  w.commit(1, {{4, 1}, {5, 1}, {6, 1}});
  const std::vector<int> group = {0};
  EXPECT_FALSE(make_resolver("lacam")->resolve(w.ctx, group, w.committed, w.paths));
}

TEST(LacamResolver, StopsAtTheStepDeadlineAndIsDeterministicWithoutOne) {
  Window w(mapfbench::testing::make_instance(dead_end(), {{3, 1}, {4, 1}}, {{6, 1}, {0, 1}}), 10);
  const std::vector<int> group = {0, 1};
  auto lacam = make_resolver("lacam");
  // No budget in the context: the node budget alone decides.
  ASSERT_TRUE(lacam->resolve(w.ctx, group, w.committed, w.paths));
  std::vector<int32_t> first;
  for (int a : group) first.insert(first.end(), w.paths.row(a).begin(), w.paths.row(a).end());
  // A step deadline far away changes nothing.
  const Budget far = Budget::seconds(1000);
  w.ctx.budget = &far;
  ASSERT_TRUE(lacam->resolve(w.ctx, group, w.committed, w.paths));
  std::vector<int32_t> again;
  for (int a : group) again.insert(again.end(), w.paths.row(a).begin(), w.paths.row(a).end());
  EXPECT_EQ(again, first);
  // A step deadline already passed: the search stops before it reaches any window, and fails
  // (first_then would pass the group on) instead of running on past the step's end.
  const Budget passed = Budget::milliseconds(-1);
  w.ctx.budget = &passed;
  EXPECT_FALSE(lacam->resolve(w.ctx, group, w.committed, w.paths));
}

TEST(StageReserve, ResolversStopTheReserveBeforeAStepDeadline) {
  // Under a step time limit the stages that can stop early keep a tenth of the limit for what
  // runs after them (the fallback step). A deadline 2 s away is inside the reserve of a 1000 s
  // step limit (100 s) and far outside that of a 1 s limit (0.1 s): no timing involved.
  auto grid = mapfbench::testing::grid_from_rows({"........", "........", "........"});
  Window w(mapfbench::testing::make_instance(grid, {{0, 1}, {7, 1}}, {{7, 1}, {0, 1}}), 10);
  const std::vector<int> group = {0, 1};
  Budget inside = Budget::seconds(2);
  inside.with_step_time_limit(1e6);
  Budget outside = Budget::seconds(2);
  outside.with_step_time_limit(1e3);
  const Budget no_limit = Budget::seconds(2);  // no step limit: only the deadline itself counts
  for (const char* name : {"lacam", "prioritized", "first_then"}) {
    auto resolver = make_resolver(name);
    w.ctx.budget = &outside;
    EXPECT_TRUE(resolver->resolve(w.ctx, group, w.committed, w.paths)) << name;
    EXPECT_TRUE(valid_group_plan(w, group)) << name;
    w.ctx.budget = &no_limit;
    EXPECT_TRUE(resolver->resolve(w.ctx, group, w.committed, w.paths)) << name;
    w.ctx.budget = &inside;
    // first_then: prioritized stops, and the PIBT resolver after it is not started either.
    EXPECT_FALSE(resolver->resolve(w.ctx, group, w.committed, w.paths)) << name;
  }
  // The PIBT resolver has a stop of its own, earlier (a quarter of the limit left, for giant
  // groups at 10,000 agents): it refuses inside that margin and plans outside it.
  auto pibt = make_resolver("pibt");
  w.ctx.budget = &inside;
  EXPECT_FALSE(pibt->resolve(w.ctx, group, w.committed, w.paths));
  w.ctx.budget = &outside;
  EXPECT_TRUE(pibt->resolve(w.ctx, group, w.committed, w.paths));
  EXPECT_TRUE(valid_group_plan(w, group));
}

TEST(LacamResolver, FhhfWithItSolvesValidlyAndTheSameAcrossThreadCounts) {
  const Instance inst = random_instance(32, 32, 0.15, 150, 11);
  const testing::Sets sets = {{"horizon", "10"},
                              {"resolver", "first_then"},
                              {"resolver.second", "first_then"},
                              {"resolver.second.first", "lacam"},
                              {"resolver.second.second", "pibt"}};
  auto solve_in = [&](int threads, const testing::Sets& s) {
    testing::Outcome out;
    tbb::task_arena arena(threads);
    arena.execute([&] { out = run_fhhf(inst, s, 4, Budget::seconds(60), "fhhf_plus"); });
    return out;
  };
  const auto one = solve_in(1, sets);
  const auto two = solve_in(2, sets);
  ASSERT_EQ(one.result.status, Status::solved) << one.result.message;
  EXPECT_FALSE(one.violation) << one.violation->message;
  EXPECT_TRUE(one.result.solution == two.result.solution) << "differs between 1 and 2 threads";
  const auto alone = solve_in(2, {{"horizon", "10"}, {"resolver", "lacam"}});
  ASSERT_EQ(alone.result.status, Status::solved) << alone.result.message;
  EXPECT_FALSE(alone.violation) << alone.violation->message;
  EXPECT_TRUE(alone.result.solution ==
              solve_in(1, {{"horizon", "10"}, {"resolver", "lacam"}}).result.solution);
}

}  // namespace
}  // namespace mapfbench::fhhf
