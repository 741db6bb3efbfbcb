// A lifelong MAPF instance: a grid, one start cell per agent, and a task list. A task is one or
// more errands (cells visited in order); tasks are revealed in list order, `reveal` of them
// open at any time, and the list starts over when it runs out (the League of Robot Runners
// rules). Goals are not part of the instance: a task scheduler hands tasks to agents as they
// become free, and an agent's goal is the next errand of its task.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mapfbench/grid.hpp"
#include "mapfbench/instance.hpp"

namespace mapfbench {

struct LifelongInstance {
  std::shared_ptr<const Grid> grid;
  Config starts;
  // Every task's errands, task after task: task k is errands[task_begin[k] .. task_begin[k+1]).
  std::vector<int32_t> errands;
  std::vector<int32_t> task_begin{0};
  int reveal = 1;  // tasks open at once (revealed and not finished)
  int steps = 0;   // the steps to simulate when the source names them (0: the caller decides)
  std::string map_path;
  std::string source;  // the problem file, or a description of the generator
  // What the source specifies that the model does not simulate (rotations, delays, ...), one
  // line each: recorded with every run so that nothing is ignored silently.
  std::vector<std::string> notes;

  int num_agents() const { return int(starts.size()); }
  int num_tasks() const { return int(task_begin.size()) - 1; }
  std::span<const int32_t> task(int k) const {
    return {errands.data() + task_begin[size_t(k)],
            size_t(task_begin[size_t(k) + 1] - task_begin[size_t(k)])};
  }
  void add_task(std::span<const int32_t> task_errands);

  // Checks what the simulation relies on: at least one agent and one task, every task with an
  // errand, reveal >= 1, starts passable and distinct, errands passable, and every start and
  // errand in one connected component (else a task could never be finished). Errors name
  // `source`; readers check the same while reading, naming the line.
  void validate() const;
};

}  // namespace mapfbench
