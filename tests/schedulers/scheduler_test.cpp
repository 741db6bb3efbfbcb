// The task schedulers: what each one picks on small, hand-checked situations.
#include <gtest/gtest.h>

#include "mapfbench/registry.hpp"
#include "mapfbench/task_scheduler.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

std::unique_ptr<TaskScheduler> make(const std::string& name,
                                    std::vector<std::pair<std::string, std::string>> sets = {}) {
  Params p;
  for (const auto& [k, v] : sets) p.set(k, v);
  auto s = Registry<TaskScheduler>::instance().create(name, p, Context{});
  p.finish();
  return s;
}

// A 10 x 1 corridor; cells are x.
struct Situation {
  std::shared_ptr<const Grid> grid = testing::grid_from_rows({".........."});
  Config positions{0, 9, 5};
  std::vector<int> free_agents{1, 0};  // agent 1 became free first
  std::vector<std::vector<int32_t>> errands{{8}, {1, 2}, {6, 0}};
  std::vector<OpenTask> open;
  SchedulingState state() {
    open.clear();
    for (size_t k = 0; k < errands.size(); ++k) open.push_back({int(k), 0, errands[k]});
    SchedulingState s;
    s.grid = grid.get();
    s.positions = positions;
    s.free_agents = free_agents;
    s.open_tasks = open;
    return s;
  }
};

std::vector<std::pair<int, int>> pairs(const std::vector<TaskAssignment>& v) {
  std::vector<std::pair<int, int>> out;
  for (const auto& a : v) out.emplace_back(a.agent, a.task);
  return out;
}

TEST(Schedulers, FcfsGivesTheOldestTasksToTheFirstFreed) {
  Situation s;
  std::vector<TaskAssignment> out;
  make("fcfs")->assign(s.state(), out);
  EXPECT_EQ(pairs(out), (std::vector<std::pair<int, int>>{{1, 0}, {0, 1}}));
}

TEST(Schedulers, GreedyTakesTheNearestFirstErrand) {
  Situation s;
  std::vector<TaskAssignment> out;
  // Agent 1 (cell 9) first: task 0's errand 8 is 1 away. Agent 0 (cell 0): task 1's errand 1.
  make("greedy")->assign(s.state(), out);
  EXPECT_EQ(pairs(out), (std::vector<std::pair<int, int>>{{1, 0}, {0, 1}}));
}

TEST(Schedulers, GreedyWholeTaskCountsTheErrandChain) {
  Situation s;
  s.positions = {0, 7, 5};
  s.errands = {{8, 0}, {6}, {1}};
  std::vector<TaskAssignment> out;
  // Agent 1 at 7: first errands 8 (1 away) or 6 (1 away, older: task 0 wins a tie... but
  // whole_task adds 8 -> 0 = 8 to task 0), so it takes task 1. Agent 0 then takes task 2.
  make("greedy", {{"whole_task", "true"}})->assign(s.state(), out);
  EXPECT_EQ(pairs(out), (std::vector<std::pair<int, int>>{{1, 1}, {0, 2}}));
  out.clear();
  make("greedy")->assign(s.state(), out);  // nearest first errand: the tie goes to task 0
  EXPECT_EQ(pairs(out), (std::vector<std::pair<int, int>>{{1, 0}, {0, 2}}));
}

TEST(Schedulers, MoreFreeAgentsThanTasks) {
  Situation s;
  s.errands = {{4}};
  std::vector<TaskAssignment> out;
  make("greedy")->assign(s.state(), out);
  EXPECT_EQ(pairs(out), (std::vector<std::pair<int, int>>{{1, 0}}));
  out.clear();
  make("fcfs")->assign(s.state(), out);
  EXPECT_EQ(pairs(out), (std::vector<std::pair<int, int>>{{1, 0}}));
}

}  // namespace
}  // namespace mapfbench
