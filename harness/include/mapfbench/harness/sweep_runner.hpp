// Executes a sweep plan: resumes from DIR/results.jsonl, runs the shard's units on --jobs
// workers (each unit in order, so a matched run precedes the runs whose budget it sets),
// records every run, including ones that throw, overrun, crash or return invalid solutions.
#pragma once

#include <functional>
#include <string>

#include "mapfbench/harness/sweep_config.hpp"
#include "mapfbench/harness/sweep_plan.hpp"
#include "mapfbench/json.hpp"

namespace mapfbench {

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;
  int shard_index = 0;
  int shard_count = 1;
  bool resume = false;
  std::string command_line;  // recorded in config.resolved.yaml
  bool progress = true;      // progress on stderr (a bar on a terminal, lines otherwise)
  // Called after each run's record is stored, on the worker that ran it (several at once when
  // jobs > 1): the record, the runs done so far and the runs to do in this invocation. An
  // exception it throws stops the sweep as a store failure does, keeping what was written.
  std::function<void(const Json& record, size_t done, size_t total)> on_record;
};

struct SweepSummary {
  size_t planned = 0;  // runs in this shard
  size_t skipped = 0;  // already in results.jsonl (--resume)
  size_t ran = 0;
  size_t failed = 0;  // ran and not success && valid
  double seconds = 0;
};

SweepSummary run_sweep(const SweepConfig& cfg, const SweepPlan& plan, const SweepOptions& options);

// The matched budget of `run` from the record of the run it is matched to: that run's total_ms
// times the entry's scale, in seconds. Throws Error when the record has no total_ms.
double matched_time_limit_s(const SweepRun& run, const Json& matched_record);

// The post-run check of the harness's clock: a run that returned later than its limit plus a
// small grace is recorded as a timeout even when its solution is valid.
void apply_overrun_check(Json& record, double time_limit_s);

}  // namespace mapfbench
