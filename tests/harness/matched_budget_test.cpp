// The matched-budget mechanism: an imposed deadline reaches every copy of a budget, never
// loosens it, and the observer starts it exactly once, at the first action.
#include <gtest/gtest.h>

#include "mapfbench/budget.hpp"
#include "mapfbench/observer.hpp"

namespace mapfbench {
namespace {

TEST(MatchedBudget, ImposedDeadlineReachesCopiesAndCombinations) {
  const Budget b = Budget::seconds(3600);
  const Budget copy = b;
  const Budget both = Budget::unlimited().combined(b);
  EXPECT_FALSE(copy.expired());
  EXPECT_FALSE(both.expired());
  const auto past = Clock::now() - std::chrono::milliseconds(1);
  b.impose_deadline(past);
  EXPECT_TRUE(copy.expired());
  EXPECT_TRUE(both.expired());
  EXPECT_EQ(*copy.deadline(), past);
  EXPECT_LE(copy.remaining_ms(), 0.0);
}

TEST(MatchedBudget, ImposingALaterDeadlineNeverLoosens) {
  const Budget b = Budget::unlimited();
  const auto soon = Clock::now() + std::chrono::hours(1);
  b.impose_deadline(soon);
  b.impose_deadline(soon + std::chrono::hours(5));
  EXPECT_EQ(*b.deadline(), soon);
  // A fixed deadline earlier than the imposed one still wins.
  Budget c = b;
  c.with_deadline(soon - std::chrono::minutes(1));
  EXPECT_EQ(*c.deadline(), soon - std::chrono::minutes(1));
}

TEST(MatchedBudget, ObserverStartsTheRefinementOnceAtTheFirstSolution) {
  Observer obs;
  int calls = 0;
  obs.on_first_action = [&] { ++calls; };
  obs.improved(10);
  obs.improved(9);
  obs.first_action();
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(obs.improvements().size(), 2u);
  EXPECT_EQ(obs.improvements()[1].soc, 9);
}

}  // namespace
}  // namespace mapfbench
