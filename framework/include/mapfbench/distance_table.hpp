// Lazy per-goal shortest-path distances (a Distances engine): a backward BFS from each agent's
// goal that expands only as far as the queries so far needed, and resumes from where it stopped.
//
// Thread safety, by design: queries for different agents may run concurrently (each agent's
// table is separate memory); queries for the same agent must come from one thread at a time.
// Every parallel stage of the planners is partitioned by agent, which is what enforces it.
// Once an agent's table is complete (complete_all, or its BFS ran out) queries only read it, so
// any number of threads may then query it at once (LaCAM's parallel PIBT runs and refiners).
//
// Storage: 16-bit distances whenever the map has fewer passable cells than 0xFFFE (every
// MovingAI benchmark map but orz900d), halving the memory an offline planner's full tables
// touch; 32-bit otherwise. On a sparse map (at most kIndexedShare of its cells passable) a table
// holds one entry per passable cell, found through the grid's passable index, instead of one per
// cell: 1,000 tables on orz900d (96,603 of 978,096 cells pass) are 0.39 GB instead of 3.9 GB,
// and zeroing those pages was three quarters of `lacam`'s time there. Dense maps keep the
// direct layout (no extra load per query).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "mapfbench/distances.hpp"
#include "mapfbench/grid.hpp"

namespace mapfbench {

class DistanceTable final : public Distances {
 public:
  DistanceTable(const Grid& grid, std::span<const int32_t> goals);

  // Exact 4-connected distance from `cell` to agent's goal (kInf when unreachable).
  int32_t get(int agent, int32_t cell) override {
    auto& t = tables_[static_cast<size_t>(agent)];
    const int32_t k = entry(cell);
    if (k < 0) return kInf;  // a blocked cell (only an indexed table can tell without a search)
    if (compact_) {
      if (t.dist16 != nullptr) {
        const uint16_t d = t.dist16[static_cast<size_t>(k)];
        if (d < kUnreachable16) return d;
        if (d == kUnreachable16) return kInf;
      }
    } else if (t.dist32 != nullptr) {
      const int32_t d = t.dist32[static_cast<size_t>(k)];
      if (d != kUnknown) return d;
    }
    return expand_until(agent, cell);
  }

  // Runs every agent's BFS to completion (in parallel with TBB); offline planners use this.
  void complete_all();
  // The same, but agents not yet started are skipped once `stop()` returns true (so a planner
  // can honour its deadline); skipped tables stay lazy and remain fully usable.
  void complete_all(const std::function<bool()>& stop);
  // Cells settled so far for an agent (how far its lazy BFS went).
  int64_t settled(int agent) const;
  int num_agents() const override { return static_cast<int>(tables_.size()); }
  // Whether tables hold one entry per passable cell (a sparse map) rather than one per cell.
  bool indexed() const { return index_ != nullptr; }

 private:
  // Maps with at most this share of passable cells index their tables by the passable index.
  static constexpr double kIndexedShare = 0.75;
  static constexpr int32_t kUnknown = -1;
  static constexpr uint16_t kUnknown16 = 0xFFFF;
  static constexpr uint16_t kUnreachable16 = 0xFFFE;
  struct FreeDeleter {
    void operator()(void* p) const;
  };
  using Block = std::unique_ptr<void, FreeDeleter>;
  struct Table {
    // One array of entries() entries, in `own` (a lazily started table) or in an arena slice
    // (tables started by complete_all share one allocation, so 900 tables are a few huge pages
    // rather than 25,000 page faults).
    uint16_t* dist16 = nullptr;  // compact storage: kUnknown16 until settled
    int32_t* dist32 = nullptr;   // wide storage: kUnknown until settled
    Block own;
    std::vector<int32_t> queue;  // BFS queue, one slot per passable cell; [head, tail) open
    size_t head = 0;
    size_t tail = 0;
    int64_t settled = 0;
    bool complete = false;  // the BFS ran out: every reachable cell is settled
  };
  int32_t expand_until(int agent, int32_t cell);
  void init(int agent);
  void start(Table& t, int agent, void* storage);  // fills storage with "unknown", seeds the goal
  void complete(int agent, std::vector<int32_t>& scratch);
  template <class D, bool kIndexed>
  void expand(D* dist, Table& t, int32_t target, D unknown);
  template <class D>
  void expand(D* dist, Table& t, int32_t target, D unknown);
  // Where a cell's distance is stored in a table (-1: a blocked cell of an indexed table).
  int32_t entry(int32_t cell) const { return index_ != nullptr ? index_[size_t(cell)] : cell; }
  size_t entries() const {
    return index_ != nullptr ? size_t(grid_->num_passable()) : size_t(grid_->size());
  }
  size_t entry_bytes() const { return compact_ ? sizeof(uint16_t) : sizeof(int32_t); }

  const Grid* grid_;
  bool compact_;
  const int32_t* index_;  // the grid's passable index on a sparse map, null on a dense one
  std::vector<int32_t> goals_;
  std::vector<Table> tables_;
  std::vector<Block> arenas_;
};

}  // namespace mapfbench
