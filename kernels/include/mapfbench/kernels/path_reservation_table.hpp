// Space-time reservations of complete agent paths, for re-planning one agent around all the others
// (LaCAM*'s LNS refiner). A path is the agent's cells at t = 0..T with T its arrival; after T the
// agent stays parked on its goal forever, which the table records as one park time per cell
// instead of per-step entries. Contrast HorizonReservationTable, which knows only H steps ahead.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "mapfbench/grid.hpp"
#include "mapfbench/kernels/reservation_rule.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench::kernels {

class PathReservationTable {
 public:
  static constexpr int kNever = std::numeric_limits<int>::max();

  PathReservationTable(const Grid& grid, const std::vector<Path>& paths)
      : paths_(&paths),
        visits_(size_t(grid.size())),
        park_time_(size_t(grid.size()), kNever),
        park_agent_(size_t(grid.size()), kNoAgent) {}

  // Reserves paths[agent] (as it is now in the path vector given at construction).
  void add(int agent);
  // Releases paths[agent]; call before the path vector entry changes.
  void remove(int agent);

  // The agent occupying `cell` at time t, or kNoAgent.
  int32_t occupant(int32_t cell, int t) const {
    for (const Visit& v : visits_[size_t(cell)])
      if (v.t == t) return v.agent;
    return park_time_[size_t(cell)] <= t ? park_agent_[size_t(cell)] : kNoAgent;
  }
  bool holds(int32_t agent, int32_t cell, int t) const {
    return position((*paths_)[size_t(agent)], t) == cell;
  }
  // Moving from -> to between t and t+1 hits no reserved vertex or swap.
  bool move_free(int32_t from, int32_t to, int t) const {
    return move_respects_reservations(*this, from, to, t);
  }
  // The first time from which `cell` is free forever (0 when never visited): an agent whose goal
  // it is may only park there from then on.
  int free_from(int32_t cell) const {
    if (park_time_[size_t(cell)] != kNever) return kNever;
    int last = -1;
    for (const Visit& v : visits_[size_t(cell)]) last = std::max(last, v.t);
    return last + 1;
  }

  static int32_t position(const Path& p, int t) {
    return t < int(p.size()) ? p[size_t(t)] : p.back();
  }

 private:
  struct Visit {
    int32_t t;
    int32_t agent;
  };
  const std::vector<Path>* paths_;
  std::vector<std::vector<Visit>> visits_;  // per cell; short lists, so a scan beats a hash
  std::vector<int> park_time_;
  std::vector<int32_t> park_agent_;
};

}  // namespace mapfbench::kernels
