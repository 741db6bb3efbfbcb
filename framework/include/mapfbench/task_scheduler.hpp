// The task scheduler of lifelong MAPF, a component role ("scheduler") like the planner: each
// step it may hand open tasks to free agents. What it sees is what a fleet's dispatcher would
// see: the map, where every agent is, which agents are free (in the order they became free) and
// which revealed tasks nobody holds (oldest first). It decides nothing else: the task pool
// (TaskPool) applies its choices and checks them, and the online planner moves the agents.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mapfbench/grid.hpp"

namespace mapfbench {

struct OpenTask {
  int id = 0;           // reveal order: 0, 1, 2, ...
  int revealed_at = 0;  // the timestep it was revealed
  std::span<const int32_t> errands;
};

struct SchedulingState {
  const Grid* grid = nullptr;
  int t = 0;
  std::span<const int32_t> positions;    // every agent's cell at t
  std::span<const int> free_agents;      // agents without a task, in the order they became free
  std::span<const OpenTask> open_tasks;  // revealed tasks no agent holds, oldest first
};

struct TaskAssignment {
  int agent = 0;
  int task = 0;  // an index into SchedulingState::open_tasks
};

class TaskScheduler {
 public:
  static constexpr const char* kRole = "scheduler";
  virtual ~TaskScheduler() = default;
  // Called once per run, before the first assign().
  virtual void reset(const Grid& /*grid*/, int /*agents*/) {}
  // Appends assignments to `out` (empty on entry): free agents and open tasks, each at most
  // once. A free agent left out waits where it is and is offered again at the next step.
  virtual void assign(const SchedulingState& state, std::vector<TaskAssignment>& out) = 0;
};

}  // namespace mapfbench
