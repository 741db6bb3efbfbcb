// Solutions from sweeps (save_solutions: true | failed | none, in this process and in forked
// children, rewritten on resume) and the warm-up rule (once per instance and planner configuration
// in this process, before every run in a child).
#include "mapfbench/harness/sweep_solutions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "mapfbench/validator.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

namespace fs = std::filesystem;

// pibt solves the tiny instances; pibt-1 stops after one step, failing with a partial solution.
std::string config(const std::string& extra) {
  return tiny_header() +
         "agents: [4, 8]\n"
         "seeds: [0, 1]\n"
         "time_limit_s: 10\n" +
         extra +
         "planners:\n"
         "  - planner: pibt\n"
         "  - planner: pibt\n"
         "    label: pibt-1\n"
         "    params: {max_steps: 1}\n";
}

bool ok(const Json& r) { return r["success"].get<bool>() && r["valid"].get<bool>(); }

// Checks every record against its solution file: present exactly when `policy` keeps it, the
// valid solution for a success, the partial one (solved=0) for a failure.
void expect_solutions(const std::string& out, const std::string& policy) {
  const auto grid = std::make_shared<const Grid>(Grid::load(sweep_data() + "/tiny-10-10.map"));
  size_t files = 0;
  for (const auto& r : results_of(out)) {
    SCOPED_TRACE(r["label"].get<std::string>() + " " + r["run_id"].get<std::string>());
    const std::string name = solution_file_name(r["run_id"].get<std::string>());
    const bool kept = policy == "true" || (policy == "failed" && !ok(r));
    EXPECT_EQ(fs::exists(out + "/" + name), kept);
    if (!kept) {
      EXPECT_EQ(r["solution_file"], nullptr);
      continue;
    }
    ++files;
    EXPECT_EQ(r["solution_file"], name);
    const LacamResult lr = load_lacam(out + "/" + name, *grid);
    EXPECT_EQ(lr.solved, ok(r));
    EXPECT_EQ(int(lr.solution.size()) - 1, r["steps"].get<int>());
    const Instance inst =
        Instance::load(r["map"].get<std::string>(), r["scen"].get<std::string>(), r["agents"]);
    const auto v = validate(inst, lr.solution);
    if (ok(r)) {
      EXPECT_FALSE(v) << v->message;
      EXPECT_EQ(lr.soc, r["soc"].get<int64_t>());
    } else {
      ASSERT_TRUE(v);  // one step is not enough: the partial solution ends short of the goals
      EXPECT_EQ(v->kind, ViolationKind::goal_not_reached);
      EXPECT_EQ(lr.soc, 0);
    }
  }
  if (policy != "none") {
    EXPECT_GT(files, 0u);
  }
  // Atomic writes leave no temporary files behind.
  if (fs::exists(out + "/solutions")) {
    for (const auto& e : fs::directory_iterator(out + "/solutions"))
      EXPECT_EQ(e.path().extension(), ".txt") << e.path();
  }
}

TEST(SweepSolutions, TrueKeepsEveryRunsSolution) {
  const SweepConfig cfg = parse_cfg(config("save_solutions: true\n"));
  const std::string out = fresh_dir("sol-true");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  expect_solutions(out, "true");
}

TEST(SweepSolutions, FailedKeepsOnlyFailuresAlsoFromForkedChildren) {
  const SweepConfig cfg = parse_cfg(config("save_solutions: failed\nisolation: process\n"));
  const std::string out = fresh_dir("sol-failed");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  expect_solutions(out, "failed");
}

TEST(SweepSolutions, NoneByDefault) {
  const SweepConfig cfg = parse_cfg(config(""));
  EXPECT_EQ(cfg.save_solutions, "none");
  const std::string out = fresh_dir("sol-none");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  expect_solutions(out, "none");
  EXPECT_FALSE(fs::exists(out + "/solutions"));
}

TEST(SweepSolutions, ResumeRewritesTheSolutionOfARunItReruns) {
  const SweepConfig cfg = parse_cfg(config("save_solutions: true\n"));
  const std::string out = fresh_dir("sol-resume");
  const SweepPlan plan = expand_sweep(cfg, out);
  run_quiet(cfg, plan, out);
  // A kill after the last run's file was written but before its record: the record is gone and
  // the file holds whatever (here: garbage).
  const auto records = results_of(out);
  std::string text;
  for (size_t i = 0; i + 1 < records.size(); ++i) text += records[i].dump() + "\n";
  std::ofstream(out + "/results.jsonl", std::ios::trunc) << text;
  const std::string last = out + "/" + solution_file_name(records.back()["run_id"]);
  std::ofstream(last, std::ios::trunc) << "garbage\n";
  EXPECT_EQ(run_quiet(cfg, plan, out, /*resume=*/true).ran, 1u);
  EXPECT_EQ(results_of(out).size(), plan.runs.size());
  expect_solutions(out, "true");
}

