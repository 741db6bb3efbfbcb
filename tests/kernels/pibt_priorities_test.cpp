// PIBT's priority rule, written once for pibt, lacam, fhhf and its resolvers: the hashed start
// values, +1 per step away from the goal, back to the fraction on it, and the order by priority
// (stable, so ties keep the order given).
#include "mapfbench/kernels/pibt_priorities.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace mapfbench {
namespace {

template <class Real>
kernels::BasicPibtPriorities<Real> priorities_of(const std::vector<Real>& values) {
  kernels::BasicPibtPriorities<Real> p;
  p.resize(int(values.size()));
  for (size_t i = 0; i < values.size(); ++i) p.set(int(i), values[i]);
  return p;
}

TEST(PibtPriorities, GrowAwayFromTheGoalAndDropToTheFractionOnIt) {
  EXPECT_EQ(kernels::next_pibt_priority(0.25, false), 1.25);
  EXPECT_EQ(kernels::next_pibt_priority(3.25, false), 4.25);
  EXPECT_EQ(kernels::next_pibt_priority(3.25, true), 0.25);
  EXPECT_EQ(kernels::next_pibt_priority(0.25, true), 0.25);
  EXPECT_EQ(kernels::next_pibt_priority(0.5f, false), 1.5f);
  EXPECT_EQ(kernels::next_pibt_priority(2.5f, true), 0.5f);
}

TEST(PibtPriorities, StartFromTheHashedFractionOfSeedAndAgent) {
  kernels::PibtPriorities p;
  p.reset(5, 42);
  ASSERT_EQ(p.size(), 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(p[i], hash_to_unit(counter_hash(42, uint64_t(i), 0, RngPurpose::priority)));
    EXPECT_GE(p[i], 0.0);
    EXPECT_LT(p[i], 1.0);
  }
}

TEST(PibtPriorities, OneStepForAllAgents) {
  auto p = priorities_of<double>({2.5, 0.75, 4.125});
  const std::vector<int32_t> cells = {7, 8, 9}, goals = {7, 0, 0};
  p.advance(cells, goals);
  EXPECT_EQ(p[0], 0.5);  // on its goal
  EXPECT_EQ(p[1], 1.75);
  EXPECT_EQ(p[2], 5.125);
}

TEST(PibtPriorities, TheAgentThatWaitedLongestComesFirst) {
  auto p = priorities_of<double>({0.9, 0.1, 0.5});
  // Agent 0 is home, 1 and 2 are not: after two steps 1 and 2 lead, 2 by its larger fraction.
  const std::vector<int32_t> cells = {0, 1, 2}, goals = {0, 5, 6};
  p.advance(cells, goals);
  p.advance(cells, goals);
  std::vector<int> order = {0, 1, 2};
  p.sort(order);
  EXPECT_EQ(order, (std::vector<int>{2, 1, 0}));
}

TEST(PibtPriorities, EqualPrioritiesKeepTheOrderGiven) {
  const auto p = priorities_of<float>({1.5f, 2.5f, 1.5f, 2.5f});
  std::vector<int> order(4);
  std::iota(order.begin(), order.end(), 0);
  p.sort(order);  // from 0, 1, 2, 3 ties go to the lower id, as LaCAM orders them
  EXPECT_EQ(order, (std::vector<int>{1, 3, 0, 2}));
  order = {2, 0, 3, 1};
  p.sort(order);  // from a previous order, ties keep it, as PIBT re-sorts step by step
  EXPECT_EQ(order, (std::vector<int>{3, 1, 2, 0}));
}

}  // namespace
}  // namespace mapfbench
