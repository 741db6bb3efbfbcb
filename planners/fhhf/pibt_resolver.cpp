// The paper's conflict resolver (FHHF stage 4): PIBT (Okumura et al., AIJ 2022) adapted to a
// group and a horizon: H successive one-step PIBT calls over the group members only, with the
// committed agents as space-time obstacles (PibtKernel's `allowed` hook), and PIBT's priority
// rule (kernels::PibtPriorities) applied inside the horizon.
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "mapfbench/kernels/pibt_kernel.hpp"
#include "mapfbench/kernels/pibt_priorities.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/rng.hpp"
#include "planners/fhhf/conflict_resolver.hpp"

namespace mapfbench::fhhf {
namespace {

class PibtResolver final : public ConflictResolver {
 public:
  PibtResolver(Params& params, const Context& /*ctx*/)
      : attempts_(params.get<int>(
            "attempts", 3,
            "priority orders tried when the first plan is not perfect; the plan that leaves the "
            "group closest to its goals wins",
            at_least(1))),
        lookahead_(params.get<int>(
            "lookahead", 8,
            "extra rollout steps beyond H used only to score the attempts (sees past dead ends)",
            at_least(0))),
        swap_(params.get<bool>(
            "swap", false,
            "the swap operation in the group's PIBT, so members meeting head-on in a one-wide "
            "corridor pass each other at the next branching cell (fewer fallbacks there; off "
            "in the paper's configuration)")) {}

  bool resolve(const StageContext& ctx, std::span<const int> group,
               const kernels::HorizonReservationTable& committed, PathTable& paths) override {
    Scratch& s = scratch_.local();
    if (!s.kernel) s.kernel.emplace(*ctx.grid);
    const int m = int(group.size());
    const int steps = ctx.horizon + lookahead_;
    const size_t width = size_t(ctx.horizon + 1);
    s.plan.resize(size_t(m) * width);
    s.best.resize(size_t(m) * width);
    // The best any rollout can do: every member `steps` closer (or on its goal).
    int64_t bound = 0;
    for (int a : group) bound += std::max(0, ctx.dist->get(a, ctx.current[size_t(a)]) - steps);
    int64_t best = -1;
    for (int attempt = 0; attempt < attempts_ && best != bound; ++attempt) {
      if (attempt > 0 && out_of_time(ctx)) break;
      const int64_t score = plan_once(ctx, group, committed, attempt, steps, s);
      if (score >= 0 && (best < 0 || score < best)) {
        best = score;
        std::swap(s.plan, s.best);
      }
    }
    if (best < 0) return false;
    for (int i = 0; i < m; ++i) {
      auto row = paths.row(group[size_t(i)]);
      std::copy_n(s.best.begin() + std::ptrdiff_t(size_t(i) * width), width, row.begin());
    }
    return true;
  }

 private:
  // Under a step time limit only (without one nothing reads the clock): less is left of the
  // step than a quarter of the limit. A giant group's rollouts (900 members at 10,000 agents)
  // cost more than a whole step; cut, the group counts as failed and the step goes to the
  // fallback, or the best attempt so far is kept.
  static bool out_of_time(const StageContext& ctx) {
    return ctx.budget != nullptr && ctx.budget->has_step_time_limit() &&
           ctx.budget->remaining_ms() < 0.25 * ctx.budget->step_time_limit_ms();
  }

