// Soft space-time occupancy of agent paths that counts collisions instead of forbidding them:
// the bookkeeping of the space-utilisation ("scatter") paths of Engineering LaCAM* (AAMAS-24).
// A path occupies its cells at t = 0..T and then its last cell (the goal) forever.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "mapfbench/grid.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench::baselines {

class CollisionCounter {
 public:
  explicit CollisionCounter(const Grid& grid)
      : visits_(size_t(grid.size())), park_time_(size_t(grid.size()), kNever) {}

  // Collisions the move from -> to between t and t+1 has with the registered paths: vertex,
  // swap, and entering a cell where an agent has already parked.
  int cost(int32_t from, int32_t to, int t) const;
  void add(int agent, const Path& path);
  void remove(int agent, const Path& path);
  int64_t collisions() const { return collisions_; }

 private:
  static constexpr int kNever = std::numeric_limits<int>::max();
  struct Visit {
    int32_t t;
    int32_t agent;
  };
  bool visits(int32_t cell, int t, int agent) const;
  int visits_after(int32_t cell, int t) const;

  std::vector<std::vector<Visit>> visits_;  // per cell, unsorted: the lists stay short
  std::vector<int> park_time_;              // last time of the path ending here (goals differ)
  int64_t collisions_ = 0;
};

}  // namespace mapfbench::baselines
