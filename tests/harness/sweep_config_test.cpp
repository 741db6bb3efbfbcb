// Sweep configuration errors (exact messages naming file, line and key), includes, ranges.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "mapfbench/error.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string error_of(const std::string& text) {
  try {
    const SweepConfig cfg = parse_cfg(text);
    expand_sweep(cfg, fresh_dir("sweep-cfg"));
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepConfig, UnknownTopLevelKeyNamesFileLineAndAcceptedKeys) {
  EXPECT_EQ(error_of(tiny_header() + "agent: [2]\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:3: unknown key 'agent' in the sweep configuration; accepted: include, "
            "name, maps, scenarios, agents, horizons, seeds, repeats, time_limit_s, "
            "step_time_limit_ms, threads, isolation, memory_limit_mb, kill_grace_s, max_runs, "
            "warmup, save_solutions, "
            "planners");
}

TEST(SweepConfig, UnknownKeyInPlannerEntry) {
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nplanners:\n  - planner: pibt\n    lable: x\n"),
            "cfg.yaml:6: unknown key 'lable' in 'planners[0]'; accepted: planner, label, params, "
            "budget, time_limit_s, step_time_limit_ms, threads");
}

TEST(SweepConfig, StepTimeLimitIsASettingAndAnEntryOverride) {
  const std::string planners =
      "planners:\n  - planner: pibt\n  - planner: fhhf\n    step_time_limit_ms: 5\n";
  const SweepConfig cfg =
      parse_cfg(tiny_header() + "agents: [2]\nstep_time_limit_ms: 20\n" + planners);
  ASSERT_TRUE(cfg.step_time_limit_ms.has_value());
  EXPECT_EQ(*cfg.step_time_limit_ms, 20);
  EXPECT_FALSE(cfg.planners[0].step_time_limit_ms.has_value());
  EXPECT_EQ(*cfg.planners[1].step_time_limit_ms, 5);
  const SweepPlan plan = expand_sweep(cfg, fresh_dir("sweep-step-limit"));
  for (const auto& run : plan.runs)
    EXPECT_EQ(*run.spec.step_time_limit_ms, run.spec.planner == "fhhf" ? 5 : 20);
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nstep_time_limit_ms: 0\n" + planners),
            "cfg.yaml:4: 'step_time_limit_ms' expects a float in (0, 1000000000], got 0");
}

TEST(SweepConfig, WrongTypes) {
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nthreads: many\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:4: 'threads' expects an int in [1, 1024], got 'many'");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2, ten]\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:3: 'agents[1]' expects an int >= 1, got 'ten'");
  EXPECT_EQ(
      error_of(tiny_header() + "agents: [2]\ntime_limit_s: [1]\nplanners: [{planner: pibt}]\n"),
      "cfg.yaml:4: 'time_limit_s' expects a float in (0, 1000000], got a list");
  EXPECT_EQ(
      error_of(tiny_header() + "agents: [2]\nisolation: thread\nplanners: [{planner: pibt}]\n"),
      "cfg.yaml:4: 'isolation' expects 'none' or 'process', got 'thread'");
}

TEST(SweepConfig, BadInclude) {
  EXPECT_EQ(
      error_of("include: missing.yaml\n" + tiny_header() +
               "agents: [2]\nplanners: [{planner: pibt}]\n"),
      "cfg.yaml:1: bad include 'missing.yaml': no such file '" + sweep_data() + "/missing.yaml'");
  // A file including itself.
  EXPECT_THAT(error_of("include: cycle-a.yaml\n"),
              HasSubstr("cycle-b.yaml:2: bad include 'cycle-a.yaml': include cycle"));
}

