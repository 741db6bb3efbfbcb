// An alternative individual planner for FHHF: the kernels' space-time A* in its window form, H
// steps deep around the reservation table (as in Silver's windowed cooperative A*, AIIDE 2005).
// Cost: one per step except waiting on the goal; the leaf at offset H adds its exact goal
// distance, which is also the (consistent) heuristic.
#include <tbb/enumerable_thread_specific.h>

#include "mapfbench/kernels/space_time_astar.hpp"
#include "mapfbench/registry.hpp"
#include "planners/fhhf/individual_planner.hpp"

namespace mapfbench::fhhf {
namespace {

class SpacetimeAstar final : public IndividualPlanner {
 public:
  SpacetimeAstar(Params& params, const Context& /*ctx*/)
      : max_expansions_(params.get<int>("max_expansions", 4000,
                                        "node cap per search; beyond it the search fails",
                                        at_least(1))) {}

  bool plan(const StageContext& ctx, int agent, const SpaceTimeObstacles& obstacles,
            std::span<int32_t> path) override {
    kernels::WindowQuery q;
    q.agent = agent;
    q.start = ctx.current[size_t(agent)];
    q.goal = ctx.goals[size_t(agent)];
    q.horizon = ctx.horizon;
    q.t = ctx.t;
    q.seed = ctx.seed;
    q.max_expansions = max_expansions_;
    auto h = [&](int32_t c) { return ctx.dist->get(agent, c); };
    if (astar_.local().plan_window(*ctx.grid, q, h, obstacles, path)) return true;
    if (!obstacles.empty()) return false;
    // Only a node cap below H can get here; the contract says plain planning always succeeds.
    int32_t c = q.start;
    path[0] = c;
    for (int k = 1; k <= q.horizon; ++k) {
      int32_t best = c;
      for (int32_t n : ctx.grid->neighbors(c))
        if (h(n) < h(best)) best = n;
      path[size_t(k)] = c = best;
    }
    return true;
  }

 private:
  int max_expansions_;
  tbb::enumerable_thread_specific<kernels::SpaceTimeAstar> astar_;
};

}  // namespace

MAPFBENCH_REGISTER(IndividualPlanner, SpacetimeAstar, "spacetime_astar",
                   "A* in space-time, H steps deep, around the reservation table")

}  // namespace mapfbench::fhhf
