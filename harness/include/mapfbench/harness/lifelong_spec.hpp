// What makes a run a lifelong MAPF run (RunSpec::lifelong): where the instance comes from (a
// League of Robot Runners problem, or random tasks on RunSpec's map), how many steps to
// simulate, and the task scheduler with its parameters.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "mapfbench/harness/lifelong_problem.hpp"

namespace mapfbench {

struct LifelongSpec {
  std::string problem;  // a LoRR problem file; empty: generated on RunSpec::map_path
  // LoRR: 0 takes the problem's teamSize, N > 0 the first N agents of its agents file.
  // Generated: generator.agents is the team.
  int agents = 0;
  LifelongGeneratorSpec generator;  // generated instances only
  int steps = 0;                    // steps to simulate (> 0)
  std::string scheduler = "greedy";
  std::vector<std::pair<std::string, YAML::Node>> scheduler_params;  // flat dotted
  std::vector<std::string> scheduler_param_sources;                  // parallel, "" = unknown
  bool keep_solution = false;  // keep every configuration and errand event (for --output)
};

}  // namespace mapfbench
