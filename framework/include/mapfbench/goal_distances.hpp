// Exact distances to goals that change while agents move (lifelong MAPF), a Distances engine:
// one lazy backward BFS per goal cell, shared by every agent heading there, and kept for a while
// after its last agent has left it, in a least-recently-used cache of bounded memory. A goal that
// comes back (task lists repeat, warehouses have few stations) then costs nothing, and a new one
// costs one table fill plus the BFS layers its agent's queries need.
//
// Storage per table: one entry per passable cell (16 bits whenever distances fit, as in
// DistanceTable) and the last BFS layer, which is all a resumed search needs.
//
// Thread safety: agents with the same goal share a table, so queries must come from one thread
// at a time (the sequential planners that use it: PIBT run lifelong, the windowed baseline).
// set_goal() runs between queries, never during them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mapfbench/distances.hpp"
#include "mapfbench/grid.hpp"

namespace mapfbench {

class GoalDistances final : public Distances {
 public:
  // Memory the idle tables (goals no agent has any more) may use by default.
  static constexpr size_t kDefaultCacheBytes = size_t(256) << 20;

  GoalDistances(const Grid& grid, std::span<const int32_t> goals,
                size_t cache_bytes = kDefaultCacheBytes);

  int32_t get(int agent, int32_t cell) override {
    Table& t = tables_[size_t(slot_[size_t(agent)])];
    const size_t i = size_t(index_[size_t(cell)]);
    if (compact_) {
      const uint16_t d = t.dist16[i];
      if (d != kUnknown16) return d;
    } else {
      const int32_t d = t.dist32[i];
      if (d != kUnknown) return d;
    }
    return expand_until(t, cell);
  }
  int num_agents() const override { return int(slot_.size()); }

  // The agent heads for `goal` from now on. Reuses the table of that goal when one exists
  // (another agent's, or a cached idle one), else starts a fresh one.
  void set_goal(int agent, int32_t goal);
  int32_t goal(int agent) const { return tables_[size_t(slot_[size_t(agent)])].goal; }

  struct Counters {
    int64_t hits = 0;       // set_goal found a table of the goal
    int64_t misses = 0;     // set_goal started a fresh table
    int64_t evictions = 0;  // idle tables dropped to stay within the cache bound
    size_t tables = 0;      // tables held now (in use and idle)
    size_t idle = 0;        // of which no agent uses
  };
  Counters counters() const;
  // Idle tables kept at most (from the cache bytes and the table size; at least 16).
  size_t idle_capacity() const { return idle_cap_; }

 private:
  static constexpr int32_t kUnknown = -1;
  static constexpr uint16_t kUnknown16 = 0xFFFF;
  static constexpr int32_t kNone = -1;

  struct Table {
    int32_t goal = kNone;
    std::vector<uint16_t> dist16;  // per passable cell; kUnknown16 until settled
    std::vector<int32_t> dist32;   // the same for maps too large for 16 bits
    std::vector<int32_t> layer;    // the cells at distance `depth` (the BFS frontier)
    int32_t depth = 0;
    bool complete = false;               // the BFS ran out: unknown now means unreachable
    int refs = 0;                        // agents heading for `goal`
    int32_t prev = kNone, next = kNone;  // idle list links (most recently used first)
  };

  int32_t expand_until(Table& t, int32_t cell);
  template <class D>
  void expand_layer(Table& t, D* dist, D unknown);
  int32_t acquire(int32_t goal);
  void release(int32_t slot);
  void start(Table& t, int32_t goal);
  void unlink_idle(int32_t slot);
  void evict_idle();

  const Grid* grid_;
  bool compact_;
  const int32_t* index_;               // cell -> passable index (-1 when blocked): the grid's
  std::vector<int32_t> slot_;          // agent -> table
  std::vector<int32_t> slot_of_goal_;  // cell -> table of that goal, or kNone
  std::vector<Table> tables_;
  std::vector<int32_t> free_slots_;  // evicted tables, storage kept for reuse
  std::vector<int32_t> next_layer_;  // BFS scratch (one thread queries at a time)
  int32_t idle_head_ = kNone, idle_tail_ = kNone;
  size_t idle_ = 0;
  size_t idle_cap_ = 16;
  int64_t hits_ = 0, misses_ = 0, evictions_ = 0;
};

}  // namespace mapfbench
