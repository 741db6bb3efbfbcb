// One run end to end (the harness behind `solve` and every sweep run): the result record, and
// that a planner's claims are never trusted (an invalid "solved" counts as failed, a throwing
// planner is recorded, bad parameters are bad input).
#include "mapfbench/harness/run.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/online_planner.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

// Claims success with the starts as the whole solution (never valid unless starts == goals).
class TestLiarPlanner final : public Planner {
 public:
  TestLiarPlanner(Params&, const Context&) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance& inst, const Budget&, Observer&) override {
    PlanResult r;
    r.status = Status::solved;
    r.solution = {inst.starts, inst.goals};
    return r;
  }
};

class TestThrowingPlanner final : public Planner {
 public:
  TestThrowingPlanner(Params&, const Context&) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance&, const Budget&, Observer&) override {
    throw std::runtime_error("boom");
  }
};

// Walks each agent greedily toward its goal (fine for one agent), sleeping `sleep_ms` per step:
// a step is then surely longer than a step limit below that.
class TestSlowStepsPlanner final : public OnlinePlanner {
 public:
  TestSlowStepsPlanner(Params& p, const Context&)
      : sleep_ms_(p.get<int>("sleep_ms", 0, "sleep per step (ms)", at_least(0))) {}
  void reset(const Instance& instance) override {
    inst_ = &instance;
    dist_ = std::make_unique<DistanceTable>(*instance.grid, instance.goals);
    cur_ = instance.starts;
  }
  const Config& step(const Budget&) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms_));
    for (int i = 0; i < inst_->num_agents(); ++i)
      for (int32_t v : inst_->grid->neighbors(cur_[size_t(i)]))
        if (dist_->get(i, v) < dist_->get(i, cur_[size_t(i)])) cur_[size_t(i)] = v;
    return cur_;
  }
  const Config& current() const override { return cur_; }
  bool done() const override { return cur_ == inst_->goals; }
  int max_steps() const override { return 1000; }

 private:
  int sleep_ms_;
  const Instance* inst_ = nullptr;
  std::unique_ptr<DistanceTable> dist_;
  Config cur_;
};

}  // namespace

// test_* planners exist only in the test binary; the conformance test skips them.
MAPFBENCH_REGISTER(Planner, TestLiarPlanner, "test_liar", "claims solved with a jump (tests only)")
MAPFBENCH_REGISTER(Planner, TestThrowingPlanner, "test_throws", "throws from solve (tests only)")
MAPFBENCH_REGISTER(Planner, TestSlowStepsPlanner, "test_slow_steps",
                   "an online planner that sleeps in every step (tests only)")

