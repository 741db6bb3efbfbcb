// The observer's events and the step-time summary, and the framework's one online loop
// (OnlinePlanner::solve) on a tiny steppable planner: solved, step limit, invalid step, and the
// offline timing of a stepped planner that says it is not online.
#include "mapfbench/observer.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <thread>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/online_planner.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

TEST(Observer, FirstActionCountsOnce) {
  Observer obs;
  EXPECT_FALSE(obs.first_action_ms().has_value());
  obs.first_action();
  const double first = *obs.first_action_ms();
  obs.first_action();
  EXPECT_EQ(*obs.first_action_ms(), first);
  EXPECT_GE(first, 0.0);
}

TEST(Observer, ImprovementMarksTheFirstAction) {
  Observer obs;
  obs.improved(30);
  obs.improved(25);
  ASSERT_TRUE(obs.first_action_ms().has_value());
  ASSERT_EQ(obs.improvements().size(), 2u);
  EXPECT_EQ(*obs.first_action_ms(), obs.improvements()[0].ms);
  EXPECT_EQ(obs.improvements()[1].soc, 25);
  EXPECT_LE(obs.improvements()[0].ms, obs.improvements()[1].ms);
}

TEST(Observer, StepsReachTheListenerAndRestartClears) {
  Observer obs;
  std::vector<int> seen;
  obs.on_step = [&](int t, double) { seen.push_back(t); };
  obs.record_step(0, 1.5);
  obs.record_step(1, 2.5);
  EXPECT_EQ(seen, (std::vector<int>{0, 1}));
  EXPECT_EQ(obs.step_ms(), (std::vector<double>{1.5, 2.5}));
  obs.first_action();
  obs.restart();
  EXPECT_TRUE(obs.step_ms().empty());
  EXPECT_FALSE(obs.first_action_ms().has_value());
  EXPECT_TRUE(obs.improvements().empty());
}

TEST(SummarizeSteps, NearestRankPercentiles) {
  std::vector<double> ms;
  for (int i = 100; i >= 1; --i) ms.push_back(i);  // unsorted on purpose
  const auto s = summarize_steps(ms);
  EXPECT_EQ(s.p50, 50);
  EXPECT_EQ(s.p99, 99);
  EXPECT_EQ(s.max, 100);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  const auto one = summarize_steps({4.0});
  EXPECT_EQ(one.p50, 4.0);
  EXPECT_EQ(one.p99, 4.0);
  EXPECT_EQ(one.max, 4.0);
  const auto none = summarize_steps({});
  EXPECT_EQ(none.p50, 0.0);
  EXPECT_EQ(none.max, 0.0);
  const auto three = summarize_steps({1, 2, 10});
  EXPECT_EQ(three.p50, 2);
  EXPECT_EQ(three.p99, 10);
}

// Each agent steps to its neighbour closest to its goal (fine for one agent); optionally
// teleports at step `jump_at` so the framework's per-step check has something to catch, and
// optionally says it is not online (a one-shot baseline built from steps, like PIBT).
class GreedyWalker final : public OnlinePlanner {
 public:
  GreedyWalker(int max_steps, int jump_at, bool online = true)
      : max_steps_(max_steps), jump_at_(jump_at), online_(online) {}
  Capabilities capabilities() const override {
    return online_ ? OnlinePlanner::capabilities() : Capabilities{};
  }
  void reset(const Instance& instance) override {
    inst_ = &instance;
    dist_ = std::make_unique<DistanceTable>(*instance.grid, instance.goals);
    cur_ = instance.starts;
    t_ = 0;
  }
  const Config& step(const Budget& budget) override {
    step_limits_.push_back(budget.has_step_time_limit() ? budget.step_time_limit_ms() : -1);
    step_deadlines_.push_back(budget.deadline());
    if (sleep_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms_));
    for (int i = 0; i < inst_->num_agents(); ++i) {
      int32_t& c = cur_[size_t(i)];
      if (t_ == jump_at_) {
        c = inst_->goals[size_t(i)];
        continue;
      }
      for (int32_t v : inst_->grid->neighbors(c))
        if (dist_->get(i, v) < dist_->get(i, c)) c = v;
    }
    ++t_;
    return cur_;
  }
  const Config& current() const override { return cur_; }
  bool done() const override { return cur_ == inst_->goals; }
  int max_steps() const override { return max_steps_; }
  Json stats() const override { return {{"steps_taken", t_}}; }

  int sleep_ms_ = 0;
  std::vector<double> step_limits_;
  std::vector<std::optional<Clock::time_point>> step_deadlines_;

 private:
  int max_steps_, jump_at_;
  bool online_;
  const Instance* inst_ = nullptr;
  std::unique_ptr<DistanceTable> dist_;
  Config cur_;
  int t_ = 0;
};

class OnlineLoop : public ::testing::Test {
 protected:
  OnlineLoop()
      : inst_(testing::make_instance(testing::grid_from_rows({"......"}), {{0, 0}}, {{5, 0}})) {}
  Instance inst_;
};