TEST(SweepConfig, EmptyProduct) {
  EXPECT_EQ(error_of(tiny_header() + "agents: []\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:3: 'agents' is an empty list: the sweep would have no runs");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nseeds: []\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:4: 'seeds' is an empty list: the sweep would have no runs");
  EXPECT_EQ(error_of(tiny_header() +
                     "agents: [2]\nplanners:\n  - planner: pibt\n    params: {max_steps: []}\n"),
            "cfg.yaml:6: 'planners[0].params.max_steps' is an empty list: the sweep would have no "
            "runs");
  EXPECT_EQ(error_of(tiny_header() + "agents: {from: 5, to: 2}\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:3: 'agents' range from 5 to 2 is empty: the sweep would have no runs");
}

TEST(SweepConfig, UnknownPlannerAndParameterFailAtExpansion) {
  EXPECT_THAT(error_of(tiny_header() + "agents: [2]\nplanners:\n  - planner: nope\n"),
              StartsWith("cfg.yaml:5: planners[0] ('nope'): unknown planner 'nope'; available: "));
  EXPECT_THAT(error_of(tiny_header() +
                       "agents: [2]\nplanners:\n  - planner: pibt\n    params: {max_stepz: 3}\n"),
              StartsWith("cfg.yaml:6: planner 'pibt': unknown parameter 'max_stepz'; accepted: "));
  EXPECT_THAT(
      error_of(tiny_header() +
               "agents: [2]\nplanners:\n  - planner: pibt\n    params: {max_steps: lots}\n"),
      StartsWith(
          "cfg.yaml:6: planner 'pibt': parameter 'max_steps' expects an int >= 1, got 'lots'"));
}

TEST(SweepConfig, BudgetMatchMustNameAnEntry) {
  EXPECT_EQ(error_of(tiny_header() +
                     "agents: [2]\nplanners:\n  - planner: pibt\n  - planner: test_invalid\n"
                     "    budget: {match: fhhf}\n"),
            "cfg.yaml:7: 'planners[1].budget.match': no planner entry labelled 'fhhf'; labels: "
            "pibt, test_invalid");
}

TEST(SweepConfig, MissingFilesAndVariables) {
  EXPECT_EQ(error_of("maps: [nothere-*.map]\nscenarios: {files: x.scen}\nagents: [2]\n"
                     "planners: [{planner: pibt}]\n"),
            "cfg.yaml:1: 'maps[0]': '" + sweep_data() + "/nothere-*.map' matches no file");
  ::unsetenv("MAPFBENCH_SWEEP_TEST_UNSET");
  EXPECT_EQ(error_of("maps: ['${MAPFBENCH_SWEEP_TEST_UNSET}/a.map']\nagents: [2]\n"
                     "planners: [{planner: pibt}]\n"),
            "cfg.yaml:1: 'maps[0]': environment variable MAPFBENCH_SWEEP_TEST_UNSET is not set");
  EXPECT_EQ(error_of(tiny_header() + "agents: [11]\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:2: map 'tiny-10-10': scenario '" + sweep_data() +
                "/tiny-10-10-random-1.scen' has 10 agents, but 'agents' asks for 11");
}

TEST(SweepConfig, BenchDirExpandsFromTheEnvironment) {
  SweepConfig cfg;
  {
    ScopedEnv env("MAPF_BENCH_DIR", sweep_data());
    cfg = parse_cfg(
        "maps: ['${MAPF_BENCH_DIR}/tiny-*.map']\n"
        "scenarios: {files: '${MAPF_BENCH_DIR}/{map}-random-*.scen', first: 1}\n"
        "agents: {from: 2, to: 6, step: 2}\nplanners: [{planner: pibt}]\n");
  }
  ASSERT_EQ(cfg.maps.size(), 1u);
  EXPECT_EQ(cfg.maps[0].path, sweep_data() + "/tiny-10-10.map");
  ASSERT_EQ(cfg.maps[0].scenarios.size(), 1u);
  EXPECT_EQ(cfg.maps[0].scenarios[0].path, sweep_data() + "/tiny-10-10-random-1.scen");
  EXPECT_EQ(cfg.maps[0].agents, (std::vector<int>{2, 4, 6}));
}

TEST(SweepConfig, IncludeLayersTopLevelKeys) {
  // layered.yaml includes base.yaml and replaces its agents and seeds.
  const SweepConfig cfg = load_sweep_config(sweep_data() + "/layered.yaml");
  EXPECT_EQ(cfg.maps.size(), 1u);
  EXPECT_EQ(cfg.maps[0].agents, (std::vector<int>{3}));
  EXPECT_EQ(cfg.seeds, (std::vector<uint64_t>{5, 6}));
  EXPECT_DOUBLE_EQ(cfg.time_limit_s, 2.0);  // from base.yaml
  ASSERT_EQ(cfg.includes.size(), 2u);
  EXPECT_THAT(cfg.includes[0], HasSubstr("base.yaml"));
}

TEST(SweepConfig, ErrorsInAnIncludedFileNameThatFile) {
  try {
    load_sweep_config(sweep_data() + "/bad-base-user.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad-base.yaml:3: 'repeats' expects an int >= 1, got 'x'"));
  }
}

TEST(SweepConfig, NaturalOrder) {
  EXPECT_TRUE(natural_less("a-2.scen", "a-10.scen"));
  EXPECT_FALSE(natural_less("a-10.scen", "a-2.scen"));
  EXPECT_TRUE(natural_less("a-1.scen", "b-1.scen"));
}

}  // namespace
}  // namespace mapfbench::testing
