// Status names, and the framework's one loop over an online planner's steps.
#include "mapfbench/planner.hpp"

#include <exception>
#include <optional>

#include "mapfbench/error.hpp"
#include "mapfbench/metrics.hpp"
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

void OnlinePlanner::set_goals(std::span<const int32_t> /*goals*/) {
  throw Error("this planner does not accept goal changes between steps (lifelong MAPF)");
}

PlanResult OnlinePlanner::solve(const Instance& instance, const Budget& budget, Observer& obs) {
  PlanResult result;
  reset(instance);
  // An online planner's plan is executable once step 0 -> 1 is final (TNBE), so each step is
  // timed and checked as it comes. A stepped planner run as a one-shot baseline
  // (capabilities().online false, e.g. PIBT) is an offline planner: its TNBE is when the whole
  // solution exists, and the harness validates that solution whole, as every offline one's.
  const bool online = capabilities().online;
  std::optional<TransitionChecker> checker;
  if (online) checker.emplace(*instance.grid);
  Solution& sol = result.solution;
  sol.push_back(current());
  const int limit = std::min(max_steps(), budget.max_steps());
  int t = 0;
  if (online && done()) obs.first_action();  // nothing to plan: executable at once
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
    if (online) {
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      if (t == 0) obs.first_action();
      obs.record_step(t, ms);
      if (auto v = checker->check(sol.back(), next, t)) {
        result.status = Status::failed;
        result.message = "planner produced an invalid step: " + v->message;
        sol.push_back(next);
        result.stats = stats();
        return result;
      }
    }
    sol.push_back(next);
    ++t;
  }
  if (done()) {
    result.status = Status::solved;
    if (!online) obs.improved(sum_of_costs(instance, sol));  // its first and only solution
  }
  result.stats = stats();
  return result;
}

}  // namespace mapfbench
