// The lifelong MAPF loop: schedule, set goals, step, check, count; and its record.
#include "mapfbench/harness/lifelong_run.hpp"

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <optional>

#include "mapfbench/error.hpp"
#include "mapfbench/observer.hpp"
#include "mapfbench/online_planner.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/task_scheduler.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench {

namespace {

namespace fs = std::filesystem;

const LifelongSpec& lifelong_of(const RunSpec& spec) {
  if (!spec.lifelong) throw Error("internal: a lifelong run without its lifelong settings");
  return *spec.lifelong;
}

struct ResolvedScheduler {
  std::unique_ptr<TaskScheduler> scheduler;
  Json params;
};

ResolvedScheduler resolve_scheduler(const RunSpec& spec) {
  const LifelongSpec& l = lifelong_of(spec);
  Params p = Params::from_yaml(YAML::Node(), "scheduler '" + l.scheduler + "'");
  for (size_t i = 0; i < l.scheduler_params.size(); ++i)
    p.set_node(l.scheduler_params[i].first, l.scheduler_params[i].second,
               i < l.scheduler_param_sources.size() ? l.scheduler_param_sources[i] : "");
  ResolvedScheduler r;
  r.scheduler = Registry<TaskScheduler>::instance().create(l.scheduler, p, Context{spec.seed, 1});
  p.finish();
  r.params = p.resolved();
  return r;
}

// The registered planners that run lifelong, for the message that refuses another one.
std::string lifelong_planner_names() {
  std::string out;
  for (const auto& name : Registry<Planner>::instance().names()) {
    try {
      Params p;
      auto planner = Registry<Planner>::instance().create(name, p, Context{});
      if (dynamic_cast<OnlinePlanner*>(planner.get()) && planner->capabilities().goal_changes)
        out += (out.empty() ? "" : ", ") + name;
    } catch (const std::exception&) {
      // A planner that cannot even be built with its defaults is no candidate.
    }
  }
  return out.empty() ? "(none)" : out;
}

Json keys_of(const LifelongInstance* inst, const RunSpec& spec) {
  const LifelongSpec& l = lifelong_of(spec);
  Json r = Json::object();
  r["problem"] = l.problem.empty() ? Json(nullptr) : Json(l.problem);
  r["tasks_seed"] = l.problem.empty() ? Json(l.generator.seed) : Json(nullptr);
  r["map"] = inst ? inst->map_path : spec.map_path;
  r["map_name"] = fs::path(inst ? inst->map_path : spec.map_path).stem().string();
  r["agents"] = inst ? inst->num_agents() : (l.problem.empty() ? l.generator.agents : l.agents);
  return r;
}

// Every key of a lifelong record, in the documented order, with nothing measured yet.
Json base_lifelong_record(const RunSpec& spec, const std::string& run_id, const Json& params,
                          const Json& components, const Json& scheduler_params,
                          const LifelongInstance* inst) {
  const LifelongSpec& l = lifelong_of(spec);
  const Json where = keys_of(inst, spec);
  Json r = Json::object();
  r["run_id"] = run_id;
  r["mode"] = "lifelong";
  r["planner"] = spec.planner;
  r["label"] = spec.label.empty() ? spec.planner : spec.label;
  r["components"] = components;
  r["params"] = params;
  r["scheduler"] = l.scheduler;
  r["scheduler_params"] = scheduler_params;
  r["problem"] = where["problem"];
  r["tasks_seed"] = where["tasks_seed"];
  r["map"] = where["map"];
  r["map_name"] = where["map_name"];
  r["agents"] = where["agents"];
  r["seed"] = spec.seed;
  r["horizon"] = params.contains("horizon") ? params["horizon"] : Json(nullptr);
  r["threads"] = spec.threads;
  r["threads_used"] = threads_used(spec.threads);
  r["time_limit_s"] = spec.time_limit_s;
  r["step_time_limit_ms"] =
      spec.step_time_limit_ms ? Json(*spec.step_time_limit_ms) : Json(nullptr);
  r["steps_limit"] = l.steps;
  r["reveal"] = inst ? Json(inst->reveal) : Json(nullptr);
  r["success"] = false;
  r["valid"] = false;
  r["status"] = "error";
  r["error"] = nullptr;
  r["tnbe_ms"] = nullptr;
  r["total_ms"] = nullptr;
  r["steps"] = 0;
  r["tasks_finished"] = 0;
  r["errands_finished"] = 0;
  r["tasks_revealed"] = 0;
  r["throughput"] = nullptr;
  for (const char* k : {"step_ms_p50", "step_ms_p99", "step_ms_max", "step_overruns"})
    r[k] = nullptr;
  r["notes"] = inst ? Json(inst->notes) : Json::array();
  r["stats"] = Json::object();
  r["git_rev"] = git_revision();
  r["host"] = host_name();
  r["build_type"] = build_type();
  return r;
}

// A scheduler that threw or made an assignment the task pool refuses (its message says which).
struct SchedulerFailure : Error {
  explicit SchedulerFailure(const std::string& what) : Error(what) {}
};

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// What the loop produced, for the record.
struct LoopResult {
  std::string status = "error";
  std::string error;
  bool valid = true;
  int steps = 0;
  double scheduler_ms_sum = 0, scheduler_ms_max = 0;
  int64_t free_agent_steps = 0;  // sum over steps of the agents without a task
  Json planner_stats = Json::object();
};

// The goals at step t that differ from those last handed over: the replay's goal changes.
void record_goal_changes(int t, const Config& goals, Config& handed, LifelongOutcome& out) {
  for (size_t a = 0; a < goals.size(); ++a) {
    if (goals[a] == handed[a]) continue;
    handed[a] = goals[a];
    out.goal_changes.push_back({t, int(a), goals[a]});
  }
}

}  // namespace

