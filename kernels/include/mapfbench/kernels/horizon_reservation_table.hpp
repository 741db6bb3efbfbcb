// Space-time reservations over a planning window: the H-step paths of agents whose plans are
// fixed, for offsets 0..H from now (FHHF's committed agents, or a prioritized planner's members
// planned so far). Beyond the horizon nothing is known, so every move there is allowed; contrast
// PathReservationTable, whose complete paths end with the agent parked on its goal forever.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "mapfbench/kernels/reservation_rule.hpp"
#include "mapfbench/kernels/space_time_hash.hpp"

namespace mapfbench::kernels {

class HorizonReservationTable {
  static_assert(SpaceTimeHash::kNone == kNoAgent);

 public:
  void reset(int horizon, size_t expected_agents) {
    horizon_ = horizon;
    hash_.reset(horizon, expected_agents * size_t(horizon + 1));
  }
  void clear() { hash_.clear(); }
  int horizon() const { return horizon_; }

  // Reserves path[0..H] for `agent` (the caller guarantees it is conflict-free with the table).
  void add(int agent, std::span<const int32_t> path) {
    for (int k = 0; k <= horizon_; ++k) hash_.insert(path[size_t(k)], k, agent);
  }
  // Releases what add(agent, path) reserved (a refiner re-planning an agent around the rest).
  void remove(int agent, std::span<const int32_t> path) {
    for (int k = 0; k <= horizon_; ++k)
      if (hash_.get(path[size_t(k)], k) == agent) hash_.erase(path[size_t(k)], k);
  }
  // The agent holding `cell` at offset k, or kNoAgent.
  int32_t occupant(int32_t cell, int k) const { return hash_.get(cell, k); }
  bool holds(int32_t agent, int32_t cell, int k) const { return hash_.get(cell, k) == agent; }

  // The move from -> to arriving at offset k (1..H; later offsets are unconstrained).
  bool move_allowed(int32_t from, int32_t to, int k) const {
    if (k > horizon_) return true;
    return move_respects_reservations(*this, from, to, k - 1);
  }
  // True when the whole path (offsets 1..H) respects the table.
  bool path_allowed(std::span<const int32_t> path) const {
    for (int k = 1; k <= horizon_; ++k)
      if (!move_allowed(path[size_t(k - 1)], path[size_t(k)], k)) return false;
    return true;
  }

 private:
  int horizon_ = 0;
  SpaceTimeHash hash_;
};

}  // namespace mapfbench::kernels
