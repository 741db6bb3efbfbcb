// The `windowed` baseline, for lifelong MAPF in the spirit of RHCR (Li, Tinka, Kiesel, Durham,
// Kumar, Koenig, "Lifelong Multi-Agent Path Finding in Large-Scale Warehouses", AAAI 2021):
// every `replan_every` steps it plans all agents `window` steps ahead with a bounded-horizon
// planner, then executes that plan until the next replanning. The windowed planner is
// prioritized planning (Silver, "Cooperative Pathfinding", AIIDE 2005, windowed): agents in
// PIBT-priority order, each a space-time A* over the window around the window paths of the
// agents before it; conflicts beyond the window are ignored, as RHCR does. An agent that finds
// no path goes first and the window is planned again (`restarts` times).
//
// Every executed step is valid by construction: the executed part of a plan is conflict-free,
// and when planning fails or the step's deadline comes first, the agents keep executing the
// last plan while it lasts, else take one PIBT step (valid by construction too).
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <numeric>
#include <optional>
#include <span>
#include <vector>

#include "mapfbench/error.hpp"
#include "mapfbench/goal_distances.hpp"
#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "mapfbench/kernels/pibt_kernel.hpp"
#include "mapfbench/kernels/pibt_priorities.hpp"
#include "mapfbench/kernels/space_time_astar.hpp"
#include "mapfbench/online_planner.hpp"

namespace mapfbench::baselines {
namespace {

class WindowedPlanner final : public OnlinePlanner {
 public:
  WindowedPlanner(Params& params, const Context& ctx)
      : seed_(ctx.seed),
        window_(params.get<int>("window", 10,
                                "planning window w: steps planned ahead, "
                                "collisions beyond it ignored",
                                at_least(1))),
        replan_every_(params.get<int>("replan_every", 5,
                                      "execution window h: steps executed between replannings "
                                      "(at most the window)",
                                      at_least(1))),
        max_expansions_(params.get<int>("max_expansions", 4000,
                                        "node cap of one agent's window search", at_least(1))),
        restarts_(params.get<int>("restarts", 2,
                                  "replannings with the failed agent first before giving up on "
                                  "a window",
                                  at_least(0))),
        max_steps_(
            params.get<int>("max_steps", 100000, "step limit before giving up", at_least(1))) {
    if (replan_every_ > window_)
      throw Error(
          fmt::format("planner 'windowed': replan_every ({}) must not exceed the window "
                      "({}): steps beyond the window are not conflict-free",
                      replan_every_, window_));
  }

  Capabilities capabilities() const override {
    Capabilities c = OnlinePlanner::capabilities();
    c.goal_changes = true;
    return c;
  }

  void reset(const Instance& instance) override {
    const int n = instance.num_agents();
    grid_ = instance.grid;
    goals_ = instance.goals;
    current_ = instance.starts;
    next_.assign(size_t(n), 0);
    t_ = 0;
    dist_.emplace(*grid_, goals_);
    kernel_.emplace(*grid_);
    priorities_.reset(n, seed_);
    order_.resize(size_t(n));
    std::iota(order_.begin(), order_.end(), 0);
    width_ = size_t(window_ + 1);
    plan_.assign(size_t(n) * width_, 0);
    draft_.assign(size_t(n) * width_, 0);
    reserved_.reset(window_, size_t(n));
    plan_age_ = -1;
    totals_ = Totals{};
  }

  void set_goals(std::span<const int32_t> goals) override {
    for (size_t a = 0; a < goals_.size(); ++a) {
      if (goals[a] == goals_[a]) continue;
      goals_[a] = goals[a];
      dist_->set_goal(int(a), goals[a]);
      priorities_.advance(int(a), /*at_goal=*/true);
    }
  }

  const Config& step(const Budget& budget) override {
    priorities_.advance(current_, goals_);
    if (plan_age_ < 0 || plan_age_ >= replan_every_) replan(budget);
    const int n = int(current_.size());
    if (plan_age_ >= 0 && plan_age_ < window_) {
      for (int a = 0; a < n; ++a)
        next_[size_t(a)] = plan_[size_t(a) * width_ + size_t(plan_age_) + 1];
      ++plan_age_;
    } else {
      pibt_step();
      plan_age_ = -1;  // the agents left the plan
    }
    current_.swap(next_);
    ++t_;
    return current_;
  }

