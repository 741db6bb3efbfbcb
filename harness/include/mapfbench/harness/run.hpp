// One run, end to end, exactly as the CLI's `solve` and every sweep run perform it: build the
// planner from its parameters, start the observer's clock with the instance in memory, solve
// under the budget, validate independently, and assemble the result record
// (docs/result-schema.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mapfbench/instance.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/planner.hpp"

namespace mapfbench {

struct RunSpec {
  std::string planner;  // registry name
  std::string label;    // display name in results (defaults to planner)
  // Flat dotted parameters (values are YAML scalars with their source for messages).
  std::vector<std::pair<std::string, YAML::Node>> params;
  std::vector<std::string> param_sources;  // parallel to params, "" = unknown
  std::string map_path;
  std::string scen_path;
  int agents = 0;
  uint64_t seed = 0;
  int threads = 1;
  double time_limit_s = 60.0;
  // Matched budget (the paper's protocol for LaCAM* against FHHF): the planner may keep refining
  // until this many seconds after the clock started, but its first solution is never cut short
  // by it, only by time_limit_s.
  std::optional<double> refine_budget_s;
  // Online planners: the wall time one step may take (ms). Steps over it are counted in the
  // record as step_overruns; the planner sees the step's end in its budget.
  std::optional<double> step_time_limit_ms;
  std::optional<std::string> matched_run_id;  // set when refine_budget_s came from another run
  std::string budget_match;                   // the matched label ("" when none), for run_id
  // Solve once untimed first, with a planner of its own, so the timed run finds the process as
  // a run of this instance leaves it (faulted-in memory, started threads); see warm_up_run.
  bool warm_up = false;
};

// A planner built from a spec: the object, and its fully resolved parameters.
struct ResolvedPlanner {
  std::unique_ptr<Planner> planner;
  Json params;      // flat dotted, defaults included
  Json components;  // role -> component name
};

// Builds the planner and rejects unknown keys / wrong types (throws Error).
ResolvedPlanner resolve_planner(const RunSpec& spec);

// A stable id of what determines a run's result: planner, resolved params, map and scenario
// (file names), agents, seed, threads, time limit (or the matched label).
std::string make_run_id(const RunSpec& spec, const Json& resolved_params);

struct RunOutcome {
  Json record;
  Solution solution;  // empty unless solved
  // When the run did not succeed: what the planner returned anyway (a partial solution, or one
  // the validator rejected), else empty.
  Solution partial;
  std::shared_ptr<const Instance> instance;
};

// Runs `spec`. Bad input (files, parameters) throws Error; everything after the instance is
// loaded (planner exceptions, invalid solutions, timeouts) is recorded in the result instead.
// `instance` may be given to reuse an already loaded instance.
RunOutcome run_one(const RunSpec& spec, std::shared_ptr<const Instance> instance = nullptr);

// The untimed warm-up of a run: a planner of its own solves `instance` under the run's threads
// and time limit (an anytime planner stops at its first solution), then is destroyed. Returns
// its wall time in ms. Why: the first solve in a process pays for page faults on fresh memory,
// TBB's worker start and lazy initialisation, which its repeats do not (docs/sweeps.md,
// "Timing").
double warm_up_run(const RunSpec& spec, const Instance& instance);

// Makes the process keep the memory a run frees (no trimming, no per-allocation mmap), so a
// later run reuses pages already faulted in instead of faulting fresh ones. Called by run_one;
// idempotent.
void keep_freed_memory();

// A record for a run that could not even start (bad input), with success=false and `error`.
Json error_record(const RunSpec& spec, const std::string& run_id, const std::string& error);

// Provenance, shared by result records and sweep snapshots.
const char* git_revision();
std::string host_name();
const char* build_type();

// The benchmark data folder: $MAPF_BENCH_DIR, else ../shared/mapf-bench relative to the source
// tree or the working directory when it exists; "" when none is found.
std::string bench_dir();

}  // namespace mapfbench
