// The rules of lifelong MAPF, as the League of Robot Runners start kit applies them: tasks are
// revealed in list order (the list starts over when it runs out) so that `reveal` tasks are
// open at all times; a free agent holds no task and waits where it became free; an agent that
// stands on the next errand of its task after a step has finished that errand (one per step),
// and after the last one the task, which frees the agent. Finished errands and tasks are
// counted here, from the configurations alone, never by a planner or scheduler.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mapfbench/lifelong_instance.hpp"
#include "mapfbench/task_scheduler.hpp"

namespace mapfbench {

class TaskPool {
 public:
  // An errand finished: agent `agent` stood on errand `errand` (0-based) of task `task` at t.
  struct Event {
    int t = 0;
    int agent = 0;
    int task = 0;
    int errand = 0;
  };

  // Time 0: every agent free at its start, the first `reveal` tasks open. The instance must
  // outlive the pool (open tasks refer to its errands). With `record_events`, events() lists
  // every finished errand.
  explicit TaskPool(const LifelongInstance& instance, bool record_events = false);

  // Every agent's goal: the next errand of its task, or where it waits when free.
  const Config& goals() const { return goals_; }
  std::span<const int> free_agents() const { return free_; }
  std::span<const OpenTask> open_tasks() const { return open_; }
  // The task an agent holds (its id), or -1.
  int task_of(int agent) const { return task_[size_t(agent)]; }

  // Applies a scheduler's choices (indices into open_tasks()). Checks them all first and
  // throws Error naming the first bad one (an agent that is not free, a task index out of
  // range, an agent or a task given twice); nothing changes then.
  void assign(std::span<const TaskAssignment> assignments);

  // The agents are at `config` at time t (after a step): finished errands and tasks are
  // counted, freed agents wait where they are, and new tasks are revealed.
  void advance(const Config& config, int t);

  int64_t errands_finished() const { return errands_finished_; }
  int64_t tasks_finished() const { return tasks_finished_; }
  int64_t tasks_revealed() const { return next_id_; }
  const std::vector<Event>& events() const { return events_; }

 private:
  void reveal(int t);

  const LifelongInstance* instance_;
  bool record_events_;
  Config goals_;
  std::vector<int> task_;    // per agent: task id, -1 when free
  std::vector<int> errand_;  // per agent: index of its next errand
  std::vector<int> free_;
  std::vector<OpenTask> open_;
  std::vector<uint8_t> taken_;  // scratch of assign(), per open task
  std::vector<uint8_t> given_;  // scratch of assign(), per agent
  int assigned_ = 0;            // agents holding a task
  int next_id_ = 0;
  int64_t errands_finished_ = 0;
  int64_t tasks_finished_ = 0;
  std::vector<Event> events_;
};

}  // namespace mapfbench