TEST(SweepSolutions, BadValuesNameTheKey) {
  auto error_of = [](const std::string& text) {
    try {
      parse_cfg(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nsave_solutions: some\nplanners: [{planner: "
                                     "pibt}]\n"),
            "cfg.yaml:4: 'save_solutions' expects true, failed or none, got 'some'");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nwarmup: often\nplanners: [{planner: pibt}]\n"),
            "cfg.yaml:4: 'warmup' expects true or false, got 'often'");
  EXPECT_EQ(parse_cfg(tiny_header() + "agents: [2]\nsave_solutions: false\nplanners: "
                                      "[{planner: pibt}]\n")
                .save_solutions,
            "none");
}

// run_id -> warmup_ms of each record, in execution order.
std::vector<std::pair<Json, Json>> warm_ups(const std::string& out) {
  std::vector<std::pair<Json, Json>> v;
  for (const auto& r : results_of(out)) v.emplace_back(r, r["warmup_ms"]);
  return v;
}

TEST(SweepWarmUp, InProcessOncePerInstanceAndVariant) {
  const SweepConfig cfg = parse_cfg(config(""));
  EXPECT_TRUE(cfg.warmup);
  const std::string out = fresh_dir("warm-in");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  std::map<std::string, int> seen;  // instance + label -> runs so far
  for (const auto& [r, warm] : warm_ups(out)) {
    const std::string key =
        r["scen"].get<std::string>() + r["agents"].dump() + r["label"].get<std::string>();
    // Seed 0 comes first: the instance's first run with this variant warms up, seed 1 does not.
    EXPECT_EQ(warm.is_number(), seen[key]++ == 0) << r.dump();
  }
}

TEST(SweepWarmUp, CopiesOfARunUnderOtherLabelsShareOneWarmUp) {
  // Two labels that resolve to the same planner configuration (they differ only in their time
  // limit) are one configuration to warm up: only the first label's first run warms up, so the
  // second label's first run is timed like a repeat, not like a fresh start.
  const SweepConfig cfg = parse_cfg(tiny_header() +
                                    "agents: [4]\n"
                                    "seeds: [0, 1]\n"
                                    "planners:\n"
                                    "  - {planner: pibt, label: a, time_limit_s: 10}\n"
                                    "  - {planner: pibt, label: b, time_limit_s: 11}\n"
                                    "  - {planner: pibt, label: c, params: {max_steps: 1}}\n");
  const std::string out = fresh_dir("warm-copies");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  std::map<std::string, std::map<std::string, int>> warmed;  // scenario -> label -> warm-ups
  for (const auto& [r, warm] : warm_ups(out))
    warmed[r["scen"].get<std::string>()][r["label"].get<std::string>()] += warm.is_number();
  ASSERT_GE(warmed.size(), 2u);
  for (auto& [scen, labels] : warmed) {
    SCOPED_TRACE(scen);
    EXPECT_EQ(labels["a"], 1);  // a runs first
    EXPECT_EQ(labels["b"], 0);
    EXPECT_EQ(labels["c"], 1);  // other parameters: a configuration of its own
  }
}

TEST(SweepWarmUp, EveryForkedChildWarmsUpAndFalseTurnsItOff) {
  const SweepConfig process = parse_cfg(config("isolation: process\n"));
  const std::string a = fresh_dir("warm-child");
  run_quiet(process, expand_sweep(process, a), a);
  for (const auto& [r, warm] : warm_ups(a)) EXPECT_TRUE(warm.is_number()) << r.dump();
  const SweepConfig off = parse_cfg(config("warmup: false\n"));
  const std::string b = fresh_dir("warm-off");
  run_quiet(off, expand_sweep(off, b), b);
  for (const auto& [r, warm] : warm_ups(b)) EXPECT_EQ(warm, nullptr) << r.dump();
}

}  // namespace
}  // namespace mapfbench::testing
