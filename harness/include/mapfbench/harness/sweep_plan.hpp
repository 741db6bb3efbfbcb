// The runs a sweep configuration expands to, in execution order, grouped into units: a unit is
// one run plus every run whose budget is matched to it, so the matched run always runs first
// and a shard never separates a pair.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mapfbench/harness/run.hpp"
#include "mapfbench/harness/sweep_config.hpp"
#include "mapfbench/json.hpp"

namespace mapfbench {

struct SweepRun {
  RunSpec spec;  // paths absolute; time_limit_s is provisional when matched
  std::string run_id;
  std::string map_name;
  std::optional<int> horizon;
  int entry = 0;                  // index into SweepConfig::planners
  size_t variant = 0;             // index into SweepPlan::variants
  std::optional<size_t> matched;  // index (into SweepPlan::runs) of the run setting the limit
  double budget_scale = 1.0;
  size_t unit = 0;
};

// One expanded variant of a planner entry: its recorded label and resolved parameters.
struct SweepVariant {
  int entry = 0;
  std::string label;
  std::optional<int> horizon;  // the horizon this variant was given, if any
  std::vector<std::pair<std::string, YAML::Node>> params;
  std::vector<std::string> sources;
  Json resolved;  // flat dotted, defaults included
  Json components;
  bool takes_horizon = false;
};

struct SweepPlan {
  std::vector<SweepRun> runs;
  std::vector<std::vector<size_t>> units;  // run indices, matched run first
  std::vector<SweepVariant> variants;
  std::string digest;  // hash of every run_id in order: equal digests, equal sweeps
};

// Expands `cfg`: every map x agents x scenario x seed x planner variant (params swept as a
// cartesian product, horizons applied to planners that declare a `horizon` parameter), then
// every budget-matched entry once per run it is matched to. Generated maps and scenarios get
// paths under `out_dir`. Planners are resolved here, so an unknown planner or parameter throws
// Error (naming the entry's file and line) before any run.
SweepPlan expand_sweep(const SweepConfig& cfg, const std::string& out_dir);

// The units of shard `index` of `count` (round-robin over units in plan order, so shards are
// balanced and deterministic).
std::vector<size_t> shard_units(const SweepPlan& plan, int index, int count);

// A one-line description of a run for --dry-run and progress messages.
std::string describe_run(const SweepPlan& plan, const SweepRun& run);

}  // namespace mapfbench
