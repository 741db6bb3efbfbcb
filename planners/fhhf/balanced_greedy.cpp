// The paper's individual planner (Li, Zanardi, Zardini, "MAPF via Finite-Horizon Hierarchical
// Factorization", stage 1): step to the neighbour (or stay) with the smallest backward distance
// to the goal; ties are broken by a per-(seed, agent, t, cell) hash so load spreads uniformly.
#include <algorithm>
#include <array>
#include <vector>

#include "mapfbench/registry.hpp"
#include "mapfbench/rng.hpp"
#include "planners/fhhf/individual_planner.hpp"

namespace mapfbench::fhhf {
namespace {

class BalancedGreedy final : public IndividualPlanner {
 public:
  BalancedGreedy(Params& /*params*/, const Context& /*ctx*/) {}

  void begin_run(int agents, int horizon) override {
    width_ = size_t(horizon + 1);
    cache_.assign(size_t(agents) * width_, -1);
    cache_t_.assign(size_t(agents), -2);
    cache_goal_.assign(size_t(agents), -1);
  }

  bool plan(const StageContext& ctx, int agent, const SpaceTimeObstacles& obstacles,
            std::span<int32_t> path) override {
    const int32_t goal = ctx.goals[size_t(agent)];
    int32_t c = ctx.current[size_t(agent)];
    path[0] = c;
    int first = 1;
    // A free plan is a pure function of (agent, goal, cell, absolute time), so when the agent
    // did execute the first step of its last free plan, toward the same goal, that plan shifted
    // by one is exactly what a fresh plan would give for H - 1 steps: only the last step is new.
    // This makes stage 1 of a steady-state step O(1) per agent instead of H greedy steps with
    // their distance queries. (Goals change only in lifelong MAPF.)
    const bool cacheable =
        obstacles.empty() && cache_t_.size() > size_t(agent) && width_ == size_t(ctx.horizon + 1);
    if (cacheable) {
      int32_t* cached = cache_.data() + size_t(agent) * width_;
      if (cache_t_[size_t(agent)] == ctx.t - 1 && cached[1] == c &&
          cache_goal_[size_t(agent)] == goal) {
        std::copy(cached + 1, cached + width_, path.begin());
        first = ctx.horizon;
        c = path[size_t(ctx.horizon - 1)];
      }
    }
    for (int k = first; k <= ctx.horizon; ++k) {
      const uint64_t t = uint64_t(ctx.t + k);
      const int32_t next = obstacles.empty() ? free_step(ctx, agent, goal, c, t)
                                             : constrained_step(ctx, agent, c, t, k, obstacles);
      if (next < 0) return false;
      path[size_t(k)] = c = next;
    }
    if (cacheable) {
      std::copy(path.begin(), path.end(), cache_.begin() + std::ptrdiff_t(size_t(agent) * width_));
      cache_t_[size_t(agent)] = ctx.t;
      cache_goal_[size_t(agent)] = goal;
    }
    return true;
  }

 private:
  struct Cand {
    int32_t cell;
    int32_t d;
    uint64_t tie;
  };

  // counter_hash(seed, agent, t, tie_break, cell) is tie(prefix(...), cell): the common part is
  // mixed once for the neighbours of a cell.
  static uint64_t tie_prefix(const StageContext& ctx, int agent, uint64_t t) {
    return counter_hash_prefix(ctx.seed, uint64_t(agent), t, RngPurpose::tie_break);
  }
  static uint64_t tie(uint64_t prefix, int32_t cell) {
    return counter_hash_finish(prefix, uint64_t(cell));
  }

  // Without obstacles the best move is a neighbour one closer to the goal (4-connected grids
  // are bipartite, so neighbours differ by exactly one), and the winner among those is the one
  // with the smallest hash. Walking the neighbours in hash order and stopping at the first that
  // is one closer needs the fewest distance queries, which is what keeps the first step cheap.
  static int32_t free_step(const StageContext& ctx, int agent, int32_t goal, int32_t c,
                           uint64_t t) {
    if (c == goal) return c;
    const int32_t dc = ctx.dist->get(agent, c);
    std::array<Cand, 4> cands{};
    int m = 0;
    const uint64_t prefix = tie_prefix(ctx, agent, t);
    for (int32_t n : ctx.grid->neighbors(c)) cands[size_t(m++)] = {n, 0, tie(prefix, n)};
    sort(cands, m);
    for (int i = 0; i < m; ++i)
      if (ctx.dist->get(agent, cands[size_t(i)].cell) == dc - 1) return cands[size_t(i)].cell;
    return c;  // unreachable goal: wait
  }

  static int32_t constrained_step(const StageContext& ctx, int agent, int32_t c, uint64_t t, int k,
                                  const SpaceTimeObstacles& obstacles) {
    std::array<Cand, 5> cands{};
    int m = 0;
    const uint64_t prefix = tie_prefix(ctx, agent, t);
    auto push = [&](int32_t n) {
      cands[size_t(m++)] = {n, ctx.dist->get(agent, n), tie(prefix, n)};
    };
    for (int32_t n : ctx.grid->neighbors(c)) push(n);
    push(c);
    sort(cands, m);
    for (int i = 0; i < m; ++i)
      if (obstacles.allowed(c, cands[size_t(i)].cell, k)) return cands[size_t(i)].cell;
    return -1;
  }

  // Last free plan per agent (row of H + 1 cells) and the timestep it was made at.
  size_t width_ = 0;
  std::vector<int32_t> cache_;
  std::vector<int> cache_t_;
  std::vector<int32_t> cache_goal_;

  // At most five entries: insertion sort by (distance, hash).
  template <size_t N>
  static void sort(std::array<Cand, N>& a, int m) {
    for (int i = 1; i < m; ++i)
      for (int j = i; j > 0; --j) {
        const Cand& x = a[size_t(j - 1)];
        const Cand& y = a[size_t(j)];
        if (y.d < x.d || (y.d == x.d && y.tie < x.tie))
          std::swap(a[size_t(j - 1)], a[size_t(j)]);
        else
          break;
      }
  }
};

}  // namespace

MAPFBENCH_REGISTER(IndividualPlanner, BalancedGreedy, "balanced_greedy",
                   "greedy descent of the exact goal distance, hashed tie-breaks (the paper's)")

}  // namespace mapfbench::fhhf
