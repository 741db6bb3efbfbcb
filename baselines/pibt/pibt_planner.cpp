// The `pibt` baseline: PIBT (Okumura et al., AIJ 2022) run step by step until every agent is at
// its goal or the step limit. Priorities grow by one per step away from the goal and drop back
// to their fractional tie-breaker on arrival, so agents that waited longest win conflicts.
#include <algorithm>
#include <numeric>

#include "baselines/pibt/pibt_kernel.hpp"
#include "mapfbench/distance_table.hpp"
#include "mapfbench/planner.hpp"

namespace mapfbench::baselines {
namespace {

class PibtPlanner final : public Planner {
 public:
  PibtPlanner(Params& params, const Context& ctx)
      : seed_(ctx.seed),
        max_steps_(
            params.get<int>("max_steps", 100000, "step limit before giving up", at_least(1))),
        swap_(params.get<bool>("swap", false,
                               "the swap operation of Engineering LaCAM* (AAMAS-24): agents "
                               "meeting head-on in a corridor pass at the next branching cell "
                               "(classic PIBT, off, can livelock there)")) {}

  Capabilities capabilities() const override { return {}; }

  PlanResult solve(const Instance& instance, const Budget& budget, Observer& obs) override {
    PlanResult result;
    const int n = instance.num_agents();
    DistanceTable dist(*instance.grid, instance.goals);
    PibtKernel kernel(*instance.grid);
    if (swap_) kernel.set_swap(instance.goals);
    auto d = [&](int i, int32_t c) { return dist.get(i, c); };

    // Initial priority: a hashed fraction in [0, 1), the tie-breaker that persists.
    std::vector<double> priority(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      priority[size_t(i)] = hash_to_unit(counter_hash(seed_, uint64_t(i), 0, RngPurpose::priority));
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);

    Solution& sol = result.solution;
    sol.push_back(instance.starts);
    Config to(static_cast<size_t>(n));
    const int limit = std::min(max_steps_, budget.max_steps());
    for (int t = 0;; ++t) {
      const Config& cur = sol.back();
      if (cur == instance.goals) {
        result.status = Status::solved;
        obs.improved(0);  // marks the first (and only) solution; SOC is computed by the harness
        break;
      }
      if (t >= limit) {
        result.status = Status::failed;
        result.message = "step limit " + std::to_string(limit) + " reached";
        break;
      }
      if (budget.expired()) {
        result.status = Status::timeout;
        result.message = "time limit reached after " + std::to_string(t) + " steps";
        break;
      }
      for (int i = 0; i < n; ++i) {
        double& p = priority[size_t(i)];
        if (cur[size_t(i)] == instance.goals[size_t(i)])
          p -= std::floor(p);
        else
          p += 1.0;
      }
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return priority[size_t(a)] > priority[size_t(b)]; });
      std::fill(to.begin(), to.end(), PibtKernel::kUndecided);
      kernel.step(cur, to, order, d, seed_, t);
      sol.push_back(to);
    }
    result.stats["steps"] = int(sol.size()) - 1;
    return result;
  }

 private:
  uint64_t seed_;
  int max_steps_;
  bool swap_;
};

}  // namespace

MAPFBENCH_REGISTER(Planner, PibtPlanner, "pibt",
                   "PIBT (Okumura et al., AIJ 2022) run step by step to completion")

}  // namespace mapfbench::baselines