std::shared_ptr<const LifelongInstance> load_lifelong_instance(const RunSpec& spec) {
  const LifelongSpec& l = lifelong_of(spec);
  if (!l.problem.empty())
    return std::make_shared<const LifelongInstance>(load_lorr_problem(l.problem, l.agents));
  if (spec.map_path.empty())
    throw Error("a lifelong run needs a problem file or a map to generate tasks on");
  auto grid = std::make_shared<const Grid>(Grid::load(spec.map_path));
  return std::make_shared<const LifelongInstance>(
      generate_lifelong(grid, spec.map_path, l.generator));
}

Json lifelong_identity(const RunSpec& spec) {
  const LifelongSpec& l = lifelong_of(spec);
  const ResolvedScheduler rs = resolve_scheduler(spec);
  Json key = Json::object();
  if (!l.problem.empty()) {
    key["problem"] = fs::path(l.problem).filename().string();
    key["agents"] = l.agents;
  } else {
    key["agents"] = l.generator.agents;
    key["tasks_seed"] = l.generator.seed;
    key["errands"] = l.generator.errands;
    key["tasks"] = l.generator.tasks;
    key["reveal"] = l.generator.reveal;
  }
  key["steps"] = l.steps;
  key["scheduler"] = l.scheduler;
  key["scheduler_params"] = rs.params;
  return key;
}

Json lifelong_error_record(const RunSpec& spec, const std::string& run_id,
                           const std::string& error) {
  Json r =
      base_lifelong_record(spec, run_id, Json::object(), Json::object(), Json::object(), nullptr);
  r["error"] = error;
  return r;
}

