// PIBT (the `pibt` planner) on small known instances, every solution checked by the validator:
// a corridor with a side pocket, an empty 8x8 with 20 agents, the generated random-32-32-10 and
// MovingAI's random-32-32-10 with 200 agents (skipped when the benchmark is absent).
#include <gtest/gtest.h>

#include <filesystem>

#include "mapfbench/harness/generators.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/planner.hpp"
#include "mapfbench/validator.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

PlanResult solve_pibt(const Instance& inst, uint64_t seed,
                      const std::vector<std::pair<std::string, std::string>>& sets = {}) {
  Params p = Params::from_yaml(YAML::Node(), "planner 'pibt'");
  for (const auto& [k, v] : sets) p.set(k, v);
  auto planner = Registry<Planner>::instance().create("pibt", p, Context{seed, 1});
  p.finish();
  Observer obs;
  return planner->solve(inst, Budget::seconds(120), obs);
}

void expect_solved_and_valid(const Instance& inst, const PlanResult& r) {
  ASSERT_EQ(r.status, Status::solved) << r.message;
  const auto v = validate(inst, r.solution);
  EXPECT_FALSE(v.has_value()) << (v ? v->message : "");
}

bool pibt_has_param(const std::string& key) {
  Params p;
  Registry<Planner>::instance().create("pibt", p, Context{});
  for (const auto& s : p.specs())
    if (s.key == key) return true;
  return false;
}

TEST(PibtSolve, CorridorWithASidePocket) {
  // Two agents swap ends of a corridor; the only way to pass is the pocket at (3,0).
  const Instance inst =
      Instance::load(testing::data_path("corridor.map"), testing::data_path("corridor.scen"), 2);
  // Classic PIBT cannot do it (the lower-priority agent is pushed to the dead end and both
  // priorities grow alike, a known incompleteness); it must fail cleanly, never return garbage.
  const PlanResult classic = solve_pibt(inst, 0, {{"max_steps", "200"}});
  if (classic.status == Status::solved) {
    EXPECT_FALSE(validate(inst, classic.solution).has_value());
  } else {
    EXPECT_EQ(classic.status, Status::failed);
    EXPECT_EQ(classic.message, "step limit 200 reached before all agents arrived");
  }
  // The swap operation (Engineering LaCAM*, AAMAS-24) is what lets PIBT pass there.
  if (!pibt_has_param("swap"))
    GTEST_SKIP() << "this pibt has no swap operation; classic PIBT cannot pass in a corridor";
  for (uint64_t seed : {0, 1, 2, 3}) {
    const PlanResult r = solve_pibt(inst, seed, {{"swap", "true"}});
    expect_solved_and_valid(inst, r);
  }
}

TEST(PibtSolve, SingleAgentTakesAShortestPath) {
  const Instance inst =
      Instance::load(testing::data_path("corridor.map"), testing::data_path("corridor.scen"), 1);
  const PlanResult r = solve_pibt(inst, 0);
  expect_solved_and_valid(inst, r);
  EXPECT_EQ(compute_metrics(inst, r.solution).soc, 6);
}

TEST(PibtSolve, Empty8x8With20Agents) {
  auto grid = testing::grid_from_rows(std::vector<std::string>(8, "........"));
  for (uint64_t scen_seed : {1, 2, 3, 4, 5}) {
    const Scenario scen = generate_random_scenario(*grid, 20, scen_seed, "empty-8-8.map");
    const Instance inst = Instance::from_scenario(grid, scen, 20);
    const PlanResult r = solve_pibt(inst, scen_seed);
    SCOPED_TRACE("scenario seed " + std::to_string(scen_seed));
    expect_solved_and_valid(inst, r);
    const Metrics m = compute_metrics(inst, r.solution);
    EXPECT_GE(m.soc, m.soc_lb);
    EXPECT_GE(m.makespan, m.makespan_lb);
  }
}

TEST(PibtSolve, SameSeedSameSolution) {
  auto grid = testing::grid_from_rows(std::vector<std::string>(8, "........"));
  const Instance inst =
      Instance::from_scenario(grid, generate_random_scenario(*grid, 20, 9, "e.map"), 20);
  const PlanResult a = solve_pibt(inst, 4), b = solve_pibt(inst, 4);
  expect_solved_and_valid(inst, a);
  EXPECT_EQ(a.solution, b.solution);
}

TEST(PibtSolve, GeneratedRandom32With200Agents) {
  const std::string root = MAPFBENCH_SOURCE_DIR;
  const Instance inst =
      Instance::load(root + "/data/maps/random-32-32-10-seed1.map",
                     root + "/data/scen/random-32-32-10-seed1-random-1.scen", 200);
  expect_solved_and_valid(inst, solve_pibt(inst, 0));
}

TEST(PibtSolve, MovingAiRandom32With200Agents) {
  const std::string dir = testing::bench_dir_or_empty();
  const std::string map = dir + "/maps/random-32-32-10.map";
  const std::string scen = dir + "/scen/random-32-32-10-random-1.scen";
  if (dir.empty() || !std::filesystem::exists(map) || !std::filesystem::exists(scen))
    GTEST_SKIP() << "MovingAI random-32-32-10 not found: set MAPF_BENCH_DIR or place the "
                    "benchmark at ../shared/mapf-bench (data/fetch-benchmark.sh downloads it)";
  const Instance inst = Instance::load(map, scen, 200);
  expect_solved_and_valid(inst, solve_pibt(inst, 0));
}

}  // namespace
}  // namespace mapfbench
