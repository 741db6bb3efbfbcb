// The sweep ETA's cost model: exact means per (map, label, N), power laws in N where a run's
// own group has not run yet, time limits as caps; and an ETA that, on a sweep ordered by N,
// foresees the large instances instead of extrapolating the first, small ones by run count.
#include "mapfbench/harness/sweep_progress.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mapfbench {
namespace {

RunCostKey key(const std::string& map, const std::string& label, int n, double limit = 0) {
  return RunCostKey{map, label, n, limit};
}

TEST(RunCostModel, NothingToPredictFromBeforeTheFirstRun) {
  RunCostModel m;
  EXPECT_FALSE(m.predict(key("a", "fhhf", 10)));
}

TEST(RunCostModel, MeanOfTheSameMapLabelAndN) {
  RunCostModel m;
  m.add(key("a", "fhhf", 10), 1.0);
  m.add(key("a", "fhhf", 10), 3.0);
  m.add(key("a", "pibt", 10), 100.0);
  EXPECT_DOUBLE_EQ(*m.predict(key("a", "fhhf", 10)), 2.0);
}

TEST(RunCostModel, PowerLawInNFittedOnTheSameMapAndLabel) {
  RunCostModel m;
  m.add(key("a", "fhhf", 10), 1.0);
  m.add(key("a", "fhhf", 20), 4.0);     // t ~ N^2
  m.add(key("b", "fhhf", 40), 1000.0);  // another map: not used while map a has data
  EXPECT_NEAR(*m.predict(key("a", "fhhf", 40)), 16.0, 1e-9);
  EXPECT_NEAR(*m.predict(key("a", "fhhf", 5)), 0.25, 1e-9);
}

TEST(RunCostModel, OnePointExtrapolatesWithThePriorExponent) {
  RunCostModel m;
  m.add(key("a", "fhhf", 10), 2.0);
  EXPECT_NEAR(*m.predict(key("a", "fhhf", 40)), 2.0 * std::pow(4.0, 1.5), 1e-9);
}

TEST(RunCostModel, FallsBackToTheLabelThenTheMapThenEverything) {
  RunCostModel m;
  m.add(key("a", "fhhf", 10), 1.0);
  m.add(key("a", "fhhf", 20), 4.0);
  m.add(key("b", "pibt", 10), 0.5);
  // fhhf on map b: fhhf's own law from map a.
  EXPECT_NEAR(*m.predict(key("b", "fhhf", 40)), 16.0, 1e-9);
  // lacam on map a: what ran on map a (fhhf), as a law in N.
  EXPECT_NEAR(*m.predict(key("a", "lacam", 40)), 16.0, 1e-9);
  // lacam on map c: every run.
  EXPECT_TRUE(m.predict(key("c", "lacam", 10)).has_value());
}

TEST(RunCostModel, ExponentIsClampedAndTimeLimitCaps) {
  RunCostModel m;
  m.add(key("a", "x", 10), 0.001);
  m.add(key("a", "x", 11), 100.0);  // a wild jump: exponent clamped to 3
  EXPECT_NEAR(*m.predict(key("a", "x", 22)),
              std::exp(0.5 * (std::log(0.001) + std::log(100.0)) +
                       3.0 * (std::log(22.0) - 0.5 * (std::log(10.0) + std::log(11.0)))),
              1e-6);
  EXPECT_DOUBLE_EQ(*m.predict(key("a", "x", 1000, 60.0)), 63.0);  // 60 s limit + 5 % grace
}

TEST(SweepProgress, EtaOfAnNOrderedSweepCountsTheLargeInstancesAhead) {
  // Runs cost N^2 / 100 s: N = 10, 20, 40, 80, five seeds each, in that order.
  std::vector<RunCostKey> todo;
  for (int n : {10, 20, 40, 80})
    for (int s = 0; s < 5; ++s) todo.push_back(key("m", "fhhf", n));
  SweepProgress p(todo, 0, false);
  auto cost = [](int n) { return double(n) * n / 100.0; };
  double left = 0;
  for (const auto& k : todo) left += cost(k.agents);
  EXPECT_FALSE(p.eta_seconds());
  // After N = 10 and N = 20: the truth is 5 * (16 + 64) = 400 s.
  for (size_t i = 0; i < 10; ++i) {
    p.done(i, false, cost(todo[i].agents));
    left -= cost(todo[i].agents);
  }
  ASSERT_DOUBLE_EQ(left, 400.0);
  EXPECT_NEAR(*p.eta_seconds(), 400.0, 1e-6);
  // What a run count predicts: the mean so far (2.5 s) times the 10 runs left, 16 times short.
  const double by_count = (5 * cost(10) + 5 * cost(20)) / 10.0 * 10.0;
  EXPECT_LT(by_count, 0.1 * left);
}

TEST(SweepProgress, JobsShareTheWork) {
  std::vector<RunCostKey> todo(4, key("m", "pibt", 10));
  SweepProgress p(todo, 0, false, 2);
  p.done(0, false, 2.0);
  EXPECT_DOUBLE_EQ(*p.eta_seconds(), 3 * 2.0 / 2);
}

}  // namespace
}  // namespace mapfbench
