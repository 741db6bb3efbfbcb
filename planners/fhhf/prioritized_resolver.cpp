// Ablation resolver for FHHF stage 4: prioritized planning (Erdmann & Lozano-Perez 1987; Silver
// 2005) inside the group: members in PIBT-priority order, each planned by an injected individual
// planner around the committed agents and the members planned before it.
#include <tbb/enumerable_thread_specific.h>

#include <memory>
#include <vector>

#include "mapfbench/kernels/pibt_priorities.hpp"
#include "mapfbench/registry.hpp"
#include "planners/fhhf/conflict_resolver.hpp"
#include "planners/fhhf/individual_planner.hpp"
#include "planners/fhhf/stage_reserve.hpp"

namespace mapfbench::fhhf {
namespace {

class PrioritizedResolver final : public ConflictResolver {
 public:
  PrioritizedResolver(Params& params, const Context& ctx) {
    const std::string name =
        params.component("planner", "spacetime_astar", "individual planner used for each member");
    Params child = params.child("planner");
    planner_ = Registry<IndividualPlanner>::instance().create(name, child, ctx);
  }

  bool resolve(const StageContext& ctx, std::span<const int> group,
               const kernels::HorizonReservationTable& committed, PathTable& paths) override {
    Scratch& s = scratch_.local();
    s.order.assign(group.begin(), group.end());
    kernels::sort_by_priority(s.order, ctx.priority);
    s.planned.reset(ctx.horizon, group.size());
    const SpaceTimeObstacles obstacles(&committed, &s.planned);
    for (int a : s.order) {
      // Under a step time limit a large group stops before the stage reserve (a failure: the
      // step is then the fallback's); one member's search is the most it overruns that by.
      if (ctx.budget != nullptr && ctx.budget->has_step_time_limit() &&
          stage_should_stop(*ctx.budget))
        return false;
      if (!planner_->plan(ctx, a, obstacles, paths.row(a))) return false;
      s.planned.add(a, paths.row(a));
    }
    return true;
  }

 private:
  struct Scratch {
    std::vector<int> order;
    kernels::HorizonReservationTable planned;
  };
  std::unique_ptr<IndividualPlanner> planner_;
  tbb::enumerable_thread_specific<Scratch> scratch_;
};

}  // namespace

MAPFBENCH_REGISTER(ConflictResolver, PrioritizedResolver, "prioritized",
                   "sequential space-time planning of the members in priority order")

}  // namespace mapfbench::fhhf
