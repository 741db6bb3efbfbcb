// Budgets: deadlines, caps, shared cancellation flags.
#include "mapfbench/budget.hpp"

#include <algorithm>
#include <cmath>

#include "mapfbench/error.hpp"

namespace mapfbench {

namespace {

// `start` + `ms`, saturating, so no limit is undefined behaviour: one beyond what the clock's
// ticks can hold (1e300 ms, +inf) is no deadline at all, a negative one is `start` itself. NaN
// is an Error: a limit that is not a number is a bug upstream, not a budget.
std::optional<Clock::time_point> after(Clock::time_point start, double ms) {
  if (std::isnan(ms)) throw Error("budget: a time limit of NaN ms");
  if (ms <= 0) return start;
  // Half the clock's remaining range (about a century): far beyond any run, and far enough
  // inside the tick type that the conversion below cannot round over its edge.
  // In doubles: `max() - start` in ticks overflows for a start before the clock's epoch (the
  // steady clock counts from boot, so an hour ago is before it on a machine up for less).
  using Ms = std::chrono::duration<double, std::milli>;
  const double room_ms = (Ms(Clock::time_point::max().time_since_epoch()).count() -
                          Ms(start.time_since_epoch()).count()) /
                         2;
  if (!(ms < room_ms)) return std::nullopt;
  return start +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(ms));
}

}  // namespace

Budget::Budget() : shared_{std::make_shared<Shared>()} {}

Budget Budget::seconds(double s) { return milliseconds(s * 1000.0); }

Budget Budget::milliseconds(double ms) {
  Budget b;
  if (const auto d = after(Clock::now(), ms)) b.with_deadline(*d);
  return b;
}

Budget& Budget::with_deadline(Clock::time_point deadline) {
  deadline_ = deadline_ ? std::min(*deadline_, deadline) : deadline;
  return *this;
}

Budget& Budget::with_max_nodes(int64_t nodes) {
  max_nodes_ = std::min(max_nodes_, nodes);
  return *this;
}

Budget& Budget::with_max_steps(int steps) {
  max_steps_ = std::min(max_steps_, steps);
  return *this;
}

Budget& Budget::with_step_time_limit(double ms) {
  if (std::isnan(ms)) throw Error("budget: a step time limit of NaN ms");
  step_time_limit_ms_ = std::min(step_time_limit_ms_, ms);
  return *this;
}

void Budget::begin_step(Clock::time_point start) {
  if (!has_step_time_limit()) return;
  step_deadline_ = after(start, step_time_limit_ms_);
}

Budget Budget::combined(const Budget& other) const {
  Budget b = *this;
  if (other.deadline_) b.with_deadline(*other.deadline_);
  if (other.step_deadline_)
    b.step_deadline_ = b.step_deadline_ ? std::min(*b.step_deadline_, *other.step_deadline_)
                                        : other.step_deadline_;
  b.step_time_limit_ms_ = std::min(step_time_limit_ms_, other.step_time_limit_ms_);
  b.max_nodes_ = std::min(max_nodes_, other.max_nodes_);
  b.max_steps_ = std::min(max_steps_, other.max_steps_);
  b.shared_.insert(b.shared_.end(), other.shared_.begin(), other.shared_.end());
  return b;
}

bool Budget::cancelled() const {
  for (const auto& f : shared_)
    if (f->cancelled.load(std::memory_order_relaxed)) return true;
  return false;
}

std::optional<Clock::time_point> Budget::deadline() const {
  std::optional<Clock::time_point> d = deadline_;
  if (step_deadline_) d = d ? std::min(*d, *step_deadline_) : step_deadline_;
  for (const auto& f : shared_) {
    const Clock::rep r = f->imposed.load(std::memory_order_relaxed);
    if (r == std::numeric_limits<Clock::rep>::max()) continue;
    const Clock::time_point tp{Clock::duration(r)};
    d = d ? std::min(*d, tp) : tp;
  }
  return d;
}

bool Budget::expired() const {
  if (const auto d = deadline(); d && Clock::now() >= *d) return true;
  return cancelled();
}

void Budget::cancel() const { shared_.front()->cancelled.store(true, std::memory_order_relaxed); }

void Budget::impose_deadline(Clock::time_point deadline) const {
  auto& imposed = shared_.front()->imposed;
  Clock::rep cur = imposed.load(std::memory_order_relaxed);
  const Clock::rep want = deadline.time_since_epoch().count();
  while (want < cur && !imposed.compare_exchange_weak(cur, want, std::memory_order_relaxed)) {
  }
}

double Budget::remaining_ms() const {
  const auto d = deadline();
  if (!d) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double, std::milli>(*d - Clock::now()).count();
}

}  // namespace mapfbench
