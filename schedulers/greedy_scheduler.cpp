// The `greedy` task scheduler of lifelong MAPF: each free agent, in the order agents became
// free, takes the open task whose first errand is nearest (Manhattan distance; ties to the
// older task). With whole_task, the distance runs on through the task's errands, so the agent
// takes the task it can finish soonest, as the League of Robot Runners start kit's default
// scheduler does with exact distances.
#include <cstdlib>
#include <limits>
#include <vector>

#include "mapfbench/registry.hpp"
#include "mapfbench/task_scheduler.hpp"

namespace mapfbench {
namespace {

class GreedyScheduler final : public TaskScheduler {
 public:
  GreedyScheduler(Params& params, const Context& /*ctx*/)
      : whole_task_(params.get<bool>(
            "whole_task", false,
            "measure to the task's last errand through all of them, not to its first")) {}

  void assign(const SchedulingState& state, std::vector<TaskAssignment>& out) override {
    const Grid& g = *state.grid;
    const size_t m = state.open_tasks.size();
    // Per task: its first errand's coordinates and the length of its own errand chain.
    x_.resize(m);
    y_.resize(m);
    chain_.resize(m);
    taken_.assign(m, 0);
    for (size_t k = 0; k < m; ++k) {
      const auto errands = state.open_tasks[k].errands;
      x_[k] = g.x(errands[0]);
      y_[k] = g.y(errands[0]);
      int32_t chain = 0;
      if (whole_task_)
        for (size_t e = 1; e < errands.size(); ++e)
          chain += manhattan(g, errands[e - 1], errands[e]);
      chain_[k] = chain;
    }
    size_t left = m;
    for (const int a : state.free_agents) {
      if (left == 0) break;
      const int32_t here = state.positions[size_t(a)];
      const int ax = g.x(here), ay = g.y(here);
      int32_t best = std::numeric_limits<int32_t>::max();
      size_t pick = m;
      for (size_t k = 0; k < m; ++k) {
        if (taken_[k]) continue;
        const int32_t d = std::abs(x_[k] - ax) + std::abs(y_[k] - ay) + chain_[k];
        if (d < best) {
          best = d;
          pick = k;
        }
      }
      taken_[pick] = 1;
      --left;
      out.push_back(TaskAssignment{a, int(pick)});
    }
  }

 private:
  static int32_t manhattan(const Grid& g, int32_t a, int32_t b) {
    return std::abs(g.x(a) - g.x(b)) + std::abs(g.y(a) - g.y(b));
  }

  bool whole_task_;
  std::vector<int32_t> x_, y_, chain_;  // per open task, reused between steps
  std::vector<uint8_t> taken_;
};

}  // namespace

MAPFBENCH_REGISTER(TaskScheduler, GreedyScheduler, "greedy",
                   "each free agent takes the open task with the nearest first errand")

}  // namespace mapfbench
