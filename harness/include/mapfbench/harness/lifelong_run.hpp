// One lifelong MAPF run end to end, as `mapfbench lifelong` and every lifelong sweep run perform
// it: build the online planner and the task scheduler, load or generate the instance, start the
// clock, then for T steps: schedule free agents, hand the planner every agent's goal, take its
// step under the per-step budget, check the transition (TransitionChecker), and let the task
// pool count finished errands and tasks. The record (docs/lifelong.md) carries throughput, the
// per-step times and overruns, and the notes on what the model does not simulate.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mapfbench/harness/goal_change.hpp"
#include "mapfbench/harness/run.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/lifelong_instance.hpp"
#include "mapfbench/solution.hpp"
#include "mapfbench/task_pool.hpp"

namespace mapfbench {

struct LifelongOutcome {
  Json record;
  Solution solution;                     // every configuration, with LifelongSpec::keep_solution
  std::vector<TaskPool::Event> events;   // every finished errand, likewise
  Config first_goals;                    // the goals at t = 0 (first errands, or starts)
  std::vector<GoalChange> goal_changes;  // every later goal handed over, in time order, likewise
  std::shared_ptr<const LifelongInstance> instance;
};

// The instance a lifelong spec names: the LoRR problem, or the generator on spec.map_path.
// Bad input throws Error naming the file and line.
std::shared_ptr<const LifelongInstance> load_lifelong_instance(const RunSpec& spec);

// The lifelong part of a run's identity, for make_run_id: the problem (file name) or the
// generator, the agents, the steps, the scheduler and its resolved parameters (defaults
// included). Throws Error for an unknown scheduler or parameter.
Json lifelong_identity(const RunSpec& spec);

// Runs `spec` (spec.lifelong must be set). Bad input (files, parameters, a planner that does
// not accept goal changes) throws Error; whatever happens once the instance is in memory
// (exceptions, invalid steps, the time limit) is recorded instead.
LifelongOutcome run_lifelong(const RunSpec& spec,
                             std::shared_ptr<const LifelongInstance> instance = nullptr);

// The record of a lifelong run that could not start (success false, `error` set).
Json lifelong_error_record(const RunSpec& spec, const std::string& run_id,
                           const std::string& error);

}  // namespace mapfbench
