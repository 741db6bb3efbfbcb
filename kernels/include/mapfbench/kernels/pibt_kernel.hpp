// One step of PIBT, the reusable building block: Okumura, Machida, Défago, Tamura, "Priority
// Inheritance with Backtracking for Iterative Multi-agent Path Finding", AIJ 2022.
//
// Given the current configuration, agents in priority order each claim a next cell (best
// distance first); an agent that claims a cell occupied by an undecided agent makes that agent
// move first (priority inheritance), and backtracks to its next candidate if it cannot.
// Vertex- and swap-freeness hold by construction. LaCAM calls it with some agents' next cells
// fixed in advance (constraints); FHHF's resolver calls it on a group with space-time obstacles.
//
// Optional swap operation (Okumura, "Engineering LaCAM*", AAMAS-24, as in PIBT with swap): when
// two agents meet head-on in a corridor, plain PIBT can only push one of them back forever; with
// swap on, the agent detects that a swap is both required and possible (a branching cell exists
// down the corridor), moves the "wrong" way and pulls the other agent behind it.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mapfbench/grid.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/kernels/pibt_preferences.hpp"
#include "mapfbench/rng.hpp"

namespace mapfbench::kernels {

// No space-time obstacles (the classic setting).
struct NoObstacles {
  bool allowed(int /*agent*/, int32_t /*from*/, int32_t /*to*/) const { return true; }
};

class PibtKernel {
 public:
  static constexpr int32_t kUndecided = -1;

  explicit PibtKernel(const Grid& grid)
      : grid_(&grid),
        occupied_now_(size_t(grid.size()), -1),
        occupied_next_(size_t(grid.size()), -1) {}

  // Turns the swap operation on (needs every agent's goal: an agent parked on a dead end at
  // its goal is not an obstacle the swap must clear) or off (empty span, the default).
  void set_swap(std::span<const int32_t> goals) { goals_ = goals; }
  bool swap_enabled() const { return !goals_.empty(); }
  // Preferred next cells tried first (nullptr, the default: none). Not owned.
  void set_preferences(const PibtPreferences* preferences) { preferences_ = preferences; }

  // Computes `to` from `from` (both indexed by agent). Entries of `to` that are not kUndecided
  // on entry are constraints: fixed beforehand (the caller guarantees they are mutually
  // conflict-free; see constraints_consistent). `order` lists the agents to plan, highest
  // priority first; agents not in `order` must have a fixed `to`.
  //   dist(agent, cell) -> int   distance to the agent's goal
  //   obstacles.allowed(agent, from_cell, to_cell) -> bool   space-time obstacles
  // Ties between equally good cells are broken by counter_hash(seed, agent, t, cell).
  // Returns false if an agent could not be given any cell (possible only with constraints or
  // obstacles); `to` is then incomplete and must not be used.
  template <class Dist, class Obstacles = NoObstacles>
  bool step(const Config& from, Config& to, std::span<const int> order, Dist&& dist, uint64_t seed,
            int t, const Obstacles& obstacles = Obstacles{}) {
    const int n = int(from.size());
    for (int i = 0; i < n; ++i) occupied_now_[size_t(from[size_t(i)])] = i;
    touched_.clear();
    for (int i = 0; i < n; ++i)
      if (to[size_t(i)] != kUndecided) claim(to[size_t(i)], i);
    bool ok = true;
    for (int i : order) {
      if (to[size_t(i)] != kUndecided) continue;
      if (!assign(i, -1, from, to, dist, seed, t, obstacles) && to[size_t(i)] == kUndecided) {
        ok = false;
        break;
      }
    }
    // Clear only the cells touched, so a step costs O(agents), not O(cells).
    for (int i = 0; i < n; ++i) occupied_now_[size_t(from[size_t(i)])] = -1;
    for (int32_t c : touched_) occupied_next_[size_t(c)] = -1;
    return ok;
  }

