// Planners that misbehave on purpose, for the sweep tests (names start with test_, which the
// conformance test skips): one throws, one aborts the process, one returns an invalid
// solution, one only declares a `horizon` parameter.
#include <cstdlib>

#include "mapfbench/planner.hpp"

namespace mapfbench::testing {
namespace {

class TestThrowPlanner final : public Planner {
 public:
  TestThrowPlanner(Params&, const Context&) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance&, const Budget&, Observer&) override {
    throw Error("test_throw: deliberate failure");
  }
};

class TestAbortPlanner final : public Planner {
 public:
  TestAbortPlanner(Params&, const Context&) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance&, const Budget&, Observer&) override { std::abort(); }
};

class TestInvalidPlanner final : public Planner {
 public:
  TestInvalidPlanner(Params&, const Context&) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance& instance, const Budget&, Observer& obs) override {
    PlanResult r;
    r.status = Status::solved;  // a lie: every agent jumps to its goal in one step
    r.solution.push_back(instance.starts);
    r.solution.push_back(instance.goals);
    obs.improved(0);
    return r;
  }
};

class TestHorizonPlanner final : public Planner {
 public:
  TestHorizonPlanner(Params& p, const Context&)
      : horizon_(p.get<int>("horizon", 3, "planning horizon")),
        mode_(p.get<std::string>("mode", "a", "a swept parameter")) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance&, const Budget&, Observer&) override {
    PlanResult r;
    r.status = Status::failed;
    r.message = "test_horizon plans nothing (H=" + std::to_string(horizon_) + ", " + mode_ + ")";
    return r;
  }

 private:
  int horizon_;
  std::string mode_;
};

}  // namespace
}  // namespace mapfbench::testing

MAPFBENCH_REGISTER(mapfbench::Planner, mapfbench::testing::TestThrowPlanner, "test_throw",
                   "test only: throws from solve()")
MAPFBENCH_REGISTER(mapfbench::Planner, mapfbench::testing::TestAbortPlanner, "test_abort",
                   "test only: aborts the process from solve()")
MAPFBENCH_REGISTER(mapfbench::Planner, mapfbench::testing::TestInvalidPlanner, "test_invalid",
                   "test only: claims an invalid solution")
MAPFBENCH_REGISTER(mapfbench::Planner, mapfbench::testing::TestHorizonPlanner, "test_horizon",
                   "test only: declares a horizon parameter, plans nothing")
