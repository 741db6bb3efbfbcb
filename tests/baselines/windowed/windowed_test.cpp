// The windowed (RHCR-style) baseline: its parameter check, valid offline and lifelong runs, and
// what its statistics say about replanning.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/generators.hpp"
#include "mapfbench/harness/lifelong_run.hpp"
#include "mapfbench/harness/run.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

TEST(Windowed, ReplanEveryMustFitTheWindow) {
  RunSpec spec;
  spec.planner = "windowed";
  spec.params.emplace_back("window", YAML::Node(4));
  spec.params.emplace_back("replan_every", YAML::Node(5));
  try {
    resolve_planner(spec);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "planner 'windowed': replan_every (5) must not exceed the window (4): steps "
                 "beyond the window are not conflict-free");
  }
}

TEST(Windowed, SolvesAnOfflineInstance) {
  RunSpec spec;
  spec.planner = "windowed";
  spec.map_path = testing::data_path("empty-8-8.map");
  spec.scen_path = testing::data_path("empty-8-8-random-1.scen");
  spec.agents = 12;
  spec.time_limit_s = 30;
  const RunOutcome out = run_one(spec);
  EXPECT_TRUE(out.record["success"].get<bool>()) << out.record.dump();
  EXPECT_TRUE(out.record["valid"].get<bool>());
  EXPECT_GT(out.record["stats"]["replans"].get<int>(), 0);
}

TEST(Windowed, ReplansEveryFewStepsInALifelongRun) {
  const std::string map =
      ::testing::TempDir() + "/windowed-random-20-20-" + std::to_string(::getpid()) + ".map";
  generate_random_map(20, 20, 0.1, 3).save(map);
  for (int every : {1, 4}) {
    RunSpec spec;
    spec.planner = "windowed";
    spec.map_path = map;
    spec.params.emplace_back("replan_every", YAML::Node(every));
    LifelongSpec l;
    l.generator.agents = 30;
    l.steps = 120;
    spec.lifelong = l;
    const Json r = run_lifelong(spec).record;
    EXPECT_EQ(r["status"], "completed") << r.dump();
    const Json& st = r["stats"];
    // A plan is made at the first step and whenever the last one is used up (or failed).
    const int64_t plans = st["replans"].get<int64_t>();
    EXPECT_GE(plans, 120 / every);
    EXPECT_LE(plans, 120);
    EXPECT_GT(r["tasks_finished"].get<int64_t>(), 0);
  }
}

}  // namespace
}  // namespace mapfbench
