// What a planner may spend: a wall-clock deadline, optional node and step caps, a per-step time
// limit for online planners, and external cancellation. Budgets combine (the tighter of each
// limit, any cancel flag stops both).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace mapfbench {

using Clock = std::chrono::steady_clock;

class Budget {
 public:
  Budget();
  static Budget unlimited() { return Budget(); }
  // A deadline `s` (or `ms`) from now. Saturating: a limit beyond the clock's range (even +inf)
  // is no deadline, a negative one has already expired; NaN throws Error.
  static Budget seconds(double s);
  static Budget milliseconds(double ms);

  Budget& with_deadline(Clock::time_point deadline);
  Budget& with_max_nodes(int64_t nodes);
  Budget& with_max_steps(int steps);
  // Online planners: the wall time one step may take. The framework's online loop hands step()
  // a copy whose deadline() also includes the end of the current step (begin_step), so a
  // planner checks one deadline; steps that take longer are counted by the harness as overruns.
  // NaN throws Error; a limit beyond the clock's range gives steps no deadline.
  Budget& with_step_time_limit(double ms);
  // The tighter of both budgets; cancelling either cancels the result.
  Budget combined(const Budget& other) const;

  bool expired() const;  // deadline passed or cancelled (the caps are checked by the planner)
  bool cancelled() const;
  void cancel() const;  // thread-safe; the flag is shared with copies and combinations
  // Tightens the deadline of this budget and every copy and combination of it, while the
  // planner runs (thread-safe). The harness uses it for matched budgets: an anytime planner may
  // refine until the matched time, but its first solution is bounded only by the hard limit.
  void impose_deadline(Clock::time_point deadline) const;

  // Starts a step at `start`: deadline() becomes at most start + step_time_limit_ms(). Only the
  // online loop calls it, on its own copy of the run's budget.
  void begin_step(Clock::time_point start);

  // The earliest of the fixed deadline, any imposed one and the current step's end.
  std::optional<Clock::time_point> deadline() const;
  double remaining_ms() const;                                       // +inf without a deadline
  int64_t max_nodes() const { return max_nodes_; }                   // INT64_MAX when uncapped
  int max_steps() const { return max_steps_; }                       // INT_MAX when uncapped
  double step_time_limit_ms() const { return step_time_limit_ms_; }  // +inf when none
  bool has_step_time_limit() const { return step_time_limit_ms_ < kNoStepLimit; }
  bool node_cap_reached(int64_t nodes) const { return nodes >= max_nodes_; }

 private:
  static constexpr double kNoStepLimit = std::numeric_limits<double>::infinity();
  std::optional<Clock::time_point> deadline_;
  std::optional<Clock::time_point> step_deadline_;
  double step_time_limit_ms_ = kNoStepLimit;
  int64_t max_nodes_ = std::numeric_limits<int64_t>::max();
  int max_steps_ = std::numeric_limits<int>::max();
  // Shared between copies: cancellation and an imposed deadline (steady-clock ticks; max = none).
  struct Shared {
    std::atomic<bool> cancelled{false};
    std::atomic<Clock::rep> imposed{std::numeric_limits<Clock::rep>::max()};
  };
  std::vector<std::shared_ptr<Shared>> shared_;
};

}  // namespace mapfbench
