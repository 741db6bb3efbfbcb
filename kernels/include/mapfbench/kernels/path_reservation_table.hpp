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
        park_agent_(size_t(grid.size()), kNoAgent),
        is_touched_(size_t(grid.size()), 0) {}

  // Empties the table and points it at another path vector (same grid); the per-cell lists keep
  // their capacity, so a table reused from pass to pass allocates little.
  void reset(const std::vector<Path>& paths);

  // Reserves paths[agent] (as it is now in the path vector given at construction).
  void add(int agent);
  // Releases paths[agent]; call before the path vector entry changes.
  void remove(int agent);

  // The agent occupying `cell` at time t, or kNoAgent. (Paths in conflict with each other hold a
  // cell at once; then the lowest agent id among them.)
  int32_t occupant(int32_t cell, int t) const {
    const std::vector<Visit>& list = visits_[size_t(cell)];
    const auto it = first_at_or_after(list, t);
    if (it != list.end() && it->t == t) return it->agent;
    return park_time_[size_t(cell)] <= t ? park_agent_[size_t(cell)] : kNoAgent;
  }
  bool holds(int32_t agent, int32_t cell, int t) const {
    return position((*paths_)[size_t(agent)], t) == cell;
  }
  // Moving from -> to between t and t+1 hits no reserved vertex or swap: the rule of
  // move_respects_reservations, with the occupants of `to` at t and t + 1 found by one search
  // of its visits (both are adjacent in the list sorted by time).
  bool move_free(int32_t from, int32_t to, int t) const {
    const std::vector<Visit>& list = visits_[size_t(to)];
    const int park = park_time_[size_t(to)];
    auto it = first_at_or_after(list, t);
    int32_t now = kNoAgent;  // occupant(to, t)
    if (it != list.end() && it->t == t) {
      now = it->agent;
      while (it != list.end() && it->t == t) ++it;
    } else if (park <= t) {
      now = park_agent_[size_t(to)];
    }
    if (it != list.end() && it->t == t + 1) return false;  // a visit at t + 1
    if (park <= t + 1) return false;                       // parked there by t + 1
    if (from == to) return true;
    return now == kNoAgent || !holds(now, from, t + 1);
  }
  // The first time from which `cell` is free forever (0 when never visited): an agent whose goal
  // it is may only park there from then on.
  int free_from(int32_t cell) const {
    if (park_time_[size_t(cell)] != kNever) return kNever;
    const std::vector<Visit>& list = visits_[size_t(cell)];
    return list.empty() ? 0 : list.back().t + 1;
  }

  static int32_t position(const Path& p, int t) {
    return t < int(p.size()) ? p[size_t(t)] : p.back();
  }

 private:
  struct Visit {
    int32_t t;
    int32_t agent;
  };
  // A cell's visits sorted by (t, agent): on long maps hundreds of paths cross one corridor cell,
  // and a search of such a list beats the scan. Short lists are scanned (no branchy search).
  static std::vector<Visit>::const_iterator first_at_or_after(const std::vector<Visit>& list,
                                                              int t) {
    if (list.size() <= 8) {
      auto it = list.begin();
      while (it != list.end() && it->t < t) ++it;
      return it;
    }
    return std::lower_bound(list.begin(), list.end(), t,
                            [](const Visit& v, int time) { return v.t < time; });
  }

  void touch(int32_t cell) {
    if (is_touched_[size_t(cell)]) return;
    is_touched_[size_t(cell)] = 1;
    touched_.push_back(cell);
  }

  const std::vector<Path>* paths_;
  std::vector<std::vector<Visit>> visits_;  // per cell, sorted by (t, agent)
  std::vector<int> park_time_;
  std::vector<int32_t> park_agent_;
  std::vector<int32_t> touched_;  // cells add() reached since the reset, to clear
  std::vector<uint8_t> is_touched_;
};

}  // namespace mapfbench::kernels
