// `mapfbench lifelong`: one online planner on a lifelong MAPF instance (a League of Robot
// Runners problem, or random tasks on a map) for T steps; the record is the last stdout line.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/input_limits.hpp"
#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/harness/lifelong_run.hpp"

namespace mapfbench::cli {
namespace {

struct LifelongOptions {
  std::string problem, map, planner, scheduler = "greedy", output, events, label;
  int agents = 0;
  uint64_t tasks_seed = 0;
  int errands = 1;
  int tasks = 0;
  double reveal = 1.5;
  int steps = 0;
  uint64_t seed = 0;
  int threads = 1;
  double time_limit = 3600.0;
  double step_time_limit = 0;  // ms; 0 = none
  std::vector<std::string> sets, scheduler_sets;
};

YAML::Node scalar_node(const std::string& v) {
  YAML::Node node;
  try {
    node = YAML::Load(v);
  } catch (const YAML::Exception&) {
    node = YAML::Node(v);
  }
  if (!node.IsDefined() || node.IsNull()) node = YAML::Node(v);
  return node;
}

// The solution in the LaCAM result format (mapf-visualizer replays it): the starts, the first
// goals, every configuration; every later goal (goal_changes lines) and the lifelong figures as
// extra keys, which other LaCAM-format readers skip.
void write_solution(const std::string& path, const LifelongOutcome& out, const std::string& solver,
                    uint64_t seed) {
  const LifelongInstance& inst = *out.instance;
  LacamResult lr;
  lr.agents = inst.num_agents();
  lr.map_file = std::filesystem::path(inst.map_path).filename().string();
  lr.solver = solver;
  lr.solved = out.record["success"].get<bool>();
  lr.makespan = out.record["steps"].get<int>();
  lr.comp_time_ms = out.record["total_ms"].is_number() ? out.record["total_ms"].get<double>() : 0;
  lr.seed = seed;
  lr.starts = inst.starts;
  // The first goals: each agent's first errand (its start when it got no task at t = 0).
  lr.goals = out.first_goals;
  lr.solution = out.solution;
  lr.goal_changes = out.goal_changes;
  std::ostringstream body;
  write_lacam(body, *inst.grid, lr);
  std::string text = body.str();
  std::ostringstream extra;
  extra << "lifelong=1\n"
        << "tasks_finished=" << out.record["tasks_finished"].get<int64_t>() << "\n"
        << "errands_finished=" << out.record["errands_finished"].get<int64_t>() << "\n"
        << "throughput="
        << (out.record["throughput"].is_number() ? out.record["throughput"].get<double>() : 0.0)
        << "\n";
  const size_t at = text.find("solution=\n");
  text.insert(at, extra.str());
  std::ofstream f(path);
  if (!f) throw Error(path + ": cannot write solution file");
  f << text;
  if (!f) throw Error(path + ": write failed");
}

// Every finished errand, one JSON object per line: {"t", "agent", "task", "errand", "x", "y"}.
void write_events(const std::string& path, const LifelongOutcome& out) {
  const LifelongInstance& inst = *out.instance;
  const Grid& g = *inst.grid;
  std::ofstream f(path);
  if (!f) throw Error(path + ": cannot write events file");
  for (const auto& e : out.events) {
    const int32_t cell = inst.task(e.task % inst.num_tasks())[size_t(e.errand)];
    f << Json{{"t", e.t},           {"agent", e.agent}, {"task", e.task},
              {"errand", e.errand}, {"x", g.x(cell)},   {"y", g.y(cell)}}
             .dump()
      << "\n";
  }
  if (!f) throw Error(path + ": write failed");
}

const bool kRegistered = register_command(
    "lifelong",
    "Run one online planner on a lifelong MAPF instance for T steps; print the record as JSON", 15,
    [](CLI::App& sub) {
      auto o = std::make_shared<LifelongOptions>();
      auto* problem = sub.add_option("--problem", o->problem,
                                     "League of Robot Runners problem (.json; its map, agents "
                                     "and tasks files are relative to it)");
      auto* map = sub.add_option("--map", o->map, "MovingAI .map to generate random tasks on");
      problem->excludes(map);
      sub.add_option("--agents,-N", o->agents,
                     "agents: with --map the team size (required); with --problem the first N "
                     "of its agents file (default: its teamSize)")
          ->transform(within<int>(at_least(1)));
      sub.add_option("--tasks-seed", o->tasks_seed, "with --map: seed of the starts and tasks")
          ->capture_default_str()
          ->transform(within<uint64_t>({}));
      sub.add_option("--errands", o->errands, "with --map: errands per task")
          ->capture_default_str()
          ->transform(within<int>(at_least(1)));
      sub.add_option("--tasks", o->tasks, "with --map: tasks in the list (0: 10 x agents)")
          ->capture_default_str()
          ->transform(within<int>(at_least(0)));
      sub.add_option("--reveal", o->reveal,
                     "with --map: tasks open at once, as a multiple of the agents")
          ->capture_default_str()
          ->transform(within<double>(greater_than(0.0)));
      sub.add_option("--planner,-p", o->planner,
                     "registered online planner that accepts goal changes (fhhf, pibt, windowed)")
          ->required();
      sub.add_option("--set", o->sets, "planner parameter key=value (repeatable)");
      sub.add_option("--scheduler", o->scheduler, "task scheduler (see `mapfbench list`)")
          ->capture_default_str();
      sub.add_option("--scheduler-set", o->scheduler_sets,
                     "scheduler parameter key=value (repeatable)");
      sub.add_option("--steps,-T", o->steps, "timesteps to simulate")
          ->required()
          ->transform(within<int>(at_least(1)));
      sub.add_option("--step-time-limit", o->step_time_limit,
                     "wall time one step may take, in ms (steps over it are counted as "
                     "step_overruns; the planner sees the step's end in its budget)")
          ->transform(within(step_time_limit_ms_range()));
      sub.add_option("--time-limit", o->time_limit, "time limit of the whole run, in seconds")
          ->capture_default_str()
          ->transform(within(time_limit_s_range()));
      sub.add_option("--seed", o->seed, "planner seed")
          ->capture_default_str()
          ->transform(within<uint64_t>({}));
      sub.add_option("--threads,-t", o->threads,
                     "threads for the planner (the record's threads_used says how many the "
                     "machine gave)")
          ->capture_default_str()
          ->transform(within(threads_range()));
      sub.add_option("--output,-o", o->output,
                     "write the executed solution in LaCAM format (mapf-visualizer) to FILE");
      sub.add_option("--events", o->events,
                     "write every finished errand as JSON lines (t, agent, task, errand, x, y)");
      sub.add_option("--label", o->label, "label recorded in the result (default: planner)");
      return [o]() {
        if (o->problem.empty() && o->map.empty())
          throw Error("lifelong: give --problem FILE.json, or --map FILE with --agents N");
        if (!o->map.empty() && o->agents < 1)
          throw Error("lifelong: --map needs --agents N (the team size)");
        RunSpec spec;
        spec.planner = o->planner;
        spec.label = o->label;
        for (const auto& [k, v] : parse_sets(o->sets)) {
          spec.params.emplace_back(k, scalar_node(v));
          spec.param_sources.push_back("--set " + k);
        }
        spec.map_path = o->map;
        spec.seed = o->seed;
        spec.threads = o->threads;
        spec.time_limit_s = o->time_limit;
        if (o->step_time_limit > 0) spec.step_time_limit_ms = o->step_time_limit;
        LifelongSpec l;
        l.problem = o->problem;
        l.agents = o->problem.empty() ? 0 : o->agents;
        l.generator.agents = o->agents;
        l.generator.seed = o->tasks_seed;
        l.generator.errands = o->errands;
        l.generator.tasks = o->tasks;
        l.generator.reveal = o->reveal;
        l.steps = o->steps;
        l.scheduler = o->scheduler;
        for (const auto& [k, v] : parse_sets(o->scheduler_sets)) {
          l.scheduler_params.emplace_back(k, scalar_node(v));
          l.scheduler_param_sources.push_back("--scheduler-set " + k);
        }
        l.keep_solution = !o->output.empty() || !o->events.empty();
        spec.lifelong = l;
        const LifelongOutcome out = run_lifelong(spec);
        if (!o->output.empty()) write_solution(o->output, out, spec.planner, spec.seed);
        if (!o->events.empty()) write_events(o->events, out);
        std::cout << out.record.dump() << std::endl;
        return out.record["success"].get<bool>() ? 0 : 1;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
