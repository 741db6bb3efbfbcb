// The lifelong MAPF rules of TaskPool: what is revealed when, which assignments are refused
// (with the exact message), and what counts as a finished errand and task.
#include "mapfbench/task_pool.hpp"

#include <gtest/gtest.h>

#include "mapfbench/error.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

// A 5x1 corridor, two agents at its ends, tasks given as cell lists.
LifelongInstance corridor(const std::vector<std::vector<int32_t>>& tasks, int reveal) {
  LifelongInstance inst;
  inst.grid = testing::grid_from_rows({"....."});
  inst.starts = {0, 4};
  for (const auto& t : tasks) inst.add_task(t);
  inst.reveal = reveal;
  inst.source = "corridor";
  inst.validate();
  return inst;
}

std::vector<int> ids(std::span<const OpenTask> open) {
  std::vector<int> out;
  for (const auto& t : open) out.push_back(t.id);
  return out;
}

TEST(TaskPool, RevealsInListOrderAndStartsTheListOver) {
  const auto inst = corridor({{1}, {2}}, 3);
  TaskPool pool(inst);
  EXPECT_EQ(ids(pool.open_tasks()), (std::vector<int>{0, 1, 2}));
  // Task 2 is the list's task 0 again.
  EXPECT_EQ(pool.open_tasks()[2].errands[0], 1);
  EXPECT_EQ(pool.tasks_revealed(), 3);
  EXPECT_EQ(std::vector<int>(pool.free_agents().begin(), pool.free_agents().end()),
            (std::vector<int>{0, 1}));
  // Free agents wait where they are.
  EXPECT_EQ(pool.goals(), (Config{0, 4}));
}

TEST(TaskPool, AssignmentSetsTheFirstErrandAndKeepsTheRestInOrder) {
  const auto inst = corridor({{1, 3}, {2}, {3}}, 3);
  TaskPool pool(inst);
  const TaskAssignment a[] = {{1, 1}};  // agent 1 takes task 1
  pool.assign(a);
  EXPECT_EQ(pool.task_of(1), 1);
  EXPECT_EQ(pool.goals(), (Config{0, 2}));
  EXPECT_EQ(ids(pool.open_tasks()), (std::vector<int>{0, 2}));
  EXPECT_EQ(std::vector<int>(pool.free_agents().begin(), pool.free_agents().end()),
            (std::vector<int>{0}));
  // A held task stays open (it is not finished), so nothing new is revealed.
  EXPECT_EQ(pool.tasks_revealed(), 3);
}

TEST(TaskPool, RefusesBadAssignmentsAndChangesNothing) {
  const auto inst = corridor({{1}, {2}, {3}}, 3);
  TaskPool pool(inst);
  const TaskAssignment first[] = {{0, 0}};
  pool.assign(first);
  auto message = [&](std::vector<TaskAssignment> v) {
    try {
      pool.assign(v);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{0, 0}}), "scheduler: assigns task 1 to agent 0, which holds task 0");
  EXPECT_EQ(message({{5, 0}}), "scheduler: assigns agent 5, but there are agents 0..1");
  EXPECT_EQ(message({{1, 2}}), "scheduler: assigns open task #2 to agent 1, but 2 tasks are open");
  EXPECT_EQ(message({{1, 0}, {1, 1}}), "scheduler: assigns agent 1 two tasks at once");
  // Nothing of the refused batch was applied, and its checks leave no trace.
  EXPECT_EQ(pool.task_of(1), -1);
  const TaskAssignment ok[] = {{1, 1}};
  pool.assign(ok);
  EXPECT_EQ(pool.task_of(1), 2);
}

TEST(TaskPool, OneErrandPerStepThenTheTaskFreesTheAgent) {
  // Task 0: errands 1 then 1 again (two steps on the same cell), task 1: errand 3.
  const auto inst = corridor({{1, 1}, {3}}, 2);
  TaskPool pool(inst, /*record_events=*/true);
  const TaskAssignment a[] = {{0, 0}, {1, 1}};
  pool.assign(a);
  pool.advance(Config{1, 3}, 1);  // both on their errand
  EXPECT_EQ(pool.errands_finished(), 2);
  EXPECT_EQ(pool.tasks_finished(), 1);  // agent 1's one-errand task
  EXPECT_EQ(pool.task_of(0), 0);        // agent 0 needs one more step on cell 1
  EXPECT_EQ(pool.task_of(1), -1);
  EXPECT_EQ(pool.goals(), (Config{1, 3}));  // agent 1 now waits on cell 3
  // One task finished: one more revealed (the list's task 0 again, id 2).
  EXPECT_EQ(ids(pool.open_tasks()), (std::vector<int>{2}));
  EXPECT_EQ(std::vector<int>(pool.free_agents().begin(), pool.free_agents().end()),
            (std::vector<int>{1}));
  pool.advance(Config{1, 3}, 2);
  EXPECT_EQ(pool.tasks_finished(), 2);
  EXPECT_EQ(pool.errands_finished(), 3);
  ASSERT_EQ(pool.events().size(), 3u);
  EXPECT_EQ(pool.events()[0].agent, 0);
  EXPECT_EQ(pool.events()[0].errand, 0);
  EXPECT_EQ(pool.events()[2].t, 2);
  EXPECT_EQ(pool.events()[2].errand, 1);
  // Freed agents queue in the order they became free.
  EXPECT_EQ(std::vector<int>(pool.free_agents().begin(), pool.free_agents().end()),
            (std::vector<int>{1, 0}));
}

TEST(TaskPool, AFreeAgentOnAnErrandCellFinishesNothing) {
  const auto inst = corridor({{4}}, 1);
  TaskPool pool(inst);
  pool.advance(Config{0, 4}, 1);  // agent 1 stands on task 0's errand, but holds no task
  EXPECT_EQ(pool.errands_finished(), 0);
  EXPECT_EQ(pool.tasks_finished(), 0);
}

TEST(LifelongInstance, ValidateNamesWhatIsWrong) {
  auto message = [](const LifelongInstance& inst) {
    try {
      inst.validate();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  LifelongInstance inst;
  inst.grid = testing::grid_from_rows({"..@.."});
  inst.source = "x";
  inst.starts = {0, 1};
  inst.add_task(std::vector<int32_t>{1});
  EXPECT_EQ(message(inst), "no error");
  inst.starts = {0, 0};
  EXPECT_EQ(message(inst), "x: agents 0 and 1 have the same start (0,0)");
  inst.starts = {0, 2};
  EXPECT_EQ(message(inst), "x: agent 1 starts on cell 2, which is not a passable cell of the map");
  inst.starts = {0, 1};
  inst.add_task(std::vector<int32_t>{4});
  EXPECT_EQ(message(inst), "x: task 1 has errand (4,0), which the agents cannot reach");
  inst.reveal = 0;
  EXPECT_EQ(message(inst), "x: tasks revealed at once must be at least 1, got 0");
}

}  // namespace
}  // namespace mapfbench
