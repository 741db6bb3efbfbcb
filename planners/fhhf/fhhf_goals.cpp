// FhhfPlanner::set_goals, for lifelong MAPF: new goals between steps. Only what depends on a
// goal changes: the agent's distance search (the oracle caches searches per goal) and its PIBT
// priority, which restarts as when an agent reaches its goal. Every stage reads the goals from
// the step's context, so the next step plans for the new ones. A goal change also re-bases the
// livelock guard: the sum of goal distances it watches jumps with every new goal, so measured
// against the minimum reached for the old goals it would never reach a new one and would hand
// every `stall_steps`-th step of a lifelong run to the fallback; an agent reaching a goal is the
// progress the guard looks for.
#include <limits>

#include "planners/fhhf/fhhf_planner.hpp"

namespace mapfbench::fhhf {

void FhhfPlanner::set_goals(std::span<const int32_t> goals) {
  bool changed = false;
  for (size_t a = 0; a < goals_.size(); ++a) {
    if (goals[a] == goals_[a]) continue;
    changed = true;
    goals_[a] = goals[a];
    dist_->set_goal(int(a), goals[a]);
    priorities_.advance(int(a), /*at_goal=*/true);
  }
  if (changed) {
    best_distance_sum_ = std::numeric_limits<int64_t>::max();
    stalled_ = 0;
    // A rescue plans to fixed goals: its plan ends here, and lifelong runs get none.
    rescue_plan_.clear();
    rescue_next_ = 0;
    rescue_due_ = false;
    rescue_tried_ = true;
  }
}

}  // namespace mapfbench::fhhf
