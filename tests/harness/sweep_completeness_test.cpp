// Missing runs counted per shard: the shard of a unit is the one shard_units gives it, and a
// shortfall names exactly the shards whose runs lack records.
#include "mapfbench/harness/sweep_completeness.hpp"

#include <gtest/gtest.h>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/sweep_snapshot.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

const char* kMatched =
    "agents: [2, 4]\n"
    "seeds: [0, 1, 2]\n"
    "planners:\n"
    "  - planner: pibt\n"
    "  - planner: pibt\n"
    "    label: pibt-matched\n"
    "    params: {max_steps: 500}\n"
    "    budget: {match: pibt}\n";

std::vector<Json> plan_json(const SweepPlan& plan) {
  std::vector<Json> out;
  for (const auto& r : plan.runs) out.push_back(plan_entry(plan, r));
  return out;
}

TEST(SweepCompleteness, ShardOfUnitInvertsShardUnits) {
  const SweepPlan plan = expand_sweep(parse_cfg(tiny_header() + kMatched), fresh_dir("sc-inv"));
  for (int n : {1, 3, 4, 7})
    for (int i = 0; i < n; ++i)
      for (size_t u : shard_units(plan, i, n)) EXPECT_EQ(shard_of_unit(u, n), i) << u << "/" << n;
  EXPECT_THROW(shard_of_unit(0, 0), Error);
}

TEST(SweepCompleteness, ShortfallsNameTheShardsWithMissingRuns) {
  const SweepPlan plan = expand_sweep(parse_cfg(tiny_header() + kMatched), fresh_dir("sc-short"));
  const std::vector<Json> entries = plan_json(plan);
  // 2 agent counts x 2 scenarios x 3 seeds = 12 units of 2 runs (pibt and its matched run).
  ASSERT_EQ(entries.size(), 24u);
  ASSERT_EQ(plan.units.size(), 12u);
  std::vector<bool> recorded(entries.size(), true);
  EXPECT_TRUE(shard_shortfalls(entries, recorded, 4).empty());

  // Everything of shard 1 of 4 gone, and one run of shard 3.
  for (size_t u : shard_units(plan, 1, 4))
    for (size_t i : plan.units[u]) recorded[i] = false;
  recorded[plan.units[shard_units(plan, 3, 4).back()].back()] = false;
  const auto sf = shard_shortfalls(entries, recorded, 4);
  ASSERT_EQ(sf.size(), 2u);
  EXPECT_EQ(sf[0].shard, 1);
  EXPECT_EQ(sf[0].planned, 6u);  // 3 units of 2 runs
  EXPECT_EQ(sf[0].missing, 6u);
  EXPECT_EQ(sf[1].shard, 3);
  EXPECT_EQ(sf[1].planned, 6u);
  EXPECT_EQ(sf[1].missing, 1u);

  EXPECT_THROW(shard_shortfalls(entries, std::vector<bool>(3), 4), Error);
}

TEST(SweepCompleteness, ParsesRecordedShardText) {
  EXPECT_EQ(parse_shard_text("0/1"), (std::pair<int, int>{0, 1}));
  EXPECT_EQ(parse_shard_text("3/4"), (std::pair<int, int>{3, 4}));
  EXPECT_EQ(parse_shard_text("12/100"), (std::pair<int, int>{12, 100}));
  for (const char* bad : {"", "/", "4/4", "1/0", "a/2", "1/2x", "-1/2", "1", "1/2/3"})
    EXPECT_EQ(parse_shard_text(bad), (std::pair<int, int>{-1, 0})) << bad;
}

}  // namespace
}  // namespace mapfbench::testing
