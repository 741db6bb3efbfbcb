// Lifelong runs end to end: every planner that accepts goal changes runs valid steps (checked
// again by the independent validator over the whole executed solution), deterministically at
// any thread count; tasks finished are recounted by an independent implementation of the rules;
// invalid steps, bad schedulers, planners that cannot run lifelong and overruns are recorded.
#include "mapfbench/harness/lifelong_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/generators.hpp"
#include "mapfbench/online_planner.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/task_scheduler.hpp"
#include "mapfbench/validator.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

// Moves every agent onto its goal in one jump: an invalid step as soon as a goal is not adjacent.
class TestJumperPlanner final : public OnlinePlanner {
 public:
  TestJumperPlanner(Params&, const Context&) {}
  Capabilities capabilities() const override {
    Capabilities c = OnlinePlanner::capabilities();
    c.goal_changes = true;
    return c;
  }
  void reset(const Instance& inst) override {
    cur_ = inst.starts;
    goals_ = inst.goals;
  }
  void set_goals(std::span<const int32_t> goals) override {
    goals_.assign(goals.begin(), goals.end());
  }
  const Config& step(const Budget&) override {
    cur_ = goals_;
    return cur_;
  }
  const Config& current() const override { return cur_; }
  bool done() const override { return cur_ == goals_; }
  int max_steps() const override { return 1000; }

 private:
  Config cur_, goals_;
};

// Waits in place, sleeping `sleep_ms` per step: every step is then surely over a 1 ms limit.
class TestSleeperPlanner final : public OnlinePlanner {
 public:
  TestSleeperPlanner(Params& p, const Context&)
      : sleep_ms_(p.get<int>("sleep_ms", 3, "sleep per step (ms)", at_least(0))) {}
  Capabilities capabilities() const override {
    Capabilities c = OnlinePlanner::capabilities();
    c.goal_changes = true;
    return c;
  }
  void reset(const Instance& inst) override { cur_ = inst.starts; }
  void set_goals(std::span<const int32_t>) override {}
  const Config& step(const Budget&) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms_));
    return cur_;
  }
  const Config& current() const override { return cur_; }
  bool done() const override { return false; }
  int max_steps() const override { return 1000; }

 private:
  int sleep_ms_;
  Config cur_;
};

// Gives every free agent the oldest open task: the same task twice when two agents are free.
class TestDoubleScheduler final : public TaskScheduler {
 public:
  TestDoubleScheduler(Params&, const Context&) {}
  void assign(const SchedulingState& s, std::vector<TaskAssignment>& out) override {
    for (int a : s.free_agents) out.push_back({a, 0});
  }
};

}  // namespace

MAPFBENCH_REGISTER(Planner, TestJumperPlanner, "test_lifelong_jumper",
                   "jumps every agent to its goal (tests only)")
MAPFBENCH_REGISTER(Planner, TestSleeperPlanner, "test_lifelong_sleeper",
                   "waits and sleeps in every step (tests only)")
MAPFBENCH_REGISTER(TaskScheduler, TestDoubleScheduler, "test_double",
                   "assigns one task to every free agent (tests only)")