LifelongOutcome run_lifelong(const RunSpec& spec, std::shared_ptr<const LifelongInstance> inst) {
  const LifelongSpec& l = lifelong_of(spec);
  if (l.steps < 1) throw Error(fmt::format("a lifelong run needs steps >= 1, got {}", l.steps));
  ResolvedPlanner rp = resolve_planner(spec);
  auto* planner = dynamic_cast<OnlinePlanner*>(rp.planner.get());
  if (planner == nullptr || !rp.planner->capabilities().goal_changes)
    throw Error(fmt::format(
        "planner '{}' cannot run lifelong MAPF: it is not an online planner that accepts new "
        "goals between steps; planners that do: {}",
        spec.planner, lifelong_planner_names()));
  ResolvedScheduler rs = resolve_scheduler(spec);
  const std::string run_id = make_run_id(spec, rp.params);
  if (!inst) inst = load_lifelong_instance(spec);
  const LifelongInstance& li = *inst;
  const Grid& grid = *li.grid;
  const int n = li.num_agents();

  LifelongOutcome out;
  out.instance = inst;
  Json r = base_lifelong_record(spec, run_id, rp.params, rp.components, rs.params, &li);

  TaskPool pool(li, l.keep_solution);
  TaskScheduler& scheduler = *rs.scheduler;
  LoopResult res;
  std::vector<TaskAssignment> picks;
  auto schedule = [&](int t, const Config& at) {
    const auto t0 = Clock::now();
    if (!pool.free_agents().empty() && !pool.open_tasks().empty()) {
      SchedulingState state;
      state.grid = &grid;
      state.t = t;
      state.positions = at;
      state.free_agents = pool.free_agents();
      state.open_tasks = pool.open_tasks();
      picks.clear();
      try {
        scheduler.assign(state, picks);
        pool.assign(picks);
      } catch (const std::exception& e) {
        throw SchedulerFailure(e.what());
      }
    }
    const double ms = ms_between(t0, Clock::now());
    res.scheduler_ms_sum += ms;
    res.scheduler_ms_max = std::max(res.scheduler_ms_max, ms);
  };

  tbb::task_arena arena(std::max(1, spec.threads));
  Budget budget = Budget::seconds(spec.time_limit_s);
  if (spec.step_time_limit_ms) budget.with_step_time_limit(*spec.step_time_limit_ms);
  Observer obs;
  Config current = li.starts;
  if (l.keep_solution) out.solution.push_back(current);
  Config handed;  // the goals last handed to the planner (kept with the solution only)
  // The clock starts with the instance in memory: scheduling the first tasks and the planner's
  // preprocessing (reset) are inside TNBE, as every planner's preprocessing is.
  obs.restart();
  try {
    arena.execute([&] {
      scheduler.reset(grid, n);
      schedule(0, current);
      Instance first;
      first.grid = li.grid;
      first.starts = li.starts;
      first.goals = pool.goals();
      out.first_goals = pool.goals();
      handed = pool.goals();
      first.map_path = li.map_path;
      planner->reset(first);
      TransitionChecker checker(grid);
      Budget step_budget = budget;
      res.status = "completed";
      for (int t = 0; t < l.steps; ++t) {
        if (budget.expired()) {
          res.status = "timeout";
          res.error = fmt::format("time limit reached after {} of {} steps", t, l.steps);
          break;
        }
        // A step's time is the entry's: scheduling the agents freed by the last step, handing
        // over the goals, and planning the move (the start kit times its entry the same way).
        const auto t0 = Clock::now();
        step_budget.begin_step(t0);
        if (t > 0) schedule(t, current);
        res.free_agent_steps += int64_t(pool.free_agents().size());
        if (l.keep_solution && t > 0) record_goal_changes(t, pool.goals(), handed, out);
        planner->set_goals(pool.goals());
        const Config& next = planner->step(step_budget);
        const double ms = ms_between(t0, Clock::now());
        if (t == 0) obs.first_action();
        obs.record_step(t, ms);
        if (auto v = checker.check(current, next, t)) {
          res.status = "failed";
          res.valid = false;
          res.error = "planner produced an invalid step: " + v->message;
          break;
        }
        current = next;
        if (l.keep_solution) out.solution.push_back(current);
        pool.advance(current, t + 1);
        res.steps = t + 1;
      }
      res.planner_stats = planner->stats();
    });
  } catch (const SchedulerFailure& e) {
    res.status = "error";
    res.error = e.what();
  } catch (const std::exception& e) {
    res.status = "error";
    res.error = std::string("planner threw: ") + e.what();
  }
  const double total_ms = obs.elapsed_ms();

  r["status"] = res.status;
  r["error"] = res.error.empty() ? Json(nullptr) : Json(res.error);
  r["valid"] = res.valid && res.status != "error";
  r["success"] = res.status == "completed";
  r["total_ms"] = total_ms;
  if (obs.first_action_ms()) r["tnbe_ms"] = *obs.first_action_ms();
  r["steps"] = res.steps;
  r["tasks_finished"] = pool.tasks_finished();
  r["errands_finished"] = pool.errands_finished();
  r["tasks_revealed"] = pool.tasks_revealed();
  if (res.steps > 0) r["throughput"] = double(pool.tasks_finished()) / double(res.steps);
  Json stats = res.planner_stats.is_object() ? res.planner_stats : Json::object();
  if (!obs.step_ms().empty()) {
    const auto st = summarize_steps(obs.step_ms());
    r["step_ms_p50"] = st.p50;
    r["step_ms_p99"] = st.p99;
    r["step_ms_max"] = st.max;
    stats["step_ms_mean"] = st.mean;
    if (spec.step_time_limit_ms) {
      const double limit = *spec.step_time_limit_ms;
      r["step_overruns"] = std::count_if(obs.step_ms().begin(), obs.step_ms().end(),
                                         [limit](double ms) { return ms > limit; });
    }
  }
  const int scheduled_steps = std::max(1, res.steps);
  stats["scheduler_ms_mean"] = res.scheduler_ms_sum / double(scheduled_steps);
  stats["scheduler_ms_max"] = res.scheduler_ms_max;
  stats["free_agents_mean"] = double(res.free_agent_steps) / double(scheduled_steps);
  r["stats"] = stats;
  out.record = std::move(r);
  if (l.keep_solution) out.events = pool.events();
  return out;
}

}  // namespace mapfbench
