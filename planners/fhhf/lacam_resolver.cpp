// FHHF stage-4 resolver `lacam` (not in the paper): LaCAM's search (Okumura, AAAI-23) over one
// group inside the horizon window, run by baselines/lacam's LacamSearch in its windowed mode:
// configurations of the group's members up to H steps ahead, the committed agents as space-time
// obstacles, the cheapest H-step window (steps off goal + goal distance at H) as the goal, under
// a node budget and the step's deadline. Where PIBT commits to one greedy rollout and prioritized
// planning to one order, the search backtracks over both, so it solves the corridor and dead-end
// groups they fail.
#include <tbb/enumerable_thread_specific.h>

#include <chrono>
#include <memory>
#include <vector>

#include "baselines/lacam/lacam_search.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/rng.hpp"
#include "planners/fhhf/conflict_resolver.hpp"
#include "planners/fhhf/stage_reserve.hpp"

namespace mapfbench::fhhf {
namespace {

// The FHHF distance oracle seen through the group: agent i of the search is group[i].
class GroupDistances final : public Distances {
 public:
  void bind(DistanceOracle* oracle, std::span<const int> group) {
    oracle_ = oracle;
    group_ = group;
  }
  int32_t get(int agent, int32_t cell) override {
    return oracle_->get(group_[size_t(agent)], cell);
  }
  int num_agents() const override { return int(group_.size()); }

 private:
  DistanceOracle* oracle_ = nullptr;
  std::span<const int> group_;
};

class LacamResolver final : public ConflictResolver {
 public:
  LacamResolver(Params& params, const Context& /*ctx*/) {
    options_.swap = params.get<bool>(
        "swap", true,
        "the swap operation in the search's PIBT steps (as LaCAM2/LaCAM3 run): members meeting "
        "head-on in a corridor pass each other at the next branching cell");
    options_.restart_prob =
        params.get<double>("restart_prob", 0.001,
                           "probability that reaching a known configuration restarts the search "
                           "from the group's current configuration (LaCAM's random restart)",
                           in_range(0.0, 1.0));
    max_nodes_ = params.get<int>(
        "max_nodes", 2000,
        "search iterations per group and step; the best H-step window found by then is used, "
        "and the resolver fails (so first_then tries the next) if none was found. A count, not "
        "a time, so results do not depend on the machine or the thread count",
        at_least(1));
    use_priorities_ = params.get<bool>(
        "fhhf_priorities", true,
        "start the search from FHHF's persistent PIBT priorities (they rise while an agent "
        "waits); false: LaCAM's own, the start distances, the same every step");
    // One PIBT run per expansion: parallel runs would query one agent's distances from several
    // threads, which the distance oracle does not allow.
    options_.pibt_runs = 1;
  }

  bool resolve(const StageContext& ctx, std::span<const int> group,
               const kernels::HorizonReservationTable& committed, PathTable& paths) override {
    Scratch& s = scratch_.local();
    // First call on this thread, or another map (a new grid may reuse a freed one's address:
    // the kernels' arrays must still have its size).
    if (s.instance.grid.get() != ctx.grid || s.cells != ctx.grid->size()) {
      s.cells = ctx.grid->size();
      s.kernels.clear();
      s.kernels.emplace_back(*ctx.grid);
      // Not owned: the search only reads the grid, which outlives every step.
      s.instance.grid = std::shared_ptr<const Grid>(std::shared_ptr<const Grid>(), ctx.grid);
    }
    const int m = int(group.size());
    s.instance.starts.resize(size_t(m));
    s.priority.resize(size_t(m));
    s.instance.goals.resize(size_t(m));
    for (int i = 0; i < m; ++i) {
      s.instance.starts[size_t(i)] = ctx.current[size_t(group[size_t(i)])];
      s.instance.goals[size_t(i)] = ctx.goals[size_t(group[size_t(i)])];
      s.priority[size_t(i)] = ctx.priority[size_t(group[size_t(i)])];
    }
    s.dist.bind(ctx.dist, group);
    baselines::LacamWindow window;
    window.depth = ctx.horizon;
    window.obstacles = &committed;
    window.dist = &s.dist;
    window.kernels = s.kernels;
    if (use_priorities_) window.priority = s.priority;
    // Keyed by the step and the group's first member: the same group at the same step searches
    // the same way, whichever thread resolves it.
    const uint64_t seed =
        counter_hash(ctx.seed, uint64_t(group[0]), uint64_t(ctx.t), RngPurpose::lacam, 7);
    baselines::LacamSearch search(s.instance, options_, seed, window);
    Observer quiet;
    // The node budget decides the result; the step's deadline (when there is one) only cuts the
    // search short, keeping the best window found by then.
    // It stops the stage reserve before that deadline: the one-step fallback that follows a
    // failed group must still fit in the step.
    Budget budget = ctx.budget != nullptr ? *ctx.budget : Budget::unlimited();
    budget.with_max_nodes(max_nodes_);
    if (const auto d = budget.deadline(); d && budget.has_step_time_limit())
      budget.with_deadline(
          *d - std::chrono::duration_cast<Clock::duration>(
                   std::chrono::duration<double, std::milli>(stage_reserve_ms(budget))));
    const PlanResult r = search.run(budget, quiet);
    if (r.status != Status::solved) return false;
    for (int i = 0; i < m; ++i) {
      auto row = paths.row(group[size_t(i)]);
      for (int k = 0; k <= ctx.horizon; ++k) row[size_t(k)] = r.solution[size_t(k)][size_t(i)];
    }
    return true;
  }

 private:
  struct Scratch {
    std::vector<kernels::PibtKernel> kernels;  // grid-sized: made once per thread and map
    int32_t cells = 0;                         // the size of the kernels' grid
    Instance instance;                         // the group: current cells and goals
    GroupDistances dist;
    std::vector<double> priority;  // FHHF's, by member
  };
  bool use_priorities_ = true;
  baselines::LacamOptions options_;
  int max_nodes_ = 2000;
  tbb::enumerable_thread_specific<Scratch> scratch_;
};

}  // namespace

MAPFBENCH_REGISTER(ConflictResolver, LacamResolver, "lacam",
                   "LaCAM's search over the group for H steps, committed agents as obstacles; "
                   "the cheapest window within a node budget")

}  // namespace mapfbench::fhhf