namespace {

// One agent along the corridor (two agents need to pass in the pocket, which classic PIBT cannot
// do; tests/baselines covers that).
RunSpec corridor_spec(const std::string& planner) {
  RunSpec s;
  s.planner = planner;
  s.map_path = testing::data_path("corridor.map");
  s.scen_path = testing::data_path("corridor.scen");
  s.agents = 1;
  s.seed = 1;
  s.time_limit_s = 30;
  return s;
}

TEST(RunOne, PibtOnTheCorridorGivesACompleteRecord) {
  const RunOutcome out = run_one(corridor_spec("pibt"));
  const Json& r = out.record;
  for (const char* key :
       {"run_id",  "planner",     "components",  "params",      "map",      "scen",
        "agents",  "seed",        "horizon",     "threads",     "success",  "valid",
        "tnbe_ms", "total_ms",    "soc",         "soc_lb",      "makespan", "makespan_lb",
        "steps",   "step_ms_p50", "step_ms_p99", "step_ms_max", "stats",    "git_rev",
        "host",    "build_type"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_EQ(r["status"], "solved");
  EXPECT_TRUE(r["success"].get<bool>());
  EXPECT_TRUE(r["valid"].get<bool>());
  EXPECT_EQ(r["soc_lb"], 6);
  EXPECT_EQ(r["makespan_lb"], 6);
  EXPECT_EQ(r["soc"], 6);
  EXPECT_EQ(r["makespan"], 6);
  EXPECT_EQ(r["steps"], 6);
  // PIBT is timed as a one-shot baseline: TNBE is when its solution exists, recorded with the
  // solution's real SOC; it has no per-step times.
  ASSERT_EQ(r["stats"]["improvements"].size(), 1u);
  EXPECT_EQ(r["stats"]["improvements"][0][1], 6);
  EXPECT_EQ(r["stats"]["improvements"][0][0], r["tnbe_ms"]);
  EXPECT_TRUE(r["step_ms_p50"].is_null());
  EXPECT_EQ(r["params"]["max_steps"], 100000);
  EXPECT_FALSE(out.solution.empty());
  EXPECT_EQ(r["run_id"], make_run_id(corridor_spec("pibt"), r["params"]));
}

TEST(RunOne, AnInvalidSolvedSolutionIsAFailure) {
  const Json r = run_one(corridor_spec("test_liar")).record;
  EXPECT_EQ(r["status"], "failed");
  EXPECT_FALSE(r["success"].get<bool>());
  EXPECT_FALSE(r["valid"].get<bool>());
  EXPECT_EQ(r["error"],
            "invalid solution (jump): agent 0 jumps from (0,1) to (6,1) between t=0 and t=1");
}

TEST(RunOne, AThrowingPlannerIsRecorded) {
  const Json r = run_one(corridor_spec("test_throws")).record;
  EXPECT_EQ(r["status"], "error");
  EXPECT_EQ(r["error"], "planner threw: boom");
  EXPECT_FALSE(r["success"].get<bool>());
}

TEST(RunOne, BadParametersAreBadInput) {
  RunSpec s = corridor_spec("pibt");
  s.params.emplace_back("max_step", YAML::Node(5));
  s.param_sources.push_back("--set max_step");
  // The accepted keys are whatever pibt declares (read from it, so new parameters keep this
  // test true).
  Params defaults;
  Registry<Planner>::instance().create("pibt", defaults, Context{});
  std::string accepted;
  for (const auto& spec : defaults.specs()) accepted += (accepted.empty() ? "" : ", ") + spec.key;
  EXPECT_NE(accepted.find("max_steps"), std::string::npos);
  try {
    run_one(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "--set max_step: planner 'pibt': unknown parameter 'max_step'; accepted: " + accepted);
  }
}

TEST(RunOne, AFailedRunCountsTheStepsItReturnedAndKeepsThem) {
  // The schema: `steps` is the returned solution's length, solved or not (how far a failed run
  // got); the partial solution is kept for the solution files, never as a valid one.
  RunSpec s;
  s.planner = "pibt";
  s.params.emplace_back("max_steps", YAML::Node(2));
  s.param_sources.push_back("test");
  s.map_path = testing::data_path("empty-8-8.map");
  s.scen_path = testing::data_path("empty-8-8-random-1.scen");
  s.agents = 8;
  const RunOutcome out = run_one(s);
  EXPECT_EQ(out.record["status"], "failed");
  EXPECT_EQ(out.record["steps"], 2);
  EXPECT_EQ(out.record["soc"], nullptr);
  EXPECT_TRUE(out.solution.empty());
  EXPECT_EQ(out.partial.size(), 3u);
  EXPECT_EQ(out.record["stats"]["improvements"], Json::array());
}

TEST(RunOne, OnlinePlannersRecordAnEmptyImprovementsList) {
  RunSpec s = corridor_spec("fhhf");
  const Json r = run_one(s).record;
  EXPECT_TRUE(r["success"].get<bool>()) << r.dump();
  EXPECT_EQ(r["stats"]["improvements"], Json::array());
  EXPECT_TRUE(r["stats"]["page_faults"].is_number_integer());
}

TEST(RunOne, AWarmUpSolvesFirstAndLeavesTheResultAlone) {
  RunSpec s = corridor_spec("pibt");
  const Json cold = run_one(s).record;
  s.warm_up = true;
  const Json warm = run_one(s).record;
  EXPECT_EQ(cold["warmup_ms"], nullptr);
  ASSERT_TRUE(warm["warmup_ms"].is_number());
  EXPECT_GT(warm["warmup_ms"].get<double>(), 0.0);
  // The same run (the warm-up is how it is timed, not what it is), with the same result.
  EXPECT_EQ(warm["run_id"], cold["run_id"]);
  EXPECT_EQ(warm["soc"], cold["soc"]);
  EXPECT_EQ(warm["steps"], cold["steps"]);
}

TEST(RunOne, StepsOverTheStepTimeLimitAreCountedAsOverruns) {
  RunSpec spec = corridor_spec("test_slow_steps");
  spec.params.emplace_back("sleep_ms", YAML::Node(3));
  const Json none = run_one(spec).record;
  EXPECT_EQ(none["status"], "solved");
  EXPECT_TRUE(none["step_time_limit_ms"].is_null());
  EXPECT_TRUE(none["step_overruns"].is_null());

  spec.step_time_limit_ms = 1;  // every 3 ms step is over it
  const Json over = run_one(spec).record;
  EXPECT_EQ(over["status"], "solved");
  EXPECT_EQ(over["step_time_limit_ms"], 1.0);
  EXPECT_EQ(over["steps"], 6);
  EXPECT_EQ(over["step_overruns"], 6);
  EXPECT_NE(over["run_id"], none["run_id"]);

  spec.step_time_limit_ms = 60000;
  EXPECT_EQ(run_one(spec).record["step_overruns"], 0);
  // Offline planners have no steps to count.
  RunSpec offline = corridor_spec("lacam");
  offline.step_time_limit_ms = 1;
  EXPECT_TRUE(run_one(offline).record["step_overruns"].is_null());
}

TEST(RunOne, RunIdDependsOnWhatDeterminesTheResult) {
  const RunSpec a = corridor_spec("pibt");
  RunSpec b = a;
  b.seed = 2;
  const Json params = {{"max_steps", 100000}};
  EXPECT_EQ(make_run_id(a, params), make_run_id(a, params));
  EXPECT_NE(make_run_id(a, params), make_run_id(b, params));
  EXPECT_NE(make_run_id(a, params), make_run_id(a, Json{{"max_steps", 5}}));
}

}  // namespace
}  // namespace mapfbench