  // True when the fixed entries of `to` have no vertex or swap conflict among themselves.
  bool constraints_consistent(const Config& from, const Config& to);

 private:
  void claim(int32_t cell, int agent) {
    if (occupied_next_[size_t(cell)] == -1) touched_.push_back(cell);
    occupied_next_[size_t(cell)] = agent;
  }

  // Returns true when `i` got a cell it wanted to move to. Returns false when it had to stay
  // (to[i] = from[i]) or, with constraints/obstacles, could not even stay (to[i] undecided).
  template <class Dist, class Obstacles>
  bool assign(int i, int parent, const Config& from, Config& to, Dist& dist, uint64_t seed, int t,
              const Obstacles& obstacles) {
    const int32_t here = from[size_t(i)];
    // Candidates: neighbours and staying, by (distance, hashed tie-break). At most 5 entries,
    // so an insertion sort on a stack array is the cheapest correct choice.
    struct Cand {
      int32_t cell;
      int32_t d;
      uint64_t tie;
    };
    std::array<Cand, 5> cands;
    int m = 0;
    // counter_hash(seed, i, t, tie_break, c), its common part mixed once for the 5 cells.
    const uint64_t tie_prefix =
        counter_hash_prefix(seed, uint64_t(i), uint64_t(t), RngPurpose::tie_break);
    auto push = [&](int32_t c) {
      cands[size_t(m++)] = {c, int32_t(dist(i, c)), counter_hash_finish(tie_prefix, uint64_t(c))};
    };
    for (int32_t c : grid_->neighbors(here)) push(c);
    push(here);
    for (int a = 1; a < m; ++a)
      for (int b = a; b > 0; --b) {
        const Cand& x = cands[size_t(b - 1)];
        const Cand& y = cands[size_t(b)];
        if (y.d < x.d || (y.d == x.d && y.tie < x.tie)) {
          std::swap(cands[size_t(b - 1)], cands[size_t(b)]);
        } else {
          break;
        }
      }

    if (preferences_ != nullptr) {
      const int32_t p = preferences_->preferred(i, here);
      for (int k = 1; k < m; ++k)
        if (cands[size_t(k)].cell == p) {
          std::rotate(cands.begin(), cands.begin() + k, cands.begin() + k + 1);
          break;
        }
    }
    int swap_agent = -1;
    if (swap_enabled()) {
      swap_agent = find_swap_agent(i, cands[0].cell, from, to, dist);
      // Moving away from the preferred cell is what lets the other agent through.
      if (swap_agent != -1) std::reverse(cands.begin(), cands.begin() + m);
    }

    for (int k = 0; k < m; ++k) {
      const int32_t u = cands[size_t(k)].cell;
      if (occupied_next_[size_t(u)] != -1) continue;  // vertex conflict
      const int ak = occupied_now_[size_t(u)];
      if (ak != -1 && ak != i && to[size_t(ak)] == here) continue;  // swap conflict
      if (!obstacles.allowed(i, here, u)) continue;
      claim(u, i);
      to[size_t(i)] = u;
      if (ak != -1 && ak != i && to[size_t(ak)] == kUndecided) {
        assign(ak, i, from, to, dist, seed, t, obstacles);
        const int32_t went = to[size_t(ak)];
        if (went != kUndecided && went != u) {  // the pushed agent made room
          if (k == 0) pull(swap_agent, here, from, to, obstacles);
          return true;
        }
        // It had to stay on u, or could not move at all: release u, try the next candidate.
        if (went == kUndecided && occupied_next_[size_t(u)] == i) occupied_next_[size_t(u)] = -1;
        continue;
      }
      if (k == 0) pull(swap_agent, here, from, to, obstacles);
      return true;
    }
    // No cell to move to: stay. The only tentative claim on `here` can be the parent's (it is
    // what pushed us), and the parent then moves on; any other claim is a constraint.
    const int holder = occupied_next_[size_t(here)];
    if ((holder != -1 && holder != parent) || !obstacles.allowed(i, here, here)) {
      to[size_t(i)] = kUndecided;
      return false;
    }
    claim(here, i);
    to[size_t(i)] = here;
    return false;
  }

