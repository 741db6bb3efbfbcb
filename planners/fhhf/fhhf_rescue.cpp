// FhhfPlanner's rescue (not in the paper). FHHF, like PIBT, is incomplete: in one-wide mazes
// packed with agents (maze-128-128-1 at 819 agents) the receding horizon and the one-step PIBT
// fallback push the same agents back and forth until `max_steps`, where LaCAM, whose search
// over configurations backtracks, eventually finds a plan. So once the livelock guard has fired
// `rescue_after` times in a run, FHHF runs one LaCAM search (baselines/lacam, the `lacam`
// planner's defaults) from where the agents stand, with what is left of the run's time, and
// executes its plan step by step to the goals. The step that searches is long (the harness
// counts it as any step: step_ms_max, and an overrun under a step limit, where the rescue does
// not run at all); the first action and every run that never livelocks are unchanged.
//
// Determinism: LaCAM stops at its first solution, which is a function of the seed and the
// configuration it starts from; only whether it finds it before the run's deadline depends on
// the machine, as for the `lacam` baseline.
#include <chrono>
#include <utility>

#include "baselines/lacam/lacam_options.hpp"
#include "baselines/lacam/lacam_search.hpp"
#include "mapfbench/observer.hpp"
#include "planners/fhhf/fhhf_planner.hpp"

namespace mapfbench::fhhf {

bool FhhfPlanner::rescue(const Budget& budget) {
  rescue_due_ = false;
  rescue_tried_ = true;
  ++totals_.rescue_searches;
  Instance from;
  from.grid = grid_;
  from.starts = current_;
  from.goals = goals_;
  baselines::LacamSearch search(from, baselines::LacamOptions{}, seed_);
  Observer inner;  // the search's own events (its first solution) are not the run's
  PlanResult found = search.run(budget, inner);
  if (found.status != Status::solved || found.solution.size() < 2 ||
      found.solution.front() != current_ || found.solution.back() != goals_)
    return false;
  rescue_plan_ = std::move(found.solution);
  rescue_next_ = 1;
  hold_ = 0;
  return true;
}

// One configuration of the rescue's plan, checked as every executed step is (a faulty plan can
// only cost a fallback step and the rest of the plan, never an invalid step).
const Config& FhhfPlanner::rescue_step(Clock::time_point t0, std::array<double, kNumStages>& ms) {
  const auto now = Clock::now();
  ms[kResolve] = std::chrono::duration<double, std::milli>(now - t0).count();  // the search
  next_ = rescue_plan_[rescue_next_++];
  if (checker_->check(current_, next_, t_).has_value()) {
    rescue_plan_.clear();
    rescue_next_ = 0;
    ++totals_.fallbacks;
    fallback_step();
  } else {
    ++totals_.rescue_steps;
  }
  current_.swap(next_);
  ++t_;
  ms[kMerge] = std::chrono::duration<double, std::milli>(Clock::now() - now).count();
  record_stage_times(ms);
  return current_;
}

}  // namespace mapfbench::fhhf
