// Budgets: deadlines and caps combine to the tighter limit; cancellation is shared with copies
// and combinations. No timing thresholds: deadlines are either long past or far away.
#include "mapfbench/budget.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

#include "mapfbench/error.hpp"

namespace mapfbench {
namespace {

TEST(Budget, UnlimitedNeverExpires) {
  const Budget b = Budget::unlimited();
  EXPECT_FALSE(b.expired());
  EXPECT_FALSE(b.deadline().has_value());
  EXPECT_EQ(b.remaining_ms(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(b.max_nodes(), std::numeric_limits<int64_t>::max());
  EXPECT_EQ(b.max_steps(), std::numeric_limits<int>::max());
}

TEST(Budget, PastDeadlineExpiresFutureDoesNot) {
  EXPECT_TRUE(Budget::milliseconds(-1).expired());
  const Budget far = Budget::seconds(3600);
  EXPECT_FALSE(far.expired());
  EXPECT_GT(far.remaining_ms(), 1000.0);
}

TEST(Budget, CapsTakeTheTighterValue) {
  Budget b;
  b.with_max_nodes(100).with_max_nodes(1000).with_max_steps(7).with_max_steps(9);
  EXPECT_EQ(b.max_nodes(), 100);
  EXPECT_EQ(b.max_steps(), 7);
  EXPECT_FALSE(b.node_cap_reached(99));
  EXPECT_TRUE(b.node_cap_reached(100));
}

TEST(Budget, CombineTakesTheTighterOfEachLimit) {
  const auto now = Clock::now();
  Budget a;
  a.with_deadline(now + std::chrono::hours(2)).with_max_nodes(50);
  Budget b;
  b.with_deadline(now + std::chrono::hours(1)).with_max_steps(10);
  const Budget c = a.combined(b);
  EXPECT_EQ(*c.deadline(), now + std::chrono::hours(1));
  EXPECT_EQ(c.max_nodes(), 50);
  EXPECT_EQ(c.max_steps(), 10);
  EXPECT_EQ(*b.combined(a).deadline(), now + std::chrono::hours(1));
  EXPECT_TRUE(a.combined(Budget::milliseconds(-1)).expired());
}

TEST(Budget, AStepLimitBoundsTheDeadlineOnlyOnceAStepBegins) {
  Budget b = Budget::seconds(3600);
  EXPECT_FALSE(b.has_step_time_limit());
  EXPECT_EQ(b.step_time_limit_ms(), std::numeric_limits<double>::infinity());
  b.begin_step(Clock::now());  // no limit: nothing changes
  EXPECT_GT(b.remaining_ms(), 1000.0);

  b.with_step_time_limit(50).with_step_time_limit(200);
  EXPECT_TRUE(b.has_step_time_limit());
  EXPECT_EQ(b.step_time_limit_ms(), 50);
  EXPECT_GT(b.remaining_ms(), 1000.0);  // no step has begun
  const auto start = Clock::now() - std::chrono::hours(1);
  b.begin_step(start);  // a step that began an hour ago is long over
  EXPECT_TRUE(b.expired());
  EXPECT_EQ(*b.deadline(), start + std::chrono::milliseconds(50));
  b.begin_step(Clock::now() + std::chrono::hours(1));  // the next step: the run's deadline again
  EXPECT_FALSE(b.expired());

  Budget other;
  other.with_step_time_limit(20);
  EXPECT_EQ(b.combined(other).step_time_limit_ms(), 20);
  EXPECT_EQ(other.combined(b).step_time_limit_ms(), 20);
}

TEST(Budget, LimitsBeyondTheClockSaturateAndNanIsRefused) {
  // Converting 1e300 ms to the clock's integer ticks would overflow (undefined behaviour, which
  // made such runs time out at once): beyond the clock's range is no deadline at all.
  for (const double ms : {1e300, std::numeric_limits<double>::infinity(), 1e18}) {
    const Budget b = Budget::milliseconds(ms);
    EXPECT_FALSE(b.expired()) << ms;
    EXPECT_FALSE(b.deadline().has_value()) << ms;
  }
  EXPECT_FALSE(Budget::seconds(1e300).expired());
  // Far, but inside the range: a real deadline.
  const Budget year = Budget::seconds(3.2e7);
  ASSERT_TRUE(year.deadline().has_value());
  EXPECT_GT(year.remaining_ms(), 3e10);
  for (const double ms : {-1e300, -std::numeric_limits<double>::infinity()})
    EXPECT_TRUE(Budget::milliseconds(ms).expired()) << ms;
  EXPECT_THROW(Budget::milliseconds(std::nan("")), Error);
  EXPECT_THROW(Budget::seconds(std::nan("")), Error);

  Budget step = Budget::seconds(3600);
  EXPECT_THROW(step.with_step_time_limit(std::nan("")), Error);
  step.with_step_time_limit(1e300);
  step.begin_step(Clock::now());
  EXPECT_FALSE(step.expired());
  EXPECT_GT(step.remaining_ms(), 1000.0);  // the run's deadline, not a wrapped step's
}

TEST(Budget, CancelIsSharedWithCopiesAndCombinations) {
  const Budget a = Budget::seconds(3600);
  const Budget b = Budget::unlimited();
  const Budget copy = a;
  const Budget both = a.combined(b);
  EXPECT_FALSE(both.expired());
  b.cancel();  // cancelling either input cancels the combination...
  EXPECT_TRUE(both.cancelled());
  EXPECT_TRUE(both.expired());
  EXPECT_FALSE(a.cancelled());  // ...but not the other input
  EXPECT_FALSE(copy.cancelled());
  a.cancel();
  EXPECT_TRUE(copy.cancelled());
}

TEST(Budget, CancelFromAnotherThread) {
  const Budget b = Budget::unlimited();
  std::thread t([&] { b.cancel(); });
  t.join();
  EXPECT_TRUE(b.expired());
}

}  // namespace
}  // namespace mapfbench
