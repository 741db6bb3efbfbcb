// The provenance a sweep leaves beside its results: DIR/config.resolved.yaml (the configuration
// with every default filled in, the expansion's size and digest, git revision, machine, date,
// threads) and DIR/plan.jsonl (every run of the whole expansion, all shards), which is what
// `mapfbench merge` checks shard outputs against.
#pragma once

#include <string>
#include <vector>

#include "mapfbench/harness/sweep_config.hpp"
#include "mapfbench/harness/sweep_plan.hpp"
#include "mapfbench/json.hpp"

namespace mapfbench {

// The resolved configuration, expansion and provenance as JSON (written out as YAML).
Json sweep_snapshot(const SweepConfig& cfg, const SweepPlan& plan, const Json& invocation);
// One object per run: run_id, unit, label, planner, map_name, map, scen, agents, seed, horizon,
// threads, time_limit_s (null when matched), matched_run_id.
Json plan_entry(const SweepPlan& plan, const SweepRun& run);

// Writes config.resolved.yaml and plan.jsonl into `dir` (atomically: temp file + rename).
void write_sweep_snapshot(const std::string& dir, const SweepConfig& cfg, const SweepPlan& plan,
                          const Json& invocation);

// YAML text of a JSON value, keys in order (for config.resolved.yaml).
std::string json_to_yaml(const Json& value, const std::string& header_comment = "");
// Reads DIR/plan.jsonl.
std::vector<Json> read_plan(const std::string& dir);
// Writes `text` to `path` through a temporary file and rename(), so readers never see half.
void write_file_atomically(const std::string& path, const std::string& text);

std::string utc_timestamp();  // "2026-12-12T11:30:00Z"

}  // namespace mapfbench
