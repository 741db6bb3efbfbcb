// SOC, makespan and their lower bounds.
#include "mapfbench/metrics.hpp"

#include <algorithm>

#include "mapfbench/error.hpp"

namespace mapfbench {

std::vector<int> agent_costs(const Instance& instance, const Solution& solution) {
  const int n = instance.num_agents();
  std::vector<int> cost(size_t(n), 0);
  if (solution.empty()) return cost;
  const int last = int(solution.size()) - 1;
  for (int i = 0; i < n; ++i) {
    const int32_t g = instance.goals[size_t(i)];
    if (solution[size_t(last)][size_t(i)] != g)
      throw Error("agent " + std::to_string(i) + " does not end at its goal");
    int t = last;
    while (t > 0 && solution[size_t(t - 1)][size_t(i)] == g) --t;
    cost[size_t(i)] = t;
  }
  return cost;
}

int64_t sum_of_costs(const Instance& instance, const Solution& solution) {
  int64_t soc = 0;
  for (int c : agent_costs(instance, solution)) soc += c;
  return soc;
}

void compute_lower_bounds(const Instance& instance, Distances& dist, Metrics& m) {
  m.soc_lb = 0;
  m.makespan_lb = 0;
  for (int i = 0; i < instance.num_agents(); ++i) {
    const int32_t d = dist.get(i, instance.starts[size_t(i)]);
    m.soc_lb += d;
    m.makespan_lb = std::max(m.makespan_lb, int(d));
  }
}

Metrics compute_metrics(const Instance& instance, const Solution& solution, Distances* dist) {
  Metrics m;
  for (int c : agent_costs(instance, solution)) {
    m.soc += c;
    m.makespan = std::max(m.makespan, c);
  }
  if (dist) {
    compute_lower_bounds(instance, *dist, m);
  } else {
    DistanceTable own(*instance.grid, instance.goals);
    compute_lower_bounds(instance, own, m);
  }
  return m;
}

}  // namespace mapfbench
