// Single-agent A* in space-time (cell, t) around other agents' reservations, one search written
// once for its two uses:
//   plan_to_goal: a complete path, minimal arrival time T after which the agent can stay on its
//     goal forever, around PathReservationTable, within a cost bound (LaCAM*'s LNS refiner: the
//     role SIPP plays in Okumura, "Engineering LaCAM*", AAMAS-24);
//   plan_window: exactly H steps, minimal cost (one per step except waiting on the goal, plus the
//     exact goal distance of the leaf), around horizon-bounded obstacles (FHHF's space-time
//     individual planner; Silver, "Cooperative Pathfinding", AIIDE 2005, windowed).
// Both close (cell, t) on pop and prefer, among equal f, the deeper node (it commits to one of many
// equal paths); the window search breaks the remaining ties by a counter hash. The scratch (node
// arena, open heap, closed set) is reused between searches, so a warm search allocates nothing.
// The goal search, whose paths are long (hundreds of steps on a maze), keeps its closed set in a
// per-cell time window (SpaceTimeClosedSet) and its heap entries in 16 bytes (its ties are all
// equal): the same pops in the same order as with a hash and the general entry, at less memory
// traffic per expansion.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "mapfbench/budget.hpp"
#include "mapfbench/grid.hpp"
#include "mapfbench/kernels/path_reservation_table.hpp"
#include "mapfbench/kernels/space_time_closed_set.hpp"
#include "mapfbench/kernels/space_time_hash.hpp"
#include "mapfbench/rng.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench::kernels {

// What plan_window needs besides the distances and the obstacles.
struct WindowQuery {
  int agent = 0;
  int32_t start = 0;
  int32_t goal = 0;
  int horizon = 1;
  int t = 0;  // the time of `start`, for the tie-breaking hash
  uint64_t seed = 0;
  int max_expansions = 1;  // the search fails once it has expanded this many nodes
};

class SpaceTimeAstar {
 public:
  // Nodes one plan_to_goal may expand: a refinement step is cheap or skipped.
  static constexpr int64_t kMaxGoalExpansions = 200000;

  // A shortest path start -> goal with arrival time <= max_cost into `out` (cells at t = 0..T),
  // free of every reservation. False when none exists within the bound, max_expansions
  // (kMaxGoalExpansions unless a caller bounds its work tighter) or the budget. dist(cell) is the
  // agent's exact distance to `goal`.
  template <class Dist>
  bool plan_to_goal(const Grid& grid, int32_t start, int32_t goal, Dist&& dist,
                    const PathReservationTable& reservations, int max_cost, const Budget& budget,
                    Path& out, int64_t max_expansions = kMaxGoalExpansions) {
    const int free_from = reservations.free_from(goal);
    if (free_from == PathReservationTable::kNever) return false;
    ToGoal<Dist> problem{dist,
                         reservations,
                         budget,
                         goal,
                         free_from,
                         max_cost,
                         std::min(max_expansions, kMaxGoalExpansions)};
    if (!search(grid, start, max_cost, problem)) return false;
    out.resize(size_t(nodes_[size_t(found_)].t) + 1);
    trace(out);
    return true;
  }

  // Nodes expanded by every search so far (for measurements).
  int64_t expansions() const { return expansions_; }

  // The cheapest H-step path from q.start into path[0..H] whose moves obstacles.allowed(from,
  // to, k) accepts (k: the arrival offset). False when the cap is reached first or there is no
  // such path. dist(cell) is the agent's exact distance to q.goal.
  template <class Dist, class Obstacles>
  bool plan_window(const Grid& grid, const WindowQuery& q, Dist&& dist, const Obstacles& obstacles,
                   std::span<int32_t> path) {
    Window<Dist, Obstacles> problem{dist, obstacles, q};
    if (!search(grid, q.start, q.horizon, problem)) return false;
    trace(path);
    return true;
  }

