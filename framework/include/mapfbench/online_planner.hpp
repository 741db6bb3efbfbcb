// Online planners plan one timestep at a time (receding horizon). The framework owns the loop:
// solve() is written once here, so TNBE and per-step times are measured the same way for every
// online planner, and a simulator or fleet can drive reset()/step() itself.
#pragma once

#include <cstdint>
#include <span>

#include "mapfbench/planner.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench {

class OnlinePlanner : public Planner {
 public:
  Capabilities capabilities() const override;

  // Preprocessing for a new instance (inside the TNBE clock). After it, current() = starts.
  virtual void reset(const Instance& instance) = 0;
  // Plans and commits the next joint action; returns the new current configuration. With a
  // per-step time limit, budget.deadline() includes the end of this step: a planner that would
  // overrun it should return a cheap valid step instead (the harness counts overruns).
  virtual const Config& step(const Budget& budget) = 0;
  virtual const Config& current() const = 0;
  // Every agent at its goal.
  virtual bool done() const = 0;
  // Lifelong MAPF: the agents' goals from the next step on, one per agent (agents may share a
  // goal). Called between steps, after reset(), with every agent's goal, changed or not; only
  // planners whose capabilities() say goal_changes accept it (the default throws Error).
  virtual void set_goals(std::span<const int32_t> goals);
  // Planner-specific statistics accumulated since reset().
  virtual Json stats() const { return Json::object(); }
  // The planner's own step limit (e.g. a max_steps parameter); the budget's cap also applies.
  virtual int max_steps() const = 0;

  // reset, then step until done, the step limit, or the deadline. An online planner's steps are
  // timed and checked with the TransitionChecker as they are produced; an invalid step ends the
  // run as failed. A planner whose capabilities() say it is not online (a one-shot baseline
  // built from steps) is timed as an offline one: its first action is the complete solution,
  // reported to the observer with its SOC.
  PlanResult solve(const Instance& instance, const Budget& budget, Observer& obs) final;
};

}  // namespace mapfbench
