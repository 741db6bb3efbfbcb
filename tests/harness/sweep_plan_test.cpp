// Sweep expansion: counts, the horizon rule, matched budgets as units, labels, shards.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "mapfbench/error.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

const char* kProduct =
    "agents: [2, 4, 6]\n"
    "seeds: [0, 1]\n"
    "horizons: [5, 10]\n"
    "planners:\n"
    "  - planner: pibt\n"
    "  - planner: test_horizon\n"
    "    label: th-{mode}\n"
    "    params: {mode: [a, b]}\n"
    "  - planner: pibt\n"
    "    label: pibt-matched\n"
    "    params: {max_steps: 500}\n"
    "    budget: {match: 'th-{mode}'}\n";

TEST(SweepPlan, ExpansionCount) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kProduct);
  const SweepPlan plan = expand_sweep(cfg, fresh_dir("sweep-count"));
  // Instances: 1 map x 3 agent counts x 2 scenarios x 2 seeds = 12. Per instance: pibt once
  // (no horizon parameter), test_horizon 2 modes x 2 horizons = 4, and pibt-matched once per
  // test_horizon run = 4. 12 x 9 = 108 runs in 12 x 5 = 60 units.
  EXPECT_EQ(plan.runs.size(), 108u);
  EXPECT_EQ(plan.units.size(), 60u);
  std::set<std::string> ids;
  for (const auto& r : plan.runs) ids.insert(r.run_id);
  EXPECT_EQ(ids.size(), plan.runs.size());
}

TEST(SweepPlan, HorizonRuleAndLabels) {
  const SweepPlan plan = expand_sweep(parse_cfg(tiny_header() + kProduct), fresh_dir("sweep-h"));
  std::set<std::string> labels;
  for (const auto& r : plan.runs) {
    labels.insert(r.spec.label + "@" + (r.horizon ? std::to_string(*r.horizon) : "-"));
    if (r.spec.planner == "test_horizon") {
      ASSERT_TRUE(r.horizon.has_value());
      EXPECT_TRUE(*r.horizon == 5 || *r.horizon == 10);
    } else {
      EXPECT_FALSE(r.horizon.has_value()) << "pibt has no horizon parameter: run once";
    }
  }
  EXPECT_EQ(labels, (std::set<std::string>{"pibt@-", "th-a@5", "th-a@10", "th-b@5", "th-b@10",
                                           "pibt-matched@-"}));
}

TEST(SweepPlan, MatchedRunsFollowTheRunTheyMatch) {
  const SweepPlan plan = expand_sweep(parse_cfg(tiny_header() + kProduct), fresh_dir("sweep-m"));
  size_t matched = 0;
  for (const auto& unit : plan.units) {
    const SweepRun& root = plan.runs[unit[0]];
    EXPECT_FALSE(root.matched.has_value());
    for (size_t k = 1; k < unit.size(); ++k) {
      const SweepRun& r = plan.runs[unit[k]];
      ASSERT_TRUE(r.matched.has_value());
      EXPECT_EQ(*r.matched, unit[0]);
      EXPECT_EQ(r.spec.matched_run_id, root.run_id);
      EXPECT_EQ(r.spec.agents, root.spec.agents);
      EXPECT_EQ(r.spec.seed, root.spec.seed);
      EXPECT_EQ(r.spec.scen_path, root.spec.scen_path);
      EXPECT_EQ(root.spec.planner, "test_horizon");
      EXPECT_GT(unit[k], unit[0]);  // runs after it
      ++matched;
    }
  }
  EXPECT_EQ(matched, 48u);
}

TEST(SweepPlan, RunIdsAreStable) {
  const SweepPlan a = expand_sweep(parse_cfg(tiny_header() + kProduct), fresh_dir("sweep-s1"));
  const SweepPlan b = expand_sweep(parse_cfg(tiny_header() + kProduct), fresh_dir("sweep-s2"));
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (size_t i = 0; i < a.runs.size(); ++i) EXPECT_EQ(a.runs[i].run_id, b.runs[i].run_id);
  EXPECT_EQ(a.digest, b.digest);
}

TEST(SweepPlan, ShardsPartitionTheRunsExactly) {
  const SweepPlan plan = expand_sweep(parse_cfg(tiny_header() + kProduct), fresh_dir("sweep-p"));
  for (int n : {1, 2, 3, 7}) {
    std::multiset<size_t> runs;
    for (int i = 0; i < n; ++i)
      for (size_t u : shard_units(plan, i, n))
        for (size_t r : plan.units[u]) runs.insert(r);
    ASSERT_EQ(runs.size(), plan.runs.size()) << n << " shards";
    for (size_t r = 0; r < plan.runs.size(); ++r) EXPECT_EQ(runs.count(r), 1u);
  }
  EXPECT_THROW(shard_units(plan, 3, 3), Error);
}

TEST(SweepPlan, DuplicateRunsAreRejected) {
  try {
    expand_sweep(
        parse_cfg(tiny_header() + "agents: [2]\nplanners:\n  - planner: pibt\n  - planner: pibt\n"
                                  "    label: again\n"),
        fresh_dir("sweep-dup"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cfg.yaml:6: planners[1] ('again') repeats a run "
                                               "of another entry"));
  }
}

}  // namespace
}  // namespace mapfbench::testing
