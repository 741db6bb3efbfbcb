// A sweep configuration read from YAML (docs/sweeps.md): maps, scenarios, agent counts,
// horizons, seeds and planner entries, validated strictly so a typo fails before any run, with
// every message naming the file, the line and the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mapfbench/harness/generators.hpp"
#include "mapfbench/harness/input_limits.hpp"

namespace mapfbench {

// A map the sweep generates itself (written to OUT/maps/NAME.map, deterministically).
struct SweepGeneratedMap {
  std::string kind;  // "warehouse" | "random"
  WarehouseSpec warehouse;
  int width = 0, height = 0;
  double obstacle_ratio = 0.0;
  uint64_t seed = 0;
};

// One scenario of one map: an existing file, or one the sweep generates (OUT/scens/NAME.scen).
struct SweepScenario {
  std::string path;  // absolute for files; relative to OUT for generated ones
  bool generated = false;
  uint64_t seed = 0;  // generated: the generator's seed
  int agents = 0;     // generated: how many agents the file holds
};

struct SweepMap {
  std::string name;  // file stem, unique in the sweep
  std::string path;  // absolute for files; relative to OUT for generated ones
  std::optional<SweepGeneratedMap> generate;
  std::vector<SweepScenario> scenarios;
  std::vector<int> agents;
  std::string where;  // "file:line" of the entry, for messages
};

// One value of a planner parameter as written: a scalar, or a list that is swept.
struct SweepParam {
  std::string key;                 // flat dotted key
  std::vector<YAML::Node> values;  // one value unless swept
  bool swept = false;              // written as a list
  std::string where;               // "file:line"
};

struct SweepPlannerEntry {
  std::string planner;
  std::string label;  // as written (may hold {key} placeholders); defaults to the planner
  std::vector<SweepParam> params;
  std::string budget_match;        // label of the runs whose total_ms becomes this entry's limit
  std::string budget_match_where;  // "file:line" of budget.match, for messages at expansion
  double budget_scale = 1.0;
  std::optional<double> time_limit_s;        // overrides the sweep's
  std::optional<double> step_time_limit_ms;  // overrides the sweep's
  std::optional<int> threads;                // overrides the sweep's
  std::string where;
  int index = 0;  // position in `planners`
};

struct SweepConfig {
  std::string source;                 // absolute path of the top file
  std::vector<std::string> includes;  // every file read, in include order (top file last)
  std::string name;
  std::vector<SweepMap> maps;
  std::vector<int> horizons;  // empty: planners keep their default horizon
  std::vector<uint64_t> seeds;
  double time_limit_s = 60.0;
  std::optional<double> step_time_limit_ms;  // online planners' per-step limit; none by default
  int threads = 1;
  std::string isolation = "none";  // none | process
  int memory_limit_mb = 0;         // process isolation only; 0 = unlimited
  // Process isolation: a child still running this long after its time limit x 1.5 is killed.
  double kill_grace_s = 30.0;
  // The most runs the expansion may have (checked before it is materialised).
  uint64_t max_runs = kDefaultMaxRuns;
  bool warmup = true;  // an untimed warm-up before a run (docs/sweeps.md, "Timing")
  std::string save_solutions = "none";  // none | failed | true: which runs' solutions to write
  std::vector<SweepPlannerEntry> planners;
  YAML::Node merged;  // the layered top-level map (includes applied), for the snapshot
};

// What the command line may override while a configuration is read.
struct SweepLoadOptions {
  std::optional<uint64_t> max_runs;  // --max-runs: replaces the config's max_runs
};

// Reads and validates `path` (following include:), expands ${VAR} (MAPF_BENCH_DIR defaults as
// bench_dir() does), globs and ranges. Throws Error "FILE:LINE: ..." on anything wrong,
// including a YAML file whose aliases expand past kMaxYamlNodes nodes, a duplicate key, and an
// axis (agents, seeds, scenarios, ...) with more values than max_runs.
SweepConfig load_sweep_config(const std::string& path, const SweepLoadOptions& options = {});
// The same from YAML text; relative paths resolve against `base_dir`.
SweepConfig parse_sweep_config(const std::string& text, const std::string& source_name,
                               const std::string& base_dir, const SweepLoadOptions& options = {});

// A YAML file of a sweep holds at most this many nodes, counting an alias once per use: the
// bound that stops a "billion laughs" file (nested aliases) before anything walks it.
constexpr size_t kMaxYamlNodes = 1'000'000;
constexpr int kMaxYamlDepth = 64;

// "a-2.scen" < "a-10.scen": digits compare as numbers, so scenario 10 follows scenario 9.
bool natural_less(const std::string& a, const std::string& b);

}  // namespace mapfbench