  const Config& current() const override { return current_; }
  bool done() const override { return current_ == goals_; }
  int max_steps() const override { return max_steps_; }
  Json stats() const override {
    const auto c = dist_ ? dist_->counters() : GoalDistances::Counters{};
    return Json{{"steps", t_},
                {"replans", totals_.replans},
                {"replan_failures", totals_.failures},
                {"replan_timeouts", totals_.timeouts},
                {"restarts", totals_.restarts},
                {"fallback_steps", totals_.fallbacks},
                {"search_failures", totals_.search_failures},
                {"goal_tables_hits", c.hits},
                {"goal_tables_misses", c.misses}};
  }

 private:
  struct Obstacles {
    const kernels::HorizonReservationTable* table;
    bool allowed(int32_t from, int32_t to, int k) const { return table->move_allowed(from, to, k); }
  };

  // Plans the next window into draft_ and adopts it when every agent got a path; otherwise the
  // last plan (plan_age_) stays in force.
  void replan(const Budget& budget) {
    ++totals_.replans;
    priorities_.sort(order_);
    auto dist = [&](int agent) {
      return [this, agent](int32_t c) { return dist_->get(agent, c); };
    };
    for (int attempt = 0; attempt <= restarts_; ++attempt) {
      reserved_.clear();
      int failed = -1;
      for (const int a : order_) {
        if (budget.expired()) {
          ++totals_.timeouts;
          return;
        }
        kernels::WindowQuery q;
        q.agent = a;
        q.start = current_[size_t(a)];
        q.goal = goals_[size_t(a)];
        q.horizon = window_;
        q.t = t_;
        q.seed = seed_;
        q.max_expansions = max_expansions_;
        const std::span<int32_t> row(draft_.data() + size_t(a) * width_, width_);
        if (!astar_.plan_window(*grid_, q, dist(a), Obstacles{&reserved_}, row)) {
          ++totals_.search_failures;
          failed = a;
          break;
        }
        reserved_.add(a, row);
      }
      if (failed < 0) {
        plan_.swap(draft_);
        plan_age_ = 0;
        return;
      }
      // Prioritized planning's restart: the agent that found no path goes first.
      if (attempt < restarts_) {
        ++totals_.restarts;
        const auto it = std::find(order_.begin(), order_.end(), failed);
        std::rotate(order_.begin(), it, it + 1);
      }
    }
    ++totals_.failures;
  }

  void pibt_step() {
    ++totals_.fallbacks;
    priorities_.sort(order_);
    std::fill(next_.begin(), next_.end(), kernels::PibtKernel::kUndecided);
    auto d = [&](int i, int32_t c) { return dist_->get(i, c); };
    kernel_->step(current_, next_, order_, d, seed_, t_);
  }

  uint64_t seed_;
  int window_;
  int replan_every_;
  int max_expansions_;
  int restarts_;
  int max_steps_;

  // Run state, between reset() and the end of the run.
  std::shared_ptr<const Grid> grid_;
  Config goals_, current_, next_;
  int t_ = 0;
  std::optional<GoalDistances> dist_;
  std::optional<kernels::PibtKernel> kernel_;
  kernels::PibtPriorities priorities_;
  std::vector<int> order_;
  kernels::SpaceTimeAstar astar_;
  kernels::HorizonReservationTable reserved_;
  size_t width_ = 0;
  std::vector<int32_t> plan_, draft_;  // agent-major, window + 1 cells each
  int plan_age_ = -1;                  // steps of plan_ executed; -1: no plan in force
  struct Totals {
    int64_t replans = 0, failures = 0, timeouts = 0, restarts = 0, fallbacks = 0;
    int64_t search_failures = 0;
  } totals_;
};

}  // namespace

MAPFBENCH_REGISTER(Planner, WindowedPlanner, "windowed",
                   "RHCR-style rolling horizon: windowed prioritized space-time A*, replanned "
                   "every few steps (lifelong baseline)")

}  // namespace mapfbench::baselines
