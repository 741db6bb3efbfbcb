// LaCAM and LaCAM*: solutions validated, LaCAM* reaching the brute-forced optimal SOC,
// LaCAM solving a PIBT livelock, completeness on an infeasible instance, determinism for a
// seed at 1 and 2 threads, a short budget honoured, every engineering option on and off, the
// default swap passing head-on meetings in one-wide aisles.
#include <gtest/gtest.h>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/run.hpp"
#include "mapfbench/metrics.hpp"
#include "tests/baselines/brute_force.hpp"
#include "tests/baselines/planner_harness.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

using testing::grid_from_rows;
using testing::make_instance;
using testing::random_instance;
using testing::run_planner;
using testing::violation;

// A node cap generous for tiny instances, with a deadline only as a safety net.
Budget tiny_budget() { return Budget::seconds(20).with_max_nodes(200000); }

TEST(Lacam, SolvesTheCorridorPibtLivelocksOn) {
  Instance inst =
      Instance::load(testing::data_path("corridor.map"), testing::data_path("corridor.scen"), 2);
  auto pibt = run_planner("pibt", inst, Budget::seconds(5), {{"max_steps", "200"}});
  EXPECT_NE(pibt.result.status, Status::solved);
  for (const char* name : {"lacam", "lacam_star"}) {
    auto out = run_planner(name, inst, tiny_budget());
    ASSERT_EQ(out.result.status, Status::solved) << name << ": " << out.result.message;
    EXPECT_EQ(violation(inst, out.result.solution), "") << name;
  }
}

TEST(Lacam, SolvesDeadEndSwapPibtLivelocksOn) {
  // Agents 0 and 1 must exchange the dead end (0,1) and the cell below it; PIBT pushes one of
  // them back and forth forever.
  auto grid = grid_from_rows({"@.@.@", ".@...", "....."});
  Instance inst = make_instance(grid, {{0, 1}, {0, 2}, {3, 1}, {4, 2}, {2, 2}},
                                {{0, 2}, {0, 1}, {2, 1}, {3, 1}, {4, 2}});
  auto pibt = run_planner("pibt", inst, Budget::seconds(5), {{"max_steps", "300"}});
  EXPECT_NE(pibt.result.status, Status::solved);
  auto out = run_planner("lacam", inst, tiny_budget());
  ASSERT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_EQ(violation(inst, out.result.solution), "");
}

struct Tiny {
  std::vector<std::string> rows;
  int agents;
  uint64_t seed;
};

class LacamStarOptimal : public ::testing::TestWithParam<Tiny> {};

TEST_P(LacamStarOptimal, ReachesBruteForcedOptimalSoc) {
  const Tiny& c = GetParam();
  Instance inst = random_instance(grid_from_rows(c.rows), c.agents, c.seed);
  const auto optimum = testing::brute_force_optimal_soc(inst);
  if (!optimum) {  // LaCAM is complete: it must prove infeasibility too
    EXPECT_EQ(run_planner("lacam", inst, tiny_budget()).result.status, Status::infeasible);
    EXPECT_EQ(run_planner("lacam_star", inst, tiny_budget()).result.status, Status::infeasible);
    return;
  }
  auto star = run_planner("lacam_star", inst, tiny_budget(), {}, c.seed);
  ASSERT_EQ(star.result.status, Status::solved) << star.result.message;
  EXPECT_EQ(violation(inst, star.result.solution), "");
  EXPECT_EQ(sum_of_costs(inst, star.result.solution), *optimum);
  // The observer saw strictly decreasing SOCs ending at the returned one.
  ASSERT_FALSE(star.improvements.empty());
  for (size_t k = 1; k < star.improvements.size(); ++k)
    EXPECT_LT(star.improvements[k].soc, star.improvements[k - 1].soc);
  EXPECT_EQ(star.improvements.back().soc, *optimum);
  // Vanilla LaCAM: a valid first solution, never better than the optimum.
  auto first = run_planner("lacam", inst, tiny_budget(), {}, c.seed);
  ASSERT_EQ(first.result.status, Status::solved);
  EXPECT_EQ(violation(inst, first.result.solution), "");
  EXPECT_GE(sum_of_costs(inst, first.result.solution), *optimum);
}

INSTANTIATE_TEST_SUITE_P(
    Tiny, LacamStarOptimal,
    ::testing::Values(Tiny{{"...", ".@.", "..."}, 3, 1}, Tiny{{"...", ".@.", "..."}, 4, 2},
                      Tiny{{"...", "...", "..."}, 4, 3}, Tiny{{"....", "..@.", "...."}, 3, 4},
                      Tiny{{"....", ".@..", "...@"}, 3, 5}, Tiny{{".....", "@.@.@"}, 3, 6},
                      Tiny{{"...", "...", "..."}, 5, 7}));

TEST(Lacam, ReportsInfeasibleWhenTheSearchIsExhausted) {
  // Two agents must swap on a path graph: impossible, and the exhaustive search agrees.
  auto grid = grid_from_rows({"...."});
  Instance inst = make_instance(grid, {{0, 0}, {3, 0}}, {{3, 0}, {0, 0}});
  ASSERT_FALSE(testing::brute_force_optimal_soc(inst).has_value());
  for (const char* name : {"lacam", "lacam_star"}) {
    auto out = run_planner(name, inst, tiny_budget());
    EXPECT_EQ(out.result.status, Status::infeasible) << name;
  }
}