  struct Obstacles {
    const kernels::HorizonReservationTable* table;
    int k;  // arrival offset of this kernel step
    bool allowed(int /*agent*/, int32_t from, int32_t to) const {
      return table->move_allowed(from, to, k);
    }
  };
  struct Scratch {
    std::optional<kernels::PibtKernel> kernel;
    std::vector<int32_t> plan, best;  // member-major, H + 1 cells each
    Config from, to;
    Config goals;                  // by member index, for the swap operation
    kernels::PibtPriorities prio;  // by member index
    std::vector<int> order;
  };
  // s.order by decreasing priority, ties to the lower member index: what a stable sort of
  // 0, 1, ..., m - 1 gives (PibtPriorities::sort), by insertion from the previous step's order,
  // which the priorities change little (a stable sort allocated its buffer every step). Large
  // groups keep the stable sort (insertion is quadratic in the worst case).
  static void sort_members(Scratch& s, bool fresh) {
    const int m = int(s.order.size());
    if (fresh || m > kInsertionSortMax)
      for (int i = 0; i < m; ++i) s.order[size_t(i)] = i;
    if (m > kInsertionSortMax) {
      s.prio.sort(s.order);
      return;
    }
    const std::span<const double> p = s.prio.values();
    for (int i = 1; i < m; ++i) {
      const int x = s.order[size_t(i)];
      int j = i;
      for (; j > 0; --j) {
        const int y = s.order[size_t(j - 1)];
        if (p[size_t(y)] > p[size_t(x)] || (p[size_t(y)] == p[size_t(x)] && y < x)) break;
        s.order[size_t(j)] = y;
      }
      s.order[size_t(j)] = x;
    }
  }

  // One PIBT rollout of `steps` >= H steps, the first H into s.plan; returns the members'
  // summed goal distance at its end, or -1 if some step within H could not be completed
  // (beyond H the committed agents are not known, so the rollout ignores them). Attempt 0 uses the
  // planner's priorities, attempt 1 reverses them, later ones draw hashed orders: a dead end
  // entered by the higher-priority agent (PIBT's known livelock) is left by trying the other order.
  int64_t plan_once(const StageContext& ctx, std::span<const int> group,
                    const kernels::HorizonReservationTable& committed, int attempt, int steps,
                    Scratch& s) const {
    const int m = int(group.size());
    const size_t width = size_t(ctx.horizon + 1);
    s.from.resize(size_t(m));
    s.to.resize(size_t(m));
    s.prio.resize(m);
    s.order.resize(size_t(m));
    s.goals.resize(size_t(m));
    for (int i = 0; i < m; ++i) {
      const int a = group[size_t(i)];
      s.from[size_t(i)] = ctx.current[size_t(a)];
      s.goals[size_t(i)] = ctx.goals[size_t(a)];
      const double p = ctx.priority[size_t(a)];
      s.prio.set(i, attempt == 0 ? p
                    : attempt == 1
                        ? -p
                        : hash_to_unit(counter_hash(ctx.seed, uint64_t(a), uint64_t(ctx.t),
                                                    RngPurpose::priority, uint64_t(attempt))));
      s.plan[size_t(i) * width] = s.from[size_t(i)];
    }
    if (swap_) {
      s.kernel->set_swap(s.goals);
    } else {
      s.kernel->set_swap({});
    }
    auto dist = [&](int i, int32_t c) { return ctx.dist->get(group[size_t(i)], c); };
    for (int k = 0; k < steps; ++k) {
      if (out_of_time(ctx)) return -1;
      sort_members(s, k == 0);
      std::fill(s.to.begin(), s.to.end(), kernels::PibtKernel::kUndecided);
      const Obstacles obstacles{&committed, k + 1};
      if (!s.kernel->step(s.from, s.to, s.order, dist, ctx.seed, ctx.t + k, obstacles)) return -1;
      for (int i = 0; i < m; ++i) {
        const int a = group[size_t(i)];
        if (k < ctx.horizon) s.plan[size_t(i) * width + size_t(k + 1)] = s.to[size_t(i)];
        s.prio.advance(i, s.to[size_t(i)] == ctx.goals[size_t(a)]);
      }
      std::swap(s.from, s.to);
    }
    int64_t score = 0;
    for (int i = 0; i < m; ++i) score += dist(i, s.from[size_t(i)]);
    return score;
  }

  static constexpr int kInsertionSortMax = 128;
  int attempts_;
  int lookahead_;
  bool swap_;
  tbb::enumerable_thread_specific<Scratch> scratch_;
};

}  // namespace

MAPFBENCH_REGISTER(ConflictResolver, PibtResolver, "pibt",
                   "PIBT over the group for H steps, committed agents as obstacles (the paper's)")

}  // namespace mapfbench::fhhf
