// FHHF refinement stage `window_lns`: large neighbourhood search over the joint H-step plan
// (after Li et al., "MAPF-LNS2" / "Anytime Multi-Agent Path Finding via LNS", here inside the
// planning window). Each iteration takes a delayed agent and the agents whose plans lie on its
// unobstructed way, replans them one by one with the kernels' space-time window A* around all
// the others, and keeps the new plans only when their summed window cost drops.
//
// Window cost of a plan: one per step except waiting on the goal, plus the goal distance of the
// cell at offset H (exactly what the window A* minimises). A new set of plans is kept when its
// summed window cost drops, every agent of the set that got closer to its goal still does, and no
// departure from a goal outweighs the gain: an agent resting on its goal whose plan leaves it is
// charged the time it has rested there, because leaving resets its arrival (measured: such
// departures were 40 % of fhhf's delay on the crowded warehouse). The progress rule is FHHF's
// own (a group must get closer): without it the refiner put agents that the congestion module had
// released back on their goals, step after step, in front of the agents they had been released
// for, until the step limit. The summed window cost of the joint plan never rises.
// Deterministic: iterations and node caps are counted, the choices come from counter_hash(seed, t,
// iteration); the deadline only cuts a step short (and is reported), early enough that the
// step still ends within its time limit (stage_reserve.hpp).
#include <algorithm>
#include <chrono>
#include <vector>

#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "mapfbench/kernels/space_time_astar.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/rng.hpp"
#include "planners/fhhf/plan_refiner.hpp"
#include "planners/fhhf/spacetime_obstacles.hpp"
#include "planners/fhhf/stage_reserve.hpp"

namespace mapfbench::fhhf {
namespace {

class WindowLns final : public PlanRefiner {
 public:
  WindowLns(Params& params, const Context& /*ctx*/)
      : iterations_(params.get<int>("iterations", 32,
                                    "neighbourhoods tried per step (the deterministic budget)",
                                    at_least(0))),
        neighborhood_(params.get<int>("neighborhood", 6,
                                      "agents replanned together in one iteration", at_least(1))),
        max_expansions_(params.get<int>("max_expansions", 2000,
                                        "node cap of each window search; beyond it the "
                                        "iteration is abandoned",
                                        at_least(1))) {}

  void begin_run(int agents, int horizon) override {
    table_.reset(horizon, size_t(agents));
    cost_.assign(size_t(agents), 0);
    leave_.assign(size_t(agents), 0);
    delay_.assign(size_t(agents), 0);
    in_set_.assign(size_t(agents), 0);
    resting_since_.assign(size_t(agents), -1);
    saved_.assign(size_t(neighborhood_) * size_t(horizon + 1), 0);
    totals_ = Totals{};
  }

  void refine(const StageContext& ctx, PathTable& paths, const Budget& budget) override {
    const auto t0 = Clock::now();
    ++totals_.calls;
    const int n = paths.agents();
    table_.clear();
    for (int a = 0; a < n; ++a) {
      int& since = resting_since_[size_t(a)];
      if (ctx.current[size_t(a)] != ctx.goals[size_t(a)])
        since = -1;
      else if (since < 0)
        since = ctx.t;
    }
    int64_t delayed = 0;
    for (int a = 0; a < n; ++a) {
      table_.add(a, paths.row(a));
      cost_[size_t(a)] = window_cost(ctx, a, paths.row(a));
      leave_[size_t(a)] = leave_cost(ctx, a, paths.row(a));
      delay_[size_t(a)] =
          cost_[size_t(a)] + leave_[size_t(a)] - ctx.dist->get(a, ctx.current[size_t(a)]);
      delayed += delay_[size_t(a)];
    }
    // Under a step time limit it stops early enough that the step still ends in time: before an
    // iteration that, as slow as the slowest one so far, would eat into the stage reserve.
    double slowest_ms = 0;
    auto it_start = Clock::now();
    for (int it = 0; it < iterations_ && delayed > 0; ++it) {
      const auto now = Clock::now();
      if (it > 0)
        slowest_ms =
            std::max(slowest_ms, std::chrono::duration<double, std::milli>(now - it_start).count());
      it_start = now;
      if (stage_should_stop(budget, slowest_ms)) {
        ++totals_.deadline_hits;
        break;
      }
      ++totals_.iterations;
      const uint64_t r =
          counter_hash(ctx.seed, 0, uint64_t(ctx.t), RngPurpose::refine, uint64_t(it));
      const int seed_agent = pick_delayed(r % uint64_t(delayed));
      collect_neighbourhood(ctx, seed_agent, r);
      delayed -= try_replan(ctx, paths);
    }
    totals_.ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  }

