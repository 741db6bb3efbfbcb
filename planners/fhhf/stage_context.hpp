// What every FHHF stage sees of the current timestep: the map, goals, the configuration C_t, the
// distance oracle, the PIBT priorities, the horizon, the randomness key (seed, t), the budget.
#pragma once

#include <cstdint>
#include <span>

#include "mapfbench/budget.hpp"
#include "mapfbench/grid.hpp"
#include "planners/fhhf/distance_oracle.hpp"

namespace mapfbench::fhhf {

struct StageContext {
  const Grid* grid = nullptr;
  std::span<const int32_t> goals;
  std::span<const int32_t> current;  // C_t, one cell per agent
  DistanceOracle* dist = nullptr;    // per-agent queries from one thread at a time
  std::span<const double> priority;  // PIBT priorities (higher plans first)
  int horizon = 1;
  int t = 0;
  uint64_t seed = 0;
  // The step's budget (its deadline, when the run has a per-step time limit), for searches that
  // can stop early with what they found; null: none.
  const Budget* budget = nullptr;
};

}  // namespace mapfbench::fhhf