TEST_F(OnlineLoop, SolvesAndRecordsEveryStep) {
  GreedyWalker p(100, -1);
  Observer obs;
  const PlanResult r = p.solve(inst_, Budget::unlimited(), obs);
  EXPECT_EQ(r.status, Status::solved);
  ASSERT_EQ(r.solution.size(), 6u);
  EXPECT_EQ(r.solution.back(), inst_.goals);
  EXPECT_EQ(obs.step_ms().size(), 5u);
  EXPECT_TRUE(obs.first_action_ms().has_value());
  EXPECT_EQ(r.stats["steps_taken"], 5);
}

TEST_F(OnlineLoop, StopsAtTheStepLimitOfPlannerOrBudget) {
  GreedyWalker p(3, -1);
  Observer obs;
  PlanResult r = p.solve(inst_, Budget::unlimited(), obs);
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.message, "step limit 3 reached before all agents arrived");
  EXPECT_EQ(r.solution.size(), 4u);
  GreedyWalker q(100, -1);
  Budget b;
  b.with_max_steps(2);
  r = q.solve(inst_, b, obs);
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.message, "step limit 2 reached before all agents arrived");
}

TEST_F(OnlineLoop, AnExpiredBudgetIsATimeout) {
  GreedyWalker p(100, -1);
  Observer obs;
  const PlanResult r = p.solve(inst_, Budget::milliseconds(-1), obs);
  EXPECT_EQ(r.status, Status::timeout);
  EXPECT_EQ(r.message, "time limit reached after 0 steps");
}

TEST_F(OnlineLoop, AnInvalidStepEndsTheRunAsFailed) {
  GreedyWalker p(100, 1);
  Observer obs;
  const PlanResult r = p.solve(inst_, Budget::unlimited(), obs);
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.message,
            "planner produced an invalid step: agent 0 jumps from (1,0) to (5,0) between t=1 and "
            "t=2");
}

TEST_F(OnlineLoop, EachStepSeesItsOwnEndAndTheRunBudgetIsUntouched) {
  GreedyWalker p(100, -1);
  p.sleep_ms_ = 2;
  Budget b = Budget::seconds(3600);
  b.with_step_time_limit(1000);
  Observer obs;
  const PlanResult r = p.solve(inst_, b, obs);
  EXPECT_EQ(r.status, Status::solved);
  ASSERT_EQ(p.step_limits_.size(), 5u);
  for (size_t t = 0; t < 5; ++t) {
    EXPECT_EQ(p.step_limits_[t], 1000);
    ASSERT_TRUE(p.step_deadlines_[t].has_value());
    // Each step's deadline is its own start + 1 s, so it moves on with every (2 ms) step.
    if (t > 0) {
      EXPECT_GT(*p.step_deadlines_[t], *p.step_deadlines_[t - 1]);
    }
  }
  EXPECT_GT(b.remaining_ms(), 1000.0 * 3000);  // the caller's budget keeps the run deadline
  GreedyWalker q(100, -1);
  q.solve(inst_, Budget::unlimited(), obs);
  EXPECT_EQ(q.step_limits_[0], -1);
  EXPECT_FALSE(q.step_deadlines_[0].has_value());
}

TEST_F(OnlineLoop, NothingToDoIsSolvedAtOnce) {
  const Instance there =
      testing::make_instance(testing::grid_from_rows({".."}), {{1, 0}}, {{1, 0}});
  GreedyWalker p(100, -1);
  Observer obs;
  const PlanResult r = p.solve(there, Budget::unlimited(), obs);
  EXPECT_EQ(r.status, Status::solved);
  EXPECT_EQ(r.solution.size(), 1u);
  EXPECT_TRUE(obs.first_action_ms().has_value());
}

TEST_F(OnlineLoop, AnOfflineSteppedPlannerIsTimedAtItsCompleteSolutionWithItsSoc) {
  GreedyWalker p(100, -1, /*online=*/false);
  Observer obs;
  const PlanResult r = p.solve(inst_, Budget::unlimited(), obs);
  EXPECT_EQ(r.status, Status::solved);
  ASSERT_EQ(r.solution.size(), 6u);
  EXPECT_TRUE(obs.step_ms().empty());  // no per-step times: it is not executed while it plans
  ASSERT_EQ(obs.improvements().size(), 1u);
  EXPECT_EQ(obs.improvements()[0].soc, 5);  // the real SOC, never a placeholder
  ASSERT_TRUE(obs.first_action_ms().has_value());
  EXPECT_EQ(*obs.first_action_ms(), obs.improvements()[0].ms);
  // Unsolved: no solution, so no improvement and no first action.
  GreedyWalker q(3, -1, /*online=*/false);
  Observer none;
  EXPECT_EQ(q.solve(inst_, Budget::unlimited(), none).status, Status::failed);
  EXPECT_TRUE(none.improvements().empty());
  EXPECT_FALSE(none.first_action_ms().has_value());
}

}  // namespace
}  // namespace mapfbench
