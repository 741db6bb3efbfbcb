// Conformance: every planner in the registry (except test_* helpers) must give a valid solution
// on tiny maps, the same solution at 1 and 2 threads, and respect a tiny budget. A new planner
// is checked by registering it; nothing here names a planner.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cctype>

#include "mapfbench/harness/generators.hpp"
#include "mapfbench/planner.hpp"
#include "mapfbench/validator.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

// A generous deadline that is never the reason a run stops, and a node cap that is, so anytime
// planners stop at the same point whatever the machine's speed.
constexpr double kDeadlineS = 60;
constexpr int64_t kNodeCap = 20000;

Budget deterministic_budget() { return Budget::seconds(kDeadlineS).with_max_nodes(kNodeCap); }

std::vector<std::string> planners_under_test() {
  std::vector<std::string> out;
  for (const auto& name : Registry<Planner>::instance().names())
    if (name.rfind("test_", 0) != 0) out.push_back(name);
  return out;
}

struct TinyInstance {
  std::string name;
  Instance instance;
};

// Small enough for any planner, different enough to exercise waiting, following and passing.
std::vector<TinyInstance> tiny_instances() {
  std::vector<TinyInstance> out;
  out.push_back({"corridor_1", Instance::load(testing::data_path("corridor.map"),
                                              testing::data_path("corridor.scen"), 1)});
  auto square = testing::grid_from_rows({"....", "....", "....", "...."});
  out.push_back({"open_4x4_rotate", testing::make_instance(square, {{0, 0}, {3, 0}, {3, 3}, {0, 3}},
                                                           {{3, 3}, {0, 3}, {0, 0}, {3, 0}})});
  auto empty8 = testing::grid_from_rows(std::vector<std::string>(8, "........"));
  out.push_back(
      {"empty_8x8_12",
       Instance::from_scenario(empty8, generate_random_scenario(*empty8, 12, 1, "e.map"), 12)});
  auto random12 = std::make_shared<const Grid>(generate_random_map(12, 12, 0.15, 3));
  out.push_back(
      {"random_12x12_16",
       Instance::from_scenario(random12, generate_random_scenario(*random12, 16, 2, "r.map"), 16)});
  return out;
}

PlanResult run(const std::string& planner, const Instance& inst, int threads, uint64_t seed,
               const Budget& budget) {
  Params p = Params::from_yaml(YAML::Node(), "planner '" + planner + "'");
  auto solver = Registry<Planner>::instance().create(planner, p, Context{seed, threads});
  p.finish();
  Observer obs;
  PlanResult result;
  // The harness owns the threads: the planner's TBB work runs inside this arena (as run_one).
  tbb::task_arena arena(threads);
  arena.execute([&] { result = solver->solve(inst, budget, obs); });
  return result;
}

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, ValidSolutionOnTinyMaps) {
  for (const auto& [name, inst] : tiny_instances()) {
    SCOPED_TRACE(name);
    const PlanResult r = run(GetParam(), inst, 1, 0, deterministic_budget());
    ASSERT_EQ(r.status, Status::solved) << r.message;
    const auto v = validate(inst, r.solution);
    EXPECT_FALSE(v.has_value()) << (v ? v->message : "");
  }
}

TEST_P(Conformance, SameSolutionAtOneAndTwoThreads) {
  for (const auto& [name, inst] : tiny_instances()) {
    SCOPED_TRACE(name);
    for (uint64_t seed : {0, 7}) {
      const PlanResult one = run(GetParam(), inst, 1, seed, deterministic_budget());
      const PlanResult two = run(GetParam(), inst, 2, seed, deterministic_budget());
      EXPECT_EQ(one.status, two.status) << "seed " << seed;
      EXPECT_EQ(one.solution, two.solution) << "seed " << seed;
    }
  }
}

// With no budget left a planner must come back promptly (a hang fails by ctest's timeout, never
// by a clock threshold here) with a clean non-solved status, or a solution that is valid.
void expect_clean(const Instance& inst, const PlanResult& r) {
  if (r.status == Status::solved) {
    const auto v = validate(inst, r.solution);
    EXPECT_FALSE(v.has_value()) << (v ? v->message : "");
  } else {
    EXPECT_TRUE(r.status == Status::timeout || r.status == Status::failed ||
                r.status == Status::infeasible)
        << to_string(r.status);
  }
}

TEST_P(Conformance, RespectsATinyBudget) {
  const auto instances = tiny_instances();
  const Instance& inst = instances.back().instance;
  Budget cancelled = Budget::seconds(kDeadlineS);
  cancelled.cancel();
  expect_clean(inst, run(GetParam(), inst, 1, 0, cancelled));
  expect_clean(inst, run(GetParam(), inst, 1, 0, Budget::milliseconds(-1)));
  expect_clean(inst, run(GetParam(), inst, 2, 0, Budget::seconds(kDeadlineS).with_max_nodes(1)));
  // A step cap is what online planners honour; the node cap keeps an anytime planner, for which
  // steps mean nothing, from legitimately refining until the generous deadline.
  expect_clean(inst, run(GetParam(), inst, 1, 0, deterministic_budget().with_max_steps(1)));
}

// GoogleTest names allow only [A-Za-z0-9_].
std::string planner_test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string n = param.param;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, Conformance, ::testing::ValuesIn(planners_under_test()),
                         planner_test_name);

}  // namespace
}  // namespace mapfbench
