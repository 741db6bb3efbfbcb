// The sweep's `lifelong:` section: what it expands to, its errors (file, line, key), and a
// whole lifelong sweep run in both isolation modes.
#include <gtest/gtest.h>

#include "mapfbench/error.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

std::string error_of(const std::string& text) {
  try {
    const SweepConfig cfg = parse_cfg(text);
    expand_sweep(cfg, fresh_dir("sweep-lifelong-cfg"));
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// The tiny LoRR problem, relative to tests/data/sweep (where cfg.yaml is taken to live).
const std::string kProblem = "../lifelong/tiny.domain/tiny_4.json";

TEST(SweepLifelong, ExpandsProblemsAndGeneratedInstances) {
  const SweepConfig cfg = parse_cfg(
      "maps: [tiny-10-10.map, {generate: random, width: 12, height: 12, seed: 1}]\n"
      "agents: [3, 6]\n"
      "seeds: [0, 1]\n"
      "lifelong:\n"
      "  steps: 40\n"
      "  scheduler: {name: greedy, whole_task: true}\n"
      "  problems: ['" +
      kProblem + "', {path: '" + kProblem +
      "', agents: [2, 5]}]\n"
      "  tasks: {seeds: [7, 8], errands: 2, reveal: 2}\n"
      "horizons: [3, 5]\n"
      "planners: [{planner: pibt}, {planner: fhhf}]\n");
  ASSERT_TRUE(cfg.lifelong.has_value());
  EXPECT_EQ(cfg.lifelong->steps, 40);
  EXPECT_EQ(cfg.lifelong->problems.size(), 2u);
  const SweepPlan plan = expand_sweep(cfg, fresh_dir("sweep-lifelong-expand"));
  // Instances: 1 + 2 problem ones, 2 maps x 2 N x 2 task seeds = 8 generated; x 2 seeds; x 3
  // planner variants (pibt, fhhf at H = 3 and 5).
  EXPECT_EQ(plan.runs.size(), size_t((3 + 8) * 2 * 3));
  const SweepRun& first = plan.runs.front();
  ASSERT_TRUE(first.spec.lifelong.has_value());
  EXPECT_EQ(first.spec.lifelong->steps, 40);
  EXPECT_EQ(first.spec.lifelong->scheduler, "greedy");
  ASSERT_EQ(first.spec.lifelong->scheduler_params.size(), 1u);
  EXPECT_EQ(first.spec.lifelong->scheduler_params[0].first, "whole_task");
  EXPECT_EQ(first.map_name, "tiny_4");
  int generated = 0;
  for (const auto& r : plan.runs)
    if (r.spec.lifelong->problem.empty()) {
      ++generated;
      EXPECT_EQ(r.spec.lifelong->generator.errands, 2);
      EXPECT_EQ(r.spec.lifelong->generator.reveal, 2.0);
      EXPECT_EQ(r.spec.agents, r.spec.lifelong->generator.agents);
    }
  EXPECT_EQ(generated, 8 * 2 * 3);
  EXPECT_NE(describe_run(plan, first).find("T=40"), std::string::npos);
}

TEST(SweepLifelong, Errors) {
  const std::string planners = "planners: [{planner: pibt}]\n";
  EXPECT_EQ(error_of("lifelong: {problems: ['" + kProblem + "']}\n" + planners),
            "cfg.yaml:1: 'lifelong' needs 'steps' (the timesteps every run simulates)");
  EXPECT_EQ(error_of("lifelong: {steps: 10, problem: x}\n" + planners),
            "cfg.yaml:1: unknown key 'problem' in 'lifelong'; accepted: steps, scheduler, "
            "problems, tasks");
  EXPECT_EQ(error_of("lifelong: {steps: 10}\n" + planners),
            "cfg.yaml:1: a lifelong sweep needs 'lifelong.problems' or 'maps' to run on");
  EXPECT_EQ(error_of("lifelong: {steps: 10}\n" + tiny_header() + "agents: [2]\n" + planners),
            "cfg.yaml:3: 'scenarios' does not apply to a lifelong sweep: tasks come from "
            "'lifelong.tasks' (or the problems' task files)");
  EXPECT_EQ(error_of("lifelong: {steps: 10, problems: [nope.json]}\n" + planners),
            "cfg.yaml:1: 'lifelong.problems[0]': no such file '" + sweep_data() + "/nope.json'");
  EXPECT_EQ(error_of("lifelong:\n  steps: 10\n  problems: ['" + kProblem +
                     "']\nplanners: [{planner: lacam}]\n"),
            "cfg.yaml:4: planners[0] ('lacam'): planner 'lacam' cannot run lifelong MAPF: it is "
            "not an online planner that accepts new goals between steps");
  EXPECT_EQ(error_of("lifelong:\n  steps: 10\n  problems: ['" + kProblem +
                     "']\n  scheduler: {name: greedy, radius: 2}\n" + planners),
            "cfg.yaml:4: scheduler 'greedy': unknown parameter 'radius'; accepted: whole_task");
  EXPECT_EQ(error_of("lifelong:\n  steps: 10\n  problems: ['" + kProblem +
                     "']\n  scheduler: nearest\n" + planners),
            "cfg.yaml:2: unknown scheduler 'nearest'; available: fcfs, greedy, test_double");
  EXPECT_EQ(
      error_of("lifelong:\n  steps: 10\n  problems: ['" + kProblem +
               "']\nplanners:\n  - planner: pibt\n  - planner: fhhf\n    budget: {match: pibt}\n"),
      "cfg.yaml:6: planners[1] ('fhhf'): matched budgets do not apply to a lifelong sweep");
  EXPECT_EQ(
      error_of("lifelong: {steps: 10, tasks: {reveal: 0}}\nmaps: [tiny-10-10.map]\nagents: [2]\n" +
               planners),
      "cfg.yaml:1: 'lifelong.tasks.reveal' expects a float > 0, got 0");
}

TEST(SweepLifelong, RunsAndResumes) {
  for (const char* isolation : {"none", "process"}) {
    SCOPED_TRACE(isolation);
    const SweepConfig cfg =
        parse_cfg(std::string("isolation: ") + isolation +
                  "\nmaps: [{generate: random, width: 12, height: 12, seed: 1}]\n"
                  "agents: [4]\n"
                  "lifelong: {steps: 30, problems: ['" +
                  kProblem +
                  "']}\n"
                  "planners: [{planner: pibt}, {planner: windowed}]\n");
    const std::string out = fresh_dir(std::string("sweep-lifelong-run-") + isolation);
    const SweepPlan plan = expand_sweep(cfg, out);
    ASSERT_EQ(plan.runs.size(), 4u);
    const SweepSummary s = run_quiet(cfg, plan, out);
    EXPECT_EQ(s.ran, 4u);
    EXPECT_EQ(s.failed, 0u);
    const auto records = results_of(out);
    ASSERT_EQ(records.size(), 4u);
    for (const auto& r : records) {
      EXPECT_EQ(r["mode"], "lifelong");
      EXPECT_EQ(r["status"], "completed") << r.dump();
      EXPECT_EQ(r["steps"], 30);
      EXPECT_TRUE(r["throughput"].is_number());
    }
    // Everything is recorded: a resume runs nothing more.
    EXPECT_EQ(run_quiet(cfg, plan, out, /*resume=*/true).ran, 0u);
  }
}

}  // namespace
}  // namespace mapfbench::testing
