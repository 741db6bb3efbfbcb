// The `fcfs` task scheduler of lifelong MAPF (first come, first served): free agents, in the
// order they became free, take the open tasks in the order they were revealed, wherever the
// agent is. The baseline every assignment heuristic must beat.
#include <algorithm>
#include <vector>

#include "mapfbench/registry.hpp"
#include "mapfbench/task_scheduler.hpp"

namespace mapfbench {
namespace {

class FcfsScheduler final : public TaskScheduler {
 public:
  FcfsScheduler(Params& /*params*/, const Context& /*ctx*/) {}

  void assign(const SchedulingState& state, std::vector<TaskAssignment>& out) override {
    const size_t k = std::min(state.free_agents.size(), state.open_tasks.size());
    for (size_t i = 0; i < k; ++i) out.push_back(TaskAssignment{state.free_agents[i], int(i)});
  }
};

}  // namespace

MAPFBENCH_REGISTER(TaskScheduler, FcfsScheduler, "fcfs",
                   "free agents take the open tasks in reveal order (first come, first served)")

}  // namespace mapfbench
