// The result file format of the published LaCAM planners, so mapf-visualizer can replay our
// solutions and existing LaCAM scripts can read them. One `key=value` per line, then
// `solution=` and one line per timestep `t:(x,y),(x,y),` (x = column, y = row).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "mapfbench/harness/goal_change.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench {

struct LacamResult {
  int agents = 0;
  std::string map_file;
  std::string solver;
  bool solved = false;
  int64_t soc = 0;
  int64_t soc_lb = 0;
  int makespan = 0;
  int makespan_lb = 0;
  double comp_time_ms = 0;
  uint64_t seed = 0;
  Config starts;
  Config goals;
  Solution solution;
  // False for a bare solution (lines `t:(x,y),...` only, which mapf-visualizer also reads):
  // then every other field is unknown (0 or empty).
  bool has_header = true;
  // `lifelong=1` (mapfbench lifelong --output): goals change as tasks are finished, and
  // `goals` holds only the first ones.
  bool lifelong = false;
  // Lifelong only: every goal after the first ones, in time order. Written as one line per
  // timestep with changes, `goal_changes=T:a(x,y),b(x,y),` (agent a's goal from timestep T on
  // is (x,y)); files without them read as before (no changes known).
  std::vector<GoalChange> goal_changes;
};

// Fills agents/map_file/starts/goals/soc/makespan/bounds from the instance and solution.
LacamResult make_lacam_result(const Instance& instance, const Solution& solution,
                              const std::string& solver, double comp_time_ms, uint64_t seed);
void write_lacam(std::ostream& out, const Grid& grid, const LacamResult& result);
void save_lacam(const std::string& path, const Grid& grid, const LacamResult& result);
// Reads the full format, or a bare solution without header. Errors name `source` and the line.
LacamResult read_lacam(std::istream& in, const Grid& grid, const std::string& source);
LacamResult load_lacam(const std::string& path, const Grid& grid);

}  // namespace mapfbench
