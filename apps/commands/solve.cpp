// `mapfbench solve`: one planner on one instance; the result record is the last stdout line.
#include <fmt/format.h>

#include <iostream>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/input_limits.hpp"
#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/harness/run.hpp"
#include "mapfbench/harness/sweep_solutions.hpp"

namespace mapfbench::cli {
namespace {

struct SolveOptions {
  std::string map, scen, planner, output, label;
  int agents = 0;
  uint64_t seed = 0;
  int threads = 1;
  double time_limit = 60.0;
  double step_time_limit = 0;  // ms; 0 = none
  std::vector<std::string> sets;
  bool quiet = false;
  bool no_warmup = false;
};

// --output: the valid solution; for a failed run the planner's partial (or rejected) solution
// marked solved=0, or nothing at all when it returned none; stderr says which.
void write_output(const std::string& path, const RunOutcome& out) {
  const Json& rec = out.record;
  const bool success = rec["success"].get<bool>();
  const std::string why = rec["error"].is_string() ? rec["error"].get<std::string>() : "";
  const auto lr = lacam_result_of(out, rec);
  if (!lr) {
    std::cerr << fmt::format(
        "solve: no solution written to {}: the run ended with status {} ({}) and "
        "returned no solution\n",
        path, rec["status"].get<std::string>(), why);
    return;
  }
  save_lacam(path, *out.instance->grid, *lr);
  if (!success)
    std::cerr << fmt::format(
        "solve: the run ended with status {} ({}); wrote what the planner returned "
        "(timesteps 0..{}), marked solved=0, to {}\n",
        rec["status"].get<std::string>(), why, lr->solution.size() - 1, path);
}

const bool kRegistered = register_command(
    "solve", "Run one planner on one instance, validate, print the result as JSON", 10,
    [](CLI::App& sub) {
      auto o = std::make_shared<SolveOptions>();
      sub.add_option("--map", o->map, "MovingAI .map file")->required();
      sub.add_option("--scen", o->scen, "MovingAI .scen file")->required();
      sub.add_option("--agents,-N", o->agents, "number of agents (the first N of the scenario)")
          ->required()
          ->transform(within<int>(at_least(1)));
      sub.add_option("--planner,-p", o->planner, "registered planner (see `mapfbench list`)")
          ->required();
      sub.add_option("--set", o->sets, "planner parameter key=value (repeatable)");
      sub.add_option("--seed", o->seed, "random seed")
          ->capture_default_str()
          ->transform(within<uint64_t>({}));
      sub.add_option("--threads,-t", o->threads,
                     "threads for the planner (the record's threads_used says how many the "
                     "machine gave)")
          ->capture_default_str()
          ->transform(within(threads_range()));
      sub.add_option("--time-limit", o->time_limit, "time limit in seconds")
          ->capture_default_str()
          ->transform(within(time_limit_s_range()));
      sub.add_option("--step-time-limit", o->step_time_limit,
                     "online planners: wall time one step may take, in ms (steps over it are "
                     "counted as step_overruns)")
          ->transform(within(step_time_limit_ms_range()));
      sub.add_option("--output,-o", o->output, "write the solution in LaCAM format to FILE");
      sub.add_option("--label", o->label, "label recorded in the result (default: planner)");
      sub.add_flag("--no-warmup", o->no_warmup,
                   "time a cold start: no untimed warm-up solve first (docs/sweeps.md, Timing)");
      return [o]() {
        RunSpec spec;
        spec.planner = o->planner;
        spec.label = o->label;
        for (const auto& [k, v] : parse_sets(o->sets)) {
          YAML::Node node;
          try {
            node = YAML::Load(v);
          } catch (const YAML::Exception&) {
            node = YAML::Node(v);
          }
          if (!node.IsDefined() || node.IsNull()) node = YAML::Node(v);
          spec.params.emplace_back(k, node);
          spec.param_sources.push_back("--set " + k);
        }
        spec.map_path = o->map;
        spec.scen_path = o->scen;
        spec.agents = o->agents;
        spec.seed = o->seed;
        spec.threads = o->threads;
        spec.time_limit_s = o->time_limit;
        spec.warm_up = !o->no_warmup;
        if (o->step_time_limit > 0) spec.step_time_limit_ms = o->step_time_limit;
        RunOutcome out = run_one(spec);
        if (!o->output.empty()) {
          write_output(o->output, out);
          if (lacam_result_of(out, out.record)) out.record["solution_file"] = o->output;
        }
        std::cout << out.record.dump() << std::endl;
        return out.record["success"].get<bool>() ? 0 : 1;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
