// Solution quality as every result reports it: cost_i is the last timestep at which agent i
// arrives at its goal and never leaves again; SOC and makespan, with their lower bounds.
#pragma once

#include <cstdint>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench {

struct Metrics {
  int64_t soc = 0;
  int64_t soc_lb = 0;
  int makespan = 0;
  int makespan_lb = 0;
  double sub_optimality() const { return soc_lb > 0 ? double(soc) / double(soc_lb) : 1.0; }
};

// Cost of every agent (the solution must end with every agent at its goal).
std::vector<int> agent_costs(const Instance& instance, const Solution& solution);
int64_t sum_of_costs(const Instance& instance, const Solution& solution);
// SOC_LB and makespan_LB from exact distances (any engine's; when none is given, a
// DistanceTable is built).
Metrics compute_metrics(const Instance& instance, const Solution& solution,
                        Distances* dist = nullptr);
void compute_lower_bounds(const Instance& instance, Distances& dist, Metrics& m);

}  // namespace mapfbench