  Json stats() const override {
    Json j = Json::object();
    j["calls"] = totals_.calls;
    j["iterations"] = totals_.iterations;
    j["improved"] = totals_.improved;
    j["window_cost_gain"] = totals_.gain;
    j["departure_charge_gain"] = totals_.leave_gain;
    j["abandoned"] = totals_.abandoned;
    j["deadline_hits"] = totals_.deadline_hits;
    j["ms_mean"] = totals_.ms / double(std::max<int64_t>(1, totals_.calls));
    return j;
  }

 private:
  static int64_t window_cost(const StageContext& ctx, int a, std::span<const int32_t> row) {
    const int32_t g = ctx.goals[size_t(a)];
    int64_t c = 0;
    for (int k = 0; k < ctx.horizon; ++k)
      if (!(row[size_t(k)] == g && row[size_t(k + 1)] == g)) ++c;
    return c + ctx.dist->get(a, row[size_t(ctx.horizon)]);
  }

  static bool progresses(const StageContext& ctx, int a, std::span<const int32_t> row) {
    const int32_t end = ctx.dist->get(a, row[size_t(ctx.horizon)]);
    return end == 0 || end < ctx.dist->get(a, row[0]);
  }

  // Whether every agent of set_ whose saved plan got it closer to its goal (or home) still does:
  // the stages before require that progress of every group, and a refiner that trades it for
  // window cost can stall the run (see the file comment).
  bool keeps_progress(const StageContext& ctx, const PathTable& paths, size_t w) const {
    for (size_t i = 0; i < set_.size(); ++i) {
      const std::span<const int32_t> old(saved_.data() + i * w, w);
      if (progresses(ctx, set_[i], old) && !progresses(ctx, set_[i], paths.row(set_[i])))
        return false;
    }
    return true;
  }

  // The rest time lost if `row` takes the agent off the goal it rests on (0 otherwise).
  int64_t leave_cost(const StageContext& ctx, int a, std::span<const int32_t> row) const {
    const int since = resting_since_[size_t(a)];
    if (since < 0) return 0;
    const int32_t g = ctx.goals[size_t(a)];
    for (int k = 1; k <= ctx.horizon; ++k)
      if (row[size_t(k)] != g) return ctx.t - since;
    return 0;
  }

  // The agent whose delay interval contains `x` (agents in id order): a pick weighted by delay.
  int pick_delayed(uint64_t x) const {
    int64_t acc = 0;
    for (size_t a = 0; a < delay_.size(); ++a) {
      acc += delay_[a];
      if (uint64_t(acc) > x) return int(a);
    }
    return int(delay_.size()) - 1;
  }

  // The seed agent, then the agents holding the cells of its unobstructed greedy way (at the
  // offset it would pass, or one before: the blockers and the ones it would swap with), in
  // offset order, up to the neighbourhood size. For an agent on its goal the way is to stay.
  void collect_neighbourhood(const StageContext& ctx, int seed_agent, uint64_t r) {
    set_.clear();
    set_.push_back(seed_agent);
    in_set_[size_t(seed_agent)] = 1;
    auto h = [&](int32_t c) { return ctx.dist->get(seed_agent, c); };
    int32_t c = ctx.current[size_t(seed_agent)];
    for (int k = 1; k <= ctx.horizon && int(set_.size()) < neighborhood_; ++k) {
      int32_t best = c;
      for (int32_t nb : ctx.grid->neighbors(c))
        if (h(nb) < h(best)) best = nb;
      c = best;
      for (int dk : {0, -1}) {
        const int32_t o = table_.occupant(c, k + dk);
        if (o != kernels::kNoAgent && !in_set_[size_t(o)] && int(set_.size()) < neighborhood_) {
          set_.push_back(o);
          in_set_[size_t(o)] = 1;
        }
      }
    }
    for (int a : set_) in_set_[size_t(a)] = 0;
    // The seed agent is replanned first (it is the one to improve), the others in random order.
    SplitMix64 rng(r);
    for (size_t i = set_.size(); i > 2; --i) std::swap(set_[i - 1], set_[1 + rng.next() % (i - 1)]);
  }

