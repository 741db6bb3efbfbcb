// FhhfPlanner::set_goals, for lifelong MAPF: new goals between steps. Only what depends on a
// goal changes: the agent's distance search (the oracle caches searches per goal) and its PIBT
// priority, which restarts as when an agent reaches its goal. Every stage reads the goals from
// the step's context, so the next step plans for the new ones.
#include "planners/fhhf/fhhf_planner.hpp"

namespace mapfbench::fhhf {

void FhhfPlanner::set_goals(std::span<const int32_t> goals) {
  for (size_t a = 0; a < goals_.size(); ++a) {
    if (goals[a] == goals_[a]) continue;
    goals_[a] = goals[a];
    dist_->set_goal(int(a), goals[a]);
    priorities_.advance(int(a), /*at_goal=*/true);
  }
}

}  // namespace mapfbench::fhhf
