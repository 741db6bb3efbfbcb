// The `pibt` baseline: PIBT (Okumura et al., AIJ 2022) run step by step, through the framework's
// online loop, until every agent is at its goal or the step limit. Each step is one call of the
// shared PIBT kernel with agents ordered by PIBT's priorities (kernels::PibtPriorities).
// Lifelong MAPF drives the same steps with goals that change between them (set_goals).
#include <algorithm>
#include <memory>
#include <numeric>
#include <optional>
#include <span>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/goal_distances.hpp"
#include "mapfbench/kernels/pibt_kernel.hpp"
#include "mapfbench/kernels/pibt_priorities.hpp"
#include "mapfbench/online_planner.hpp"

namespace mapfbench::baselines {
namespace {

class PibtPlanner final : public OnlinePlanner {
 public:
  PibtPlanner(Params& params, const Context& ctx)
      : seed_(ctx.seed),
        max_steps_(
            params.get<int>("max_steps", 100000, "step limit before giving up", at_least(1))),
        swap_(params.get<bool>("swap", false,
                               "the swap operation of Engineering LaCAM* (AAMAS-24): agents "
                               "meeting head-on in a corridor pass at the next branching cell "
                               "(classic PIBT, off, can livelock there)")) {}

  // Steppable, but a one-shot baseline: timed as an offline planner, so its TNBE is the time
  // the complete solution exists (the framework's loop marks it with its SOC). Lifelong MAPF
  // runs it online, with goal changes.
  Capabilities capabilities() const override {
    Capabilities c;
    c.goal_changes = true;
    return c;
  }

  void reset(const Instance& instance) override {
    const int n = instance.num_agents();
    goals_ = instance.goals;
    current_ = instance.starts;
    next_.assign(size_t(n), kernels::PibtKernel::kUndecided);
    t_ = 0;
    grid_ = instance.grid;
    goal_dist_.reset();
    dist_.emplace(*instance.grid, instance.goals);
    kernel_.emplace(*instance.grid);
    if (swap_) kernel_->set_swap(goals_);
    priorities_.reset(n, seed_);
    order_.resize(size_t(n));
    std::iota(order_.begin(), order_.end(), 0);
  }

  // One PIBT step is all there is to plan, so it fits any per-step deadline as it is.
  const Config& step(const Budget& /*budget*/) override {
    priorities_.advance(current_, goals_);
    priorities_.sort(order_);
    std::fill(next_.begin(), next_.end(), kernels::PibtKernel::kUndecided);
    if (goal_dist_) {
      auto d = [&](int i, int32_t c) { return goal_dist_->get(i, c); };
      kernel_->step(current_, next_, order_, d, seed_, t_);
    } else {
      auto d = [&](int i, int32_t c) { return dist_->get(i, c); };
      kernel_->step(current_, next_, order_, d, seed_, t_);
    }
    current_.swap(next_);
    ++t_;
    return current_;
  }

  // From the first call on, distances come from per-goal tables (GoalDistances), so a new goal
  // costs one cached or fresh table instead of a per-agent table that is thrown away. An agent
  // with a new goal restarts its priority, as reaching a goal does (PIBT's rule for MAPD).
  void set_goals(std::span<const int32_t> goals) override {
    if (!goal_dist_) {
      goal_dist_.emplace(*grid_, goals_);
      dist_.reset();
    }
    for (size_t a = 0; a < goals_.size(); ++a) {
      if (goals[a] == goals_[a]) continue;
      goals_[a] = goals[a];
      goal_dist_->set_goal(int(a), goals[a]);
      priorities_.advance(int(a), /*at_goal=*/true);
    }
  }

  const Config& current() const override { return current_; }
  bool done() const override { return current_ == goals_; }
  Json stats() const override {
    Json j{{"steps", t_}};
    if (goal_dist_) {
      const auto c = goal_dist_->counters();
      j["goal_tables_hits"] = c.hits;
      j["goal_tables_misses"] = c.misses;
      j["goal_tables_evictions"] = c.evictions;
    }
    return j;
  }
  int max_steps() const override { return max_steps_; }

 private:
  uint64_t seed_;
  int max_steps_;
  bool swap_;

  // Run state, between reset() and the end of the run.
  Config goals_, current_, next_;
  int t_ = 0;
  std::shared_ptr<const Grid> grid_;
  std::optional<DistanceTable> dist_;
  std::optional<GoalDistances> goal_dist_;  // once goals change (lifelong)
  std::optional<kernels::PibtKernel> kernel_;
  kernels::PibtPriorities priorities_;
  std::vector<int> order_;  // by priority; re-sorted each step, so ties keep the last order
};

}  // namespace

MAPFBENCH_REGISTER(Planner, PibtPlanner, "pibt",
                   "PIBT (Okumura et al., AIJ 2022) run step by step to completion")

}  // namespace mapfbench::baselines
