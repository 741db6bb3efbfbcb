// Planners that misbehave on purpose, for the sweep tests (names start with test_, which the
// conformance test skips): one throws, one aborts the process, one returns an invalid
// solution, one only declares a `horizon` parameter, one sleeps (past its deadline if told to),
// one allocates memory without bound.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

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

// Sleeps in 5 ms slices until its budget expires (obey: true), or for `seconds` whatever its
// budget says (obey: false: a planner that ignores its deadline). It first writes its pid to
// `pid_file`, if given, so a test can kill the process that runs it.
class TestSleepPlanner final : public Planner {
 public:
  TestSleepPlanner(Params& p, const Context&)
      : seconds_(p.get<double>("seconds", 60.0, "how long to sleep at most", at_least(0.0))),
        obey_(p.get<bool>("obey", true, "stop when the budget expires")),
        pid_file_(p.get<std::string>("pid_file", "", "file to write the pid to first")) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance&, const Budget& budget, Observer&) override {
    if (!pid_file_.empty()) {
      // Written whole, then renamed: a reader never sees half a pid.
      const std::string tmp = pid_file_ + ".tmp";
      std::ofstream(tmp) << ::getpid() << "\n";
      std::filesystem::rename(tmp, pid_file_);
    }
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(seconds_));
    while (Clock::now() < end && !(obey_ && budget.expired()))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    PlanResult r;
    r.status = Status::timeout;
    r.message = "test_sleep: slept";
    return r;
  }

 private:
  double seconds_;
  bool obey_;
  std::string pid_file_;
};

// Allocates and touches memory 8 MB at a time, without bound until `max_mb`, where it gives up
// (so a sweep whose memory limit fails to stop it fails the test instead of the machine).
class TestAllocPlanner final : public Planner {
 public:
  TestAllocPlanner(Params& p, const Context&)
      : max_mb_(p.get<int>("max_mb", 2048, "stop after this much", at_least(8))) {}
  Capabilities capabilities() const override { return {}; }
  PlanResult solve(const Instance&, const Budget& budget, Observer&) override {
    constexpr size_t kChunk = size_t(8) << 20;
    std::vector<std::unique_ptr<char[]>> held;
    for (int mb = 0; mb < max_mb_ && !budget.expired(); mb += 8) {
      held.push_back(std::make_unique<char[]>(kChunk));
      std::memset(held.back().get(), 1, kChunk);  // resident, not just reserved
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    PlanResult r;
    r.status = Status::failed;
    r.message = "test_alloc: allocated " + std::to_string(held.size() * 8) + " MB, not stopped";
    return r;
  }

 private:
  int max_mb_;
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
MAPFBENCH_REGISTER(mapfbench::Planner, mapfbench::testing::TestSleepPlanner, "test_sleep",
                   "test only: sleeps until its deadline, or past it")
MAPFBENCH_REGISTER(mapfbench::Planner, mapfbench::testing::TestAllocPlanner, "test_alloc",
                   "test only: allocates memory without bound")