 private:
  struct Node {
    int32_t cell;
    int32_t t;
    int32_t g;
    int32_t parent;
  };
  struct Open {
    int32_t f;
    int32_t t;
    uint64_t tie;
    int32_t node;
  };
  // Smallest f first, then the deepest t, then the smallest tie.
  struct Later {
    bool operator()(const Open& a, const Open& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.t != b.t) return a.t < b.t;
      return a.tie > b.tie;
    }
  };

  // A search problem gives the loop below its heuristic h(cell, t), step costs, bound (pruned),
  // ties, obstacles (allowed(from, to, t) for the move t -> t + 1) and goal test. The two node
  // caps are not the same and stay as they were, so that no result changes: the window search
  // stops as soon as its cap is reached, the goal search still accepts a goal popped after it.
  template <class Dist>
  struct ToGoal {
    static constexpr bool kSkipClosedSuccessors = false;
    static constexpr bool kCompact = true;  // no ties, the flat closed set
    Dist& dist;
    const PathReservationTable& reservations;
    const Budget& budget;
    int32_t goal;
    int free_from;
    int max_cost;
    int64_t max_expansions;
    // Lower bound of the arrival from (cell, t) with g = t: reach the goal, not before it is free.
    int32_t h(int32_t cell, int32_t t) { return std::max(int32_t(dist(cell)), free_from - t); }
    int32_t step_cost(int32_t /*from*/, int32_t /*to*/) const { return 1; }
    bool pruned(int32_t f) const { return f > max_cost; }
    uint64_t tie(int32_t /*cell*/, int32_t /*t*/) const { return 0; }
    bool allowed(int32_t from, int32_t to, int32_t t) const {
      return reservations.move_free(from, to, t);
    }
    bool is_goal(int32_t cell, int32_t t) const { return cell == goal && t >= free_from; }
    bool stop_before_pop(int64_t /*expanded*/) const { return false; }
    bool stop_after_expanding(int64_t expanded) const {
      return expanded > max_expansions || ((expanded & 1023) == 0 && budget.expired());
    }
  };

  template <class Dist, class Obstacles>
  struct Window {
    static constexpr bool kSkipClosedSuccessors = true;
    static constexpr bool kCompact = false;
    Dist& dist;
    const Obstacles& obstacles;
    const WindowQuery& q;
    int32_t h(int32_t cell, int32_t /*t*/) { return int32_t(dist(cell)); }
    int32_t step_cost(int32_t from, int32_t to) const {
      return (from == q.goal && to == q.goal) ? 0 : 1;
    }
    bool pruned(int32_t /*f*/) const { return false; }
    // counter_hash(seed, agent, q.t + t, tie_break, cell); the successors of a node share t,
    // so the common part is mixed once per expansion (the same values).
    uint64_t tie(int32_t cell, int32_t t) {
      if (t != prefix_t) {
        prefix_t = t;
        prefix = counter_hash_prefix(q.seed, uint64_t(q.agent), uint64_t(q.t + t),
                                     RngPurpose::tie_break);
      }
      return counter_hash_finish(prefix, uint64_t(cell));
    }
    int32_t prefix_t = -1;
    uint64_t prefix = 0;
    bool allowed(int32_t from, int32_t to, int32_t t) const {
      return obstacles.allowed(from, to, t + 1);
    }
    bool is_goal(int32_t /*cell*/, int32_t t) const { return t == q.horizon; }
    bool stop_before_pop(int64_t expanded) const { return expanded >= q.max_expansions; }
    bool stop_after_expanding(int64_t /*expanded*/) const { return false; }
  };

  // The goal search's heap entry: f, then the deeper t first, in one key (f, t >= 0), so that
  // comparing keys gives exactly what Later gives on entries whose ties are equal.
  struct CompactOpen {
    uint64_t key;
    int32_t node;
  };
  struct CompactLater {
    bool operator()(const CompactOpen& a, const CompactOpen& b) const { return a.key > b.key; }
  };
  static uint64_t compact_key(int32_t f, int32_t t) {
    return (uint64_t(uint32_t(f)) << 32) | uint32_t(0x7fffffff - t);
  }

  // The search; `max_t` bounds the time of every node (the closed set's key layout). On success
  // found_ is the goal node.
  template <class Problem>
  bool search(const Grid& grid, int32_t start, int max_t, Problem& problem) {
    nodes_.clear();
    open_.clear();
    compact_open_.clear();
    if constexpr (Problem::kCompact) {
      flat_closed_.reset(grid, std::max(max_t, 0));
    } else {
      closed_.reset(std::max(max_t, 0), 256);
    }
    if (!push(problem, start, 0, 0, -1)) return false;
    int64_t expanded = 0;
    while (!open_empty<Problem>()) {
      if (problem.stop_before_pop(expanded)) {
        expansions_ += expanded;
        return false;
      }
      const int32_t id = pop<Problem>();
      const Node n = nodes_[size_t(id)];
      if constexpr (Problem::kCompact) {
        if (!flat_closed_.insert(n.cell, n.t)) continue;
      } else {
        if (closed_.insert(n.cell, n.t, 0) != SpaceTimeHash::kNone) continue;
      }
      if (problem.is_goal(n.cell, n.t)) {
        found_ = id;
        expansions_ += expanded;
        return true;
      }
      if (problem.stop_after_expanding(++expanded)) {
        expansions_ += expanded;
        return false;
      }
      auto relax = [&](int32_t to) {
        if (!problem.allowed(n.cell, to, n.t)) return;
        if constexpr (Problem::kSkipClosedSuccessors) {
          if (closed_.get(to, n.t + 1) != SpaceTimeHash::kNone) return;
        }
        push(problem, to, n.t + 1, n.g + problem.step_cost(n.cell, to), id);
      };
      for (int32_t to : grid.neighbors(n.cell)) relax(to);
      relax(n.cell);
    }
    expansions_ += expanded;
    return false;
  }

  template <class Problem>
  bool open_empty() const {
    if constexpr (Problem::kCompact) {
      return compact_open_.empty();
    } else {
      return open_.empty();
    }
  }
  template <class Problem>
  int32_t pop() {
    if constexpr (Problem::kCompact) {
      std::pop_heap(compact_open_.begin(), compact_open_.end(), CompactLater{});
      const int32_t id = compact_open_.back().node;
      compact_open_.pop_back();
      return id;
    } else {
      std::pop_heap(open_.begin(), open_.end(), Later{});
      const int32_t id = open_.back().node;
      open_.pop_back();
      return id;
    }
  }

  // Opens (cell, t) with cost g unless the problem's bound prunes it.
  template <class Problem>
  bool push(Problem& problem, int32_t cell, int32_t t, int32_t g, int32_t parent) {
    const int32_t f = g + problem.h(cell, t);
    if (problem.pruned(f)) return false;
    const int32_t id = int32_t(nodes_.size());
    nodes_.push_back({cell, t, g, parent});
    if constexpr (Problem::kCompact) {
      compact_open_.push_back({compact_key(f, t), id});
      std::push_heap(compact_open_.begin(), compact_open_.end(), CompactLater{});
    } else {
      open_.push_back({f, t, problem.tie(cell, t), id});
      std::push_heap(open_.begin(), open_.end(), Later{});
    }
    return true;
  }

  // The found path's cells by time into out[0..T].
  template <class Out>
  void trace(Out& out) const {
    for (int32_t k = found_; k != -1; k = nodes_[size_t(k)].parent)
      out[size_t(nodes_[size_t(k)].t)] = nodes_[size_t(k)].cell;
  }

  std::vector<Node> nodes_;
  std::vector<Open> open_;
  std::vector<CompactOpen> compact_open_;
  SpaceTimeHash closed_;
  SpaceTimeClosedSet flat_closed_;  // the goal search's (allocated on its first use)
  int64_t expansions_ = 0;
  int32_t found_ = -1;
};

}  // namespace mapfbench::kernels
