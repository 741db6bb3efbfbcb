// Iterative refinement of a complete solution by large-neighbourhood search, the refiner of
// Okumura, "Engineering LaCAM*: Towards Real-Time, Large-Scale, and Near-Optimal Multi-Agent
// Pathfinding", AAMAS-24: take a random subset of agents, re-plan them one by one with
// space-time A* (kernels::SpaceTimeAstar::plan_to_goal) around everybody else's paths, keep the
// new paths unless they cost more.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "mapfbench/budget.hpp"
#include "mapfbench/distance_table.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/kernels/space_time_astar.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench::baselines {

class LnsRefiner {
 public:
  LnsRefiner(const Instance& instance, DistanceTable& dist) : instance_(&instance), dist_(&dist) {}

  struct Outcome {
    std::vector<Path> paths;  // the refined paths (== the input when nothing was kept)
    int64_t soc = 0;
    int64_t iterations = 0;  // subsets re-planned
    int64_t accepted = 0;    // of which kept
    int64_t expansions = 0;  // space-time A* nodes the pass expanded
  };

  // One pass over the agents in subsets (a random permutation cut into subsets of a random size
  // in [1, max_subset]), at most `max_iterations` subsets and about `max_expansions` space-time
  // A* expansions (a subset whose searches would pass it fails and is rolled back; the pass then
  // ends). Deterministic for a seed: both bounds are counts.
  Outcome refine(const std::vector<Path>& paths, uint64_t seed, int64_t max_iterations,
                 int max_subset, const Budget& budget,
                 int64_t max_expansions = std::numeric_limits<int64_t>::max());

  // Space-time A* nodes expanded by every pass so far (for measurements).
  int64_t expansions() const { return astar_.expansions(); }

  // Paths (trimmed at each agent's final arrival) <-> configurations.
  static std::vector<Path> to_paths(const Instance& instance, const Solution& solution);
  static Solution to_solution(const std::vector<Path>& paths);
  static int64_t cost(const Path& p) { return int64_t(p.size()) - 1; }

 private:
  const Instance* instance_;
  DistanceTable* dist_;
  kernels::SpaceTimeAstar astar_;
  // Reused from pass to pass (reset, not rebuilt: a grid's worth of per-cell lists).
  std::optional<kernels::PathReservationTable> table_;
  std::vector<Path> kept_;
};

}  // namespace mapfbench::baselines
