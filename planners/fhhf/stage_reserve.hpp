// When a stage that can stop early (the refiner, the lacam and prioritized resolvers) must stop:
// a share of the step's time limit before its deadline, so that what still runs after the stage
// (the merge, or the one-step fallback when a resolver gave up) ends inside the step.
#pragma once

#include "mapfbench/budget.hpp"

namespace mapfbench::fhhf {

// Share of the per-step time limit kept for what runs after a stage that stopped early.
inline constexpr double kStageReserve = 0.1;

// The reserve in ms: kStageReserve of the step time limit; none without one (then only the run's
// deadline, where nothing is left to protect, stops a stage).
inline double stage_reserve_ms(const Budget& budget) {
  return budget.has_step_time_limit() ? kStageReserve * budget.step_time_limit_ms() : 0.0;
}

// True when less than the reserve plus `next_ms` (what the stage's next unit of work is
// expected to cost) is left before the deadline, or the run was cancelled. Always false
// without a deadline.
inline bool stage_should_stop(const Budget& budget, double next_ms = 0.0) {
  if (budget.cancelled()) return true;
  return budget.remaining_ms() <= stage_reserve_ms(budget) + next_ms;
}

}  // namespace mapfbench::fhhf