namespace {

std::string write_random_map() {
  static const std::string path = [] {
    const std::string p =
        ::testing::TempDir() + "/lifelong-random-16-16-" + std::to_string(::getpid()) + ".map";
    generate_random_map(16, 16, 0.15, 2).save(p);
    return p;
  }();
  return path;
}

RunSpec generated_spec(const std::string& planner, int agents, int steps,
                       const std::string& scheduler = "greedy") {
  RunSpec spec;
  spec.planner = planner;
  spec.map_path = write_random_map();
  spec.time_limit_s = 120;
  LifelongSpec l;
  l.generator.agents = agents;
  l.generator.seed = 4;
  l.generator.errands = 2;
  l.steps = steps;
  l.scheduler = scheduler;
  l.keep_solution = true;
  spec.lifelong = l;
  return spec;
}

// The rules of lifelong MAPF with first-come-first-served scheduling, written again from the
// start kit's description (not with TaskPool), to recount what a run finished.
struct Recount {
  int64_t tasks = 0, errands = 0;
};
Recount recount_fcfs(const LifelongInstance& inst, const Solution& sol) {
  const int n = inst.num_agents(), m = inst.num_tasks();
  std::vector<int> task(size_t(n), -1), next(size_t(n), 0), queue;
  std::vector<int> open;  // task ids, oldest first
  int revealed = 0, held = 0;
  for (int a = 0; a < n; ++a) queue.push_back(a);
  auto reveal = [&] {
    while (held + int(open.size()) < inst.reveal) open.push_back(revealed++);
  };
  auto schedule = [&] {
    while (!queue.empty() && !open.empty()) {
      task[size_t(queue.front())] = open.front();
      next[size_t(queue.front())] = 0;
      queue.erase(queue.begin());
      open.erase(open.begin());
      ++held;
    }
  };
  Recount r;
  reveal();
  for (size_t t = 1; t < sol.size(); ++t) {
    schedule();
    for (int a = 0; a < n; ++a) {
      if (task[size_t(a)] < 0) continue;
      const auto errands = inst.task(task[size_t(a)] % m);
      if (sol[t][size_t(a)] != errands[size_t(next[size_t(a)])]) continue;
      ++r.errands;
      if (++next[size_t(a)] == int(errands.size())) {
        ++r.tasks;
        task[size_t(a)] = -1;
        --held;
        queue.push_back(a);
      }
    }
    reveal();
  }
  return r;
}

// The executed solution, checked whole by the validator: an instance whose goals are where the
// agents ended makes validate() check every transition.
void expect_valid(const LifelongOutcome& out) {
  ASSERT_FALSE(out.solution.empty());
  Instance as_run;
  as_run.grid = out.instance->grid;
  as_run.starts = out.instance->starts;
  as_run.goals = out.solution.back();
  const auto v = validate(as_run, out.solution);
  EXPECT_FALSE(v.has_value()) << v->message;
}

std::vector<std::string> lifelong_planners() {
  std::vector<std::string> out;
  for (const auto& name : Registry<Planner>::instance().names()) {
    if (name.rfind("test_", 0) == 0) continue;
    Params p;
    auto planner = Registry<Planner>::instance().create(name, p, Context{});
    if (dynamic_cast<OnlinePlanner*>(planner.get()) && planner->capabilities().goal_changes)
      out.push_back(name);
  }
  return out;
}

TEST(LifelongRun, TheBuiltInLifelongPlanners) {
  const auto names = lifelong_planners();
  for (const char* expected : {"fhhf", "pibt", "windowed"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

TEST(LifelongRun, EveryLifelongPlannerRunsValidStepsAndFinishesTasks) {
  for (const auto& name : lifelong_planners()) {
    SCOPED_TRACE(name);
    RunSpec spec = generated_spec(name, 24, 300, "fcfs");
    const LifelongOutcome out = run_lifelong(spec);
    const Json& r = out.record;
    EXPECT_EQ(r["status"], "completed") << r.dump();
    EXPECT_TRUE(r["success"].get<bool>());
    EXPECT_TRUE(r["valid"].get<bool>());
    EXPECT_EQ(r["steps"], 300);
    EXPECT_EQ(out.solution.size(), 301u);
    expect_valid(out);
    const Recount rc = recount_fcfs(*out.instance, out.solution);
    EXPECT_EQ(r["tasks_finished"].get<int64_t>(), rc.tasks);
    EXPECT_EQ(r["errands_finished"].get<int64_t>(), rc.errands);
    // 24 agents on a 16 x 16 map finish tasks in 300 steps, whatever the planner.
    EXPECT_GT(rc.tasks, 20);
    EXPECT_DOUBLE_EQ(r["throughput"].get<double>(), double(rc.tasks) / 300.0);
    EXPECT_TRUE(r["tnbe_ms"].is_number());
    EXPECT_TRUE(r["step_ms_p99"].is_number());
    EXPECT_TRUE(r["step_overruns"].is_null());  // no step limit
  }
}

// The goal changes kept with the solution (what the replay draws) are the goals the planner was
// handed: replaying them from the first goals, every finished errand is the goal the agent was
// moving to, and a goal changes only when its agent has just finished an errand.
TEST(LifelongRun, GoalChangesAreTheGoalsHandedOverAsErrandsAreFinished) {
  const LifelongOutcome out = run_lifelong(generated_spec("pibt", 24, 300));
  ASSERT_EQ(out.record["status"], "completed");
  const LifelongInstance& inst = *out.instance;
  ASSERT_FALSE(out.goal_changes.empty());
  ASSERT_FALSE(out.events.empty());
  Config goal = out.first_goals;
  size_t c = 0, e = 0;
  int matched = 0;
  for (int t = 1; t <= 300; ++t) {
    for (; e < out.events.size() && out.events[e].t == t; ++e) {
      const auto& ev = out.events[e];
      const int32_t cell = inst.task(ev.task % inst.num_tasks())[size_t(ev.errand)];
      EXPECT_EQ(goal[size_t(ev.agent)], cell) << "t=" << t << " agent " << ev.agent;
      EXPECT_EQ(out.solution[size_t(t)][size_t(ev.agent)], cell);
    }
    for (; c < out.goal_changes.size() && out.goal_changes[c].t == t; ++c) {
      const GoalChange& g = out.goal_changes[c];
      ASSERT_GE(g.agent, 0);
      ASSERT_LT(g.agent, 24);
      EXPECT_NE(goal[size_t(g.agent)], g.cell) << "a change that changes nothing";
      goal[size_t(g.agent)] = g.cell;
      const bool finished = std::any_of(out.events.begin(), out.events.end(), [&](const auto& x) {
        return x.t == t && x.agent == g.agent;
      });
      EXPECT_TRUE(finished) << "agent " << g.agent << "'s goal changed at t=" << t
                            << " without a finished errand";
      matched += finished;
    }
  }
  EXPECT_EQ(c, out.goal_changes.size()) << "changes out of time order or after the last step";
  EXPECT_EQ(e, out.events.size());
  // Nearly every finished errand hands over a new goal (not when the next errand is the cell
  // the agent stands on, or at the last step).
  EXPECT_GE(matched, int(out.events.size()) * 9 / 10);
}

// FHHF's livelock guard watches the sum of goal distances for a new minimum; new goals make
// that sum jump, so a lifelong run re-bases it at every goal change. Without that the guard
// would hand every 30th step to the fallback in a run that finishes tasks all the time.
TEST(LifelongRun, NewGoalsDoNotLookLikeALivelockToFhhf) {
  const LifelongOutcome out = run_lifelong(generated_spec("fhhf", 24, 300));
  const Json& r = out.record;
  ASSERT_EQ(r["status"], "completed") << r.dump();
  EXPECT_GT(r["tasks_finished"].get<int64_t>(), 20);
  EXPECT_EQ(r["stats"]["stall_fallbacks"], 0) << r["stats"].dump();
  EXPECT_EQ(r["stats"]["fallback_held_steps"], 0) << r["stats"].dump();
  expect_valid(out);
}

TEST(LifelongRun, SameSeedSameRunAtAnyThreadCount) {
  for (const auto& name : lifelong_planners()) {
    SCOPED_TRACE(name);
    RunSpec spec = generated_spec(name, 30, 150);
    spec.threads = 1;
    const LifelongOutcome one = run_lifelong(spec);
    spec.threads = 2;
    const LifelongOutcome two = run_lifelong(spec);
    EXPECT_EQ(one.solution, two.solution);
    EXPECT_EQ(one.record["tasks_finished"], two.record["tasks_finished"]);
  }
}

TEST(LifelongRun, TheLorrProblemRecordsWhatIsNotSimulated) {
  RunSpec spec;
  spec.planner = "pibt";
  LifelongSpec l;
  l.problem = testing::data_path("lifelong/tiny.domain/tiny_4.json");
  l.steps = 100;
  spec.lifelong = l;
  const LifelongOutcome out = run_lifelong(spec);
  const Json& r = out.record;
  EXPECT_EQ(r["mode"], "lifelong");
  EXPECT_EQ(r["status"], "completed") << r.dump();
  EXPECT_EQ(r["agents"], 4);
  EXPECT_EQ(r["reveal"], 6);
  EXPECT_EQ(r["map_name"], "tiny-8-6");
  EXPECT_EQ(r["scheduler"], "greedy");
  EXPECT_EQ(r["scheduler_params"], Json::parse(R"({"whole_task": false})"));
  ASSERT_EQ(r["notes"].size(), 3u);
  EXPECT_EQ(r["notes"][1].get<std::string>().substr(0, 7), "delays:");
  EXPECT_GT(r["tasks_finished"].get<int64_t>(), 0);
  EXPECT_EQ(r["tasks_revealed"].get<int64_t>(), r["tasks_finished"].get<int64_t>() + 6);
}

TEST(LifelongRun, AnInvalidStepEndsTheRunAsFailed) {
  const LifelongOutcome out = run_lifelong(generated_spec("test_lifelong_jumper", 6, 50));
  const Json& r = out.record;
  EXPECT_EQ(r["status"], "failed");
  EXPECT_FALSE(r["success"].get<bool>());
  EXPECT_FALSE(r["valid"].get<bool>());
  EXPECT_EQ(r["error"].get<std::string>().rfind("planner produced an invalid step: ", 0), 0u)
      << r["error"];
  EXPECT_EQ(r["steps"], 0);
}

TEST(LifelongRun, ASchedulerTheTaskPoolRefusesIsRecorded) {
  const Json r = run_lifelong(generated_spec("pibt", 6, 50, "test_double")).record;
  EXPECT_EQ(r["status"], "error");
  EXPECT_EQ(r["error"], "scheduler: assigns task 0 to two agents at once");
}

TEST(LifelongRun, PlannersThatCannotRunLifelongAreBadInput) {
  try {
    run_lifelong(generated_spec("lacam", 6, 50));
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("planner 'lacam' cannot run lifelong MAPF: it is not an online planner that "
                      "accepts new goals between steps; planners that do: ",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("fhhf"), std::string::npos);
    EXPECT_NE(m.find("windowed"), std::string::npos);
  }
}

TEST(LifelongRun, BadSchedulerNamesAndParameters) {
  RunSpec spec = generated_spec("pibt", 6, 50, "nearest");
  try {
    run_lifelong(spec);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("unknown scheduler 'nearest'; available: fcfs, greedy", 0), 0u)
        << e.what();
  }
  spec.lifelong->scheduler = "greedy";
  spec.lifelong->scheduler_params.emplace_back("radius", YAML::Node(3));
  spec.lifelong->scheduler_param_sources.push_back("--scheduler-set radius");
  EXPECT_THROW(run_lifelong(spec), Error);
}

TEST(LifelongRun, OverrunsAreCounted) {
  RunSpec spec = generated_spec("test_lifelong_sleeper", 4, 5);
  spec.step_time_limit_ms = 1.0;
  const Json r = run_lifelong(spec).record;
  EXPECT_EQ(r["step_overruns"], 5);
  EXPECT_EQ(r["step_time_limit_ms"], 1.0);
}

TEST(LifelongRun, RunIdsDependOnTheLifelongSettings) {
  RunSpec a = generated_spec("pibt", 6, 50);
  RunSpec b = a;
  b.lifelong->steps = 60;
  RunSpec c = a;
  c.lifelong->scheduler = "fcfs";
  const Json params = resolve_planner(a).params;
  EXPECT_NE(make_run_id(a, params), make_run_id(b, params));
  EXPECT_NE(make_run_id(a, params), make_run_id(c, params));
  EXPECT_EQ(make_run_id(a, params), make_run_id(a, params));
}

TEST(LifelongRun, RunOneDispatchesLifelongSpecs) {
  const RunOutcome out = run_one(generated_spec("pibt", 6, 40));
  EXPECT_EQ(out.record["mode"], "lifelong");
  EXPECT_EQ(out.record["steps"], 40);
  const Json err = error_record(generated_spec("pibt", 6, 40), "abc", "bad");
  EXPECT_EQ(err["mode"], "lifelong");
  EXPECT_EQ(err["error"], "bad");
  EXPECT_FALSE(err["success"].get<bool>());
}

}  // namespace
}  // namespace mapfbench