Instance medium_instance(int agents, uint64_t seed) {
  std::vector<std::string> rows;
  SplitMix64 rng(seed);
  for (int y = 0; y < 20; ++y) {
    std::string r(20, '.');
    for (auto& ch : r)
      if (rng.unit() < 0.15) ch = '@';
    rows.push_back(r);
  }
  return random_instance(grid_from_rows(rows), agents, seed);
}

TEST(Lacam, DeterministicForASeedAtOneAndTwoThreads) {
  Instance inst = medium_instance(80, 11);
  for (const char* name : {"lacam", "lacam_star"}) {
    // Large enough for LaCAM* to find a solution and run refinement rounds.
    Budget cap = Budget::seconds(30).with_max_nodes(3000);
    auto a = run_planner(name, inst, cap, {}, 5, 1);
    auto b = run_planner(name, inst, cap, {}, 5, 2);
    auto c = run_planner(name, inst, cap, {}, 5, 2);
    ASSERT_EQ(a.result.status, Status::solved) << name << ": " << a.result.message;
    EXPECT_EQ(violation(inst, a.result.solution), "");
    EXPECT_EQ(a.result.solution, b.result.solution) << name;
    EXPECT_EQ(b.result.solution, c.result.solution) << name;
    EXPECT_EQ(a.result.stats, b.result.stats) << name;
  }
}

TEST(Lacam, ShortBudgetReturnsBestOrCleanFailure) {
  // 300 agents in a 20x20 map with obstacles: dense enough that 200 ms may or may not suffice.
  Instance inst = medium_instance(300, 12);
  for (const char* name : {"lacam", "lacam_star"}) {
    auto out = run_planner(name, inst, Budget::milliseconds(200));
    if (out.result.status == Status::solved) {
      EXPECT_EQ(violation(inst, out.result.solution), "") << name;
    } else {
      EXPECT_EQ(out.result.status, Status::timeout) << name << ": " << out.result.message;
    }
  }
}

// Each engineering option flipped against the planner's defaults: still valid.
class LacamOption : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(LacamOption, EachSettingGivesValidSolutions) {
  const auto [key, value] = GetParam();
  Instance inst = medium_instance(60, 13);
  for (const char* name : {"lacam", "lacam_star"}) {
    auto out = run_planner(name, inst, Budget::seconds(30).with_max_nodes(800),
                           {{key, value}, {"anytime", "true"}}, 3);
    ASSERT_EQ(out.result.status, Status::solved) << name << " " << key << "=" << value;
    EXPECT_EQ(violation(inst, out.result.solution), "") << name << " " << key << "=" << value;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Options, LacamOption,
    ::testing::Values(std::pair{"swap", "true"}, std::pair{"swap", "false"},
                      std::pair{"scatter", "true"}, std::pair{"scatter", "false"},
                      std::pair{"pibt_runs", "1"}, std::pair{"pibt_runs", "4"},
                      std::pair{"random_insert_prob", "0"}, std::pair{"random_insert_prob", "0.2"},
                      std::pair{"restart_prob", "0"}, std::pair{"refine", "true"},
                      std::pair{"refine", "false"}));

// Shelves with one-wide aisles (warehouse-10-20-10-2-1 in miniature): head-on meetings in the
// aisles are everywhere. LaCAM2 passes them with PIBT's swap operation, so `lacam` (swap on by
// default) finds a solution within a node cap that the search without swap does not reach.
Instance aisles_instance(int agents, uint64_t seed) {
  return random_instance(mapfbench::testing::one_wide_aisles_grid(), agents, seed);
}

TEST(Lacam, DefaultSwapPassesHeadOnInOneWideAisles) {
  for (uint64_t seed : {2, 3, 4}) {
    Instance inst = aisles_instance(40, seed);
    const Budget cap = Budget::seconds(60).with_max_nodes(20000);
    auto with_swap = run_planner("lacam", inst, cap, {}, seed);
    ASSERT_EQ(with_swap.result.status, Status::solved) << seed << ": " << with_swap.result.message;
    EXPECT_EQ(violation(inst, with_swap.result.solution), "");
    auto without = run_planner("lacam", inst, cap, {{"swap", "false"}}, seed);
    EXPECT_NE(without.result.status, Status::solved) << seed;  // the node cap ends it first
  }
}

TEST(Lacam, SolvesTheOneWideWarehouseLacam2Solves) {
  // warehouse-10-20-10-2-1 at 10 % of its free cells: upstream LaCAM2 solves it in a fraction of
  // a second; without the swap operation our search ran out of a 120 s budget.
  const std::string dir = bench_dir();
  if (dir.empty()) GTEST_SKIP() << "no ../shared/mapf-bench (set MAPF_BENCH_DIR) to run this";
  Instance inst = Instance::load(dir + "/maps/warehouse-10-20-10-2-1.map",
                                 dir + "/scen/warehouse-10-20-10-2-1-random-1.scen", 569);
  auto out = run_planner("lacam", inst, Budget::seconds(60));
  ASSERT_EQ(out.result.status, Status::solved) << out.result.message;
  EXPECT_EQ(violation(inst, out.result.solution), "");
}

TEST(Lacam, RejectsInvalidOptions) {
  Instance inst = medium_instance(5, 1);
  EXPECT_THROW(run_planner("lacam", inst, tiny_budget(), {{"pibt_runs", "0"}}), Error);
  EXPECT_THROW(run_planner("lacam_star", inst, tiny_budget(), {{"restart_prob", "2"}}), Error);
}

}  // namespace
}  // namespace mapfbench