  // Replans set_ in order around everyone else; keeps the result if set_'s summed window cost
  // drops and its cost with departures charged does not rise, else restores the old plans.
  // Returns the drop of the latter (0 when restored).
  int64_t try_replan(const StageContext& ctx, PathTable& paths) {
    const size_t w = size_t(ctx.horizon) + 1;
    int64_t before = 0, before_leave = 0;
    for (size_t i = 0; i < set_.size(); ++i) {
      const int a = set_[i];
      const auto row = paths.row(a);
      std::copy(row.begin(), row.end(), saved_.begin() + std::ptrdiff_t(i * w));
      before += cost_[size_t(a)];
      before_leave += leave_[size_t(a)];
      table_.remove(a, row);
    }
    const SpaceTimeObstacles obstacles(&table_);
    size_t planned = 0;
    int64_t after = 0, after_leave = 0;
    for (; planned < set_.size(); ++planned) {
      const int a = set_[planned];
      kernels::WindowQuery q;
      q.agent = a;
      q.start = ctx.current[size_t(a)];
      q.goal = ctx.goals[size_t(a)];
      q.horizon = ctx.horizon;
      q.t = ctx.t;
      q.seed = ctx.seed;
      q.max_expansions = max_expansions_;
      auto h = [&](int32_t cell) { return ctx.dist->get(a, cell); };
      if (!astar_.plan_window(*ctx.grid, q, h, obstacles, paths.row(a))) break;
      table_.add(a, paths.row(a));
      after += window_cost(ctx, a, paths.row(a));
      after_leave += leave_cost(ctx, a, paths.row(a));
    }
    const bool complete = planned == set_.size();
    const bool better = after < before && after + after_leave <= before + before_leave &&
                        keeps_progress(ctx, paths, w);
    if (complete && better) {
      for (int a : set_) {
        const int64_t c = window_cost(ctx, a, paths.row(a));
        const int64_t l = leave_cost(ctx, a, paths.row(a));
        delay_[size_t(a)] -= cost_[size_t(a)] + leave_[size_t(a)] - c - l;
        cost_[size_t(a)] = c;
        leave_[size_t(a)] = l;
      }
      ++totals_.improved;
      totals_.gain += before - after;
      totals_.leave_gain += before_leave - after_leave;
      return before + before_leave - after - after_leave;
    }
    if (!complete) ++totals_.abandoned;
    for (size_t i = 0; i < planned; ++i) table_.remove(set_[i], paths.row(set_[i]));
    for (size_t i = 0; i < set_.size(); ++i) {
      const auto row = paths.row(set_[i]);
      std::copy(saved_.begin() + std::ptrdiff_t(i * w),
                saved_.begin() + std::ptrdiff_t((i + 1) * w), row.begin());
      table_.add(set_[i], row);
    }
    return 0;
  }

  int iterations_;
  int neighborhood_;
  int max_expansions_;
  kernels::SpaceTimeAstar astar_;
  kernels::HorizonReservationTable table_;  // every agent's current plan
  // Window cost, departure charge, and their sum's excess over the goal distance (the pick weight).
  std::vector<int64_t> cost_, leave_, delay_;
  std::vector<uint8_t> in_set_;
  std::vector<int> resting_since_;  // the step since which an agent is on its goal, or -1
  std::vector<int> set_;
  std::vector<int32_t> saved_;  // set_'s plans before the iteration
  struct Totals {
    int64_t calls = 0, iterations = 0, improved = 0, gain = 0, leave_gain = 0, abandoned = 0,
            deadline_hits = 0;
    double ms = 0;
  } totals_;
};

}  // namespace

MAPFBENCH_REGISTER(PlanRefiner, WindowLns, "window_lns",
                   "windowed LNS: delayed agents and their blockers replanned with space-time "
                   "A*, kept when the window cost drops")

}  // namespace mapfbench::fhhf