  // The swap operation's pull: the agent being swapped follows into the cell just vacated.
  template <class Obstacles>
  void pull(int j, int32_t here, const Config& from, Config& to, const Obstacles& obstacles) {
    if (j == -1 || to[size_t(j)] != kUndecided || occupied_next_[size_t(here)] != -1) return;
    if (!obstacles.allowed(j, from[size_t(j)], here)) return;
    claim(here, j);
    to[size_t(j)] = here;
  }

  // A cell that does not count as a way out: the one we come from, or a dead end holding an
  // agent parked at its own goal.
  bool blocked_for_swap(int32_t u, int32_t came_from) const {
    if (u == came_from) return true;
    if (grid_->neighbors(u).size() != 1) return false;
    const int k = occupied_now_[size_t(u)];
    return k != -1 && goals_[size_t(k)] == u;
  }

  // The agent i must swap with (and can), or -1. Either the undecided agent on i's preferred
  // cell, or ("clear" case, as in push-and-swap) a neighbour that i would otherwise push ahead
  // of itself down a corridor.
  template <class Dist>
  int find_swap_agent(int i, int32_t best, const Config& from, const Config& to, Dist& dist) {
    const int32_t here = from[size_t(i)];
    const int j = occupied_now_[size_t(best)];
    if (j != -1 && j != i && to[size_t(j)] == kUndecided &&
        swap_required(i, j, here, from[size_t(j)], dist) && swap_possible(from[size_t(j)], here))
      return j;
    if (best != here) {
      for (int32_t u : grid_->neighbors(here)) {
        const int k = occupied_now_[size_t(u)];
        if (k != -1 && from[size_t(k)] != best && swap_required(k, i, here, best, dist) &&
            swap_possible(best, here))
          return k;
      }
    }
    return -1;
  }

  // Walks the corridor ahead of the pusher: a swap is required when no branching cell lets the
  // puller step aside before the pusher is past it, and both agents want to cross.
  template <class Dist>
  bool swap_required(int pusher, int puller, int32_t v_pusher, int32_t v_puller, Dist& dist) {
    int32_t next = -1;
    while (dist(pusher, v_puller) < dist(pusher, v_pusher)) {
      int exits = 0;
      for (int32_t u : grid_->neighbors(v_puller))
        if (!blocked_for_swap(u, v_pusher)) {
          ++exits;
          next = u;
        }
      if (exits >= 2) return false;  // the puller can step aside at v_puller
      if (exits == 0) break;
      v_pusher = v_puller;
      v_puller = next;
    }
    return dist(puller, v_pusher) < dist(puller, v_puller) &&
           (dist(pusher, v_pusher) == 0 || dist(pusher, v_puller) < dist(pusher, v_pusher));
  }

  // Simulates the pull backwards: possible when a branching cell is reached before looping.
  bool swap_possible(int32_t v_pusher, int32_t v_puller) const {
    const int32_t origin = v_pusher;
    int32_t next = -1;
    while (v_puller != origin) {
      int exits = 0;
      for (int32_t u : grid_->neighbors(v_puller))
        if (!blocked_for_swap(u, v_pusher)) {
          ++exits;
          next = u;
        }
      if (exits >= 2) return true;
      if (exits == 0) return false;
      v_pusher = v_puller;
      v_puller = next;
    }
    return false;
  }

  const Grid* grid_;
  std::span<const int32_t> goals_;
  const PibtPreferences* preferences_ = nullptr;
  std::vector<int32_t> occupied_now_;
  std::vector<int32_t> occupied_next_;
  std::vector<int32_t> touched_;
};

}  // namespace mapfbench::kernels
