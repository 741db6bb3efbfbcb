// The task schedulers: what each one picks on small, hand-checked situations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <random>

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

// The rule itself, every free agent against every open task: what the bucketed search in the
// greedy scheduler must reproduce exactly.
std::vector<std::pair<int, int>> greedy_by_the_rule(const Grid& g, const SchedulingState& s,
                                                    bool whole_task) {
  auto md = [&](int32_t a, int32_t b) {
    return std::abs(g.x(a) - g.x(b)) + std::abs(g.y(a) - g.y(b));
  };
  std::vector<char> taken(s.open_tasks.size(), 0);
  std::vector<std::pair<int, int>> out;
  for (const int a : s.free_agents) {
    int best = std::numeric_limits<int>::max(), pick = -1;
    for (size_t k = 0; k < s.open_tasks.size(); ++k) {
      if (taken[k]) continue;
      const auto e = s.open_tasks[k].errands;
      int d = md(s.positions[size_t(a)], e[0]);
      if (whole_task)
        for (size_t i = 1; i < e.size(); ++i) d += md(e[i - 1], e[i]);
      if (d < best) best = d, pick = int(k);
    }
    if (pick < 0) break;
    taken[size_t(pick)] = 1;
    out.emplace_back(a, pick);
  }
  return out;
}

TEST(Schedulers, GreedyPicksWhatComparingEveryTaskWouldPick) {
  std::mt19937 rng(7);
  for (int round = 0; round < 300; ++round) {
    // Maps from a corridor to wide ones; few tasks on a big map (sparse buckets), many on a
    // small one (crowded buckets, many ties), more free agents than tasks and fewer.
    const int w = 1 + int(rng() % 90), h = 1 + int(rng() % 60);
    const auto grid =
        testing::grid_from_rows(std::vector<std::string>(size_t(h), std::string(size_t(w), '.')));
    const int cells = w * h;
    const int n = 1 + int(rng() % 60), m = 1 + int(rng() % 80);
    Config positions(static_cast<size_t>(n));
    for (auto& c : positions) c = int32_t(rng() % uint32_t(cells));
    std::vector<int> free_agents;
    for (int a = 0; a < n; ++a)
      if (rng() % 3 != 0) free_agents.push_back(a);
    std::shuffle(free_agents.begin(), free_agents.end(), rng);
    std::vector<std::vector<int32_t>> errands(static_cast<size_t>(m));
    for (auto& e : errands) {
      e.resize(1 + rng() % 3);
      for (auto& c : e) c = int32_t(rng() % uint32_t(std::min(cells, 1 + int(rng() % 40))));
    }
    std::vector<OpenTask> open;
    for (int k = 0; k < m; ++k) open.push_back({k, 0, errands[size_t(k)]});
    SchedulingState st;
    st.grid = grid.get();
    st.positions = positions;
    st.free_agents = free_agents;
    st.open_tasks = open;
    for (const bool whole : {false, true}) {
      auto sched = make("greedy", {{"whole_task", whole ? "true" : "false"}});
      std::vector<TaskAssignment> out;
      sched->assign(st, out);
      ASSERT_EQ(pairs(out), greedy_by_the_rule(*grid, st, whole))
          << "round " << round << ", " << w << " x " << h << ", " << n << " agents, " << m
          << " tasks, whole_task " << whole;
      out.clear();
      sched->assign(st, out);  // again with the same object: nothing stale from the last step
      ASSERT_EQ(pairs(out), greedy_by_the_rule(*grid, st, whole)) << "round " << round;
    }
  }
}

}  // namespace
}  // namespace mapfbench
