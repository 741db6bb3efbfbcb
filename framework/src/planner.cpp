// Status names, and the framework's one loop over an online planner's steps.
#include "mapfbench/planner.hpp"

#include <exception>

#include "mapfbench/online_planner.hpp"

namespace mapfbench {

const char* to_string(Status status) {
  switch (status) {
    case Status::solved:
      return "solved";
    case Status::timeout:
      return "timeout";
    case Status::infeasible:
      return "infeasible";
    case Status::failed:
      return "failed";
  }
  return "unknown";
}

Capabilities OnlinePlanner::capabilities() const {
  Capabilities c;
  c.online = true;
  return c;
}

PlanResult OnlinePlanner::solve(const Instance& instance, const Budget& budget, Observer& obs) {
  PlanResult result;
  reset(instance);
  Solution& sol = result.solution;
  sol.push_back(current());
  TransitionChecker checker(*instance.grid);
  const int limit = std::min(max_steps(), budget.max_steps());
  int t = 0;
  if (done()) obs.first_action();  // nothing to plan: the (empty) plan is executable at once
  // The run's budget decides timeouts; step() sees a copy that also ends with the step.
  Budget step_budget = budget;
  while (!done()) {
    if (t >= limit) {
      result.status = Status::failed;
      result.message = "step limit " + std::to_string(limit) + " reached before all agents arrived";
      break;
    }
    if (budget.expired()) {
      result.status = Status::timeout;
      result.message = "time limit reached after " + std::to_string(t) + " steps";
      break;
    }
    const auto t0 = Clock::now();
    step_budget.begin_step(t0);
    const Config& next = step(step_budget);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (t == 0) obs.first_action();
    obs.record_step(t, ms);
    if (auto v = checker.check(sol.back(), next, t)) {
      result.status = Status::failed;
      result.message = "planner produced an invalid step: " + v->message;
      sol.push_back(next);
      result.stats = stats();
      return result;
    }
    sol.push_back(next);
    ++t;
  }
  if (done()) result.status = Status::solved;
  result.stats = stats();
  return result;
}

}  // namespace mapfbench
