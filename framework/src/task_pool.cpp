// Task reveal, assignment checks and errand progress of lifelong MAPF.
#include "mapfbench/task_pool.hpp"

#include <fmt/format.h>

#include <string>

#include "mapfbench/error.hpp"

namespace mapfbench {

TaskPool::TaskPool(const LifelongInstance& instance, bool record_events)
    : instance_(&instance),
      record_events_(record_events),
      goals_(instance.starts),
      task_(size_t(instance.num_agents()), -1),
      errand_(size_t(instance.num_agents()), 0),
      given_(size_t(instance.num_agents()), 0) {
  free_.resize(size_t(instance.num_agents()));
  for (int a = 0; a < instance.num_agents(); ++a) free_[size_t(a)] = a;
  open_.reserve(size_t(instance.reveal));
  reveal(0);
}

void TaskPool::reveal(int t) {
  const int m = instance_->num_tasks();
  while (assigned_ + int(open_.size()) < instance_->reveal) {
    open_.push_back(OpenTask{next_id_, t, instance_->task(next_id_ % m)});
    ++next_id_;
  }
}

void TaskPool::assign(std::span<const TaskAssignment> assignments) {
  if (assignments.empty()) return;
  const int n = int(task_.size());
  taken_.assign(open_.size(), 0);
  std::string error;
  size_t checked = 0;
  for (const TaskAssignment& a : assignments) {
    if (a.agent < 0 || a.agent >= n)
      error =
          fmt::format("scheduler: assigns agent {}, but there are agents 0..{}", a.agent, n - 1);
    else if (a.task < 0 || a.task >= int(open_.size()))
      error = fmt::format("scheduler: assigns open task #{} to agent {}, but {} tasks are open",
                          a.task, a.agent, open_.size());
    else if (task_[size_t(a.agent)] >= 0)
      error = fmt::format("scheduler: assigns task {} to agent {}, which holds task {}",
                          open_[size_t(a.task)].id, a.agent, task_[size_t(a.agent)]);
    else if (given_[size_t(a.agent)])
      error = fmt::format("scheduler: assigns agent {} two tasks at once", a.agent);
    else if (taken_[size_t(a.task)])
      error =
          fmt::format("scheduler: assigns task {} to two agents at once", open_[size_t(a.task)].id);
    if (!error.empty()) break;
    given_[size_t(a.agent)] = 1;
    taken_[size_t(a.task)] = 1;
    ++checked;
  }
  if (!error.empty()) {
    for (size_t i = 0; i < checked; ++i) given_[size_t(assignments[i].agent)] = 0;
    throw Error(error);
  }
  for (const TaskAssignment& a : assignments) {
    given_[size_t(a.agent)] = 0;
    const OpenTask& task = open_[size_t(a.task)];
    task_[size_t(a.agent)] = task.id;
    errand_[size_t(a.agent)] = 0;
    goals_[size_t(a.agent)] = task.errands[0];
    ++assigned_;
  }
  // Keep the order of what stays: free agents by when they became free, tasks by age.
  size_t k = 0;
  for (const int a : free_)
    if (task_[size_t(a)] < 0) free_[k++] = a;
  free_.resize(k);
  k = 0;
  for (size_t i = 0; i < open_.size(); ++i)
    if (!taken_[i]) open_[k++] = open_[i];
  open_.resize(k);
}

void TaskPool::advance(const Config& config, int t) {
  const int n = int(task_.size());
  const int m = instance_->num_tasks();
  for (int a = 0; a < n; ++a) {
    const int id = task_[size_t(a)];
    if (id < 0 || config[size_t(a)] != goals_[size_t(a)]) continue;
    const auto errands = instance_->task(id % m);
    const int done = errand_[size_t(a)]++;
    ++errands_finished_;
    if (record_events_) events_.push_back(Event{t, a, id, done});
    if (errand_[size_t(a)] < int(errands.size())) {
      goals_[size_t(a)] = errands[size_t(errand_[size_t(a)])];
      continue;
    }
    ++tasks_finished_;
    task_[size_t(a)] = -1;
    --assigned_;
    free_.push_back(a);  // its goal stays the cell it stands on
  }
  reveal(t);
}

}  // namespace mapfbench
