// FHHF, the online planner of Li, Zanardi, Zardini, "Multi-Agent Path Finding via Finite-Horizon
// Hierarchical Factorization": at every timestep (1) individual H-step plans in parallel, (2)
// conflict detection, conflict-free agents committed and the rest replanned around them,
// (3) grouping, (4) group replanning in parallel, (5) congestion resolution, (6) merge and
// execute the first step. Every stage is a registered component chosen by name.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "mapfbench/kernels/pibt_kernel.hpp"
#include "mapfbench/kernels/pibt_priorities.hpp"
#include "mapfbench/online_planner.hpp"
#include "mapfbench/validator.hpp"
#include "planners/fhhf/conflict_detector.hpp"
#include "planners/fhhf/conflict_resolver.hpp"
#include "planners/fhhf/congestion_module.hpp"
#include "planners/fhhf/distance_oracle.hpp"
#include "planners/fhhf/grouper.hpp"
#include "planners/fhhf/individual_planner.hpp"
#include "planners/fhhf/plan_guide.hpp"
#include "planners/fhhf/plan_refiner.hpp"

namespace mapfbench::fhhf {

class FhhfPlanner final : public OnlinePlanner {
 public:
  FhhfPlanner(Params& params, const Context& ctx);

  Capabilities capabilities() const override;
  void reset(const Instance& instance) override;
  const Config& step(const Budget& budget) override;
  const Config& current() const override { return current_; }
  bool done() const override { return current_ == goals_; }
  // Lifelong MAPF (fhhf_goals.cpp): new goals between steps.
  void set_goals(std::span<const int32_t> goals) override;
  Json stats() const override;
  int max_steps() const override { return max_steps_; }

  int horizon() const { return full_horizon_; }  // the configured H (horizon_ ramps up to it)

 private:
  enum Stage { kIndividual, kDetect, kGroup, kResolve, kCongestion, kRefine, kMerge, kNumStages };
  // Why a step ends in one PIBT step (finish_step).
  enum Shortcut { kHeld, kDense, kDenseSkip, kLate };

  StageContext context();
  // The stages of one step, in the paper's order.
  bool watch_progress(const Budget& budget);  // before ①: a stalled run to the fallback
  // Stages ①, ②, ④ and ⑤ stop early under a per-step time limit (see late()); they return
  // false when they did (⑤ also when the congestion module gave up: `cut_` tells which).
  bool plan_individually(const StageContext& ctx, const Budget& budget);        // ①
  bool commit_conflict_free(const StageContext& ctx, const Budget& budget);     // ②
  bool replan_around_committed(const StageContext& ctx, const Budget& budget);  // ②, one round
  void group_conflicting(const StageContext& ctx);                              // ③
  bool resolve_groups(const StageContext& ctx, const Budget& budget);           // ④
  bool relieve_congestion(const StageContext& ctx, const Budget& budget);       // ⑤
  void refine_plans(const StageContext& ctx, const Budget& budget);  // after ⑤ (not the paper's)
  bool follow_guide(const StageContext& ctx, const Budget& budget);  // before ① (not the paper's)
  void offer_window(const StageContext& ctx, const Budget& budget);  // before ⑥: to the guide
  void execute_first_step(bool fallback);                            // ⑥
  const Config& finish_step(Clock::time_point t0, std::array<double, kNumStages>& ms, Shortcut why);
  bool late(const Budget& budget) const;
  // late(), checked from inside a parallel stage per chunk of agents or groups: once it was
  // true the chunks left skip their work. Always false without a step time limit.
  bool cut(const Budget& budget, std::atomic<bool>& flag) const;
  bool pibt_around_committed();
  void record_stage_times(const std::array<double, kNumStages>& ms);
  // The horizon ramp (ramp_horizon > 0): the horizon of step t, and the per-step buffers
  // re-sized to it (stages 1-5 see it as ctx.horizon).
  int ramp_step_horizon(int t) const;
  void set_step_horizon(int h);

  void commit(int agent);
  void rebuild_committed();
  bool fits_committed(std::span<const int> group) const;
  bool progresses(const StageContext& ctx, int agent, std::span<const int32_t> path) const;
  bool solve_group(const StageContext& ctx, std::span<const int> group, bool require_progress);
  bool resolve_failed_group(const StageContext& ctx, std::vector<int>& group);
  void fallback_step();
  bool pibt_step();
  bool merge_first_step();
  // The rescue (fhhf_rescue.cpp, not in the paper): LaCAM from the current configuration once
  // the livelock guard has fired `rescue_after` times; its plan is then executed step by step.
  bool rescue(const Budget& budget);
  const Config& rescue_step(Clock::time_point t0, std::array<double, kNumStages>& ms);

  // Parameters and components.
  uint64_t seed_;
  int horizon_;       // this step's horizon: full_horizon_, or less while it ramps up
  int full_horizon_;  // the `horizon` parameter
  int ramp_horizon_;  // 0: every step plans full_horizon_ steps (the paper)
  int max_steps_;
  int replan_rounds_;
  bool stall_is_failure_;
  bool protect_goals_;
  bool fallback_swap_;
  int fallback_hold_;
  int dense_agents_;
  int dense_recheck_;
  int stall_steps_;
  int landmarks_;
  int rescue_after_;  // livelock-guard firings before the LaCAM rescue (0: never)
  std::unique_ptr<IndividualPlanner> individual_;
  std::unique_ptr<IndividualPlanner> replanner_;  // stage-2 replanning around committed agents
  std::unique_ptr<ConflictDetector> detector_;
  std::unique_ptr<Grouper> grouper_;
  std::unique_ptr<ConflictResolver> resolver_;
  std::unique_ptr<CongestionModule> congestion_;
  std::unique_ptr<PlanRefiner> refiner_;  // `none` in the paper's configuration
  std::unique_ptr<PlanGuide> guide_;      // `none` in the paper's configuration

  // Run state, between reset() and the end of the run.
  std::shared_ptr<const Grid> grid_;
  Config goals_;
  Config current_;
  Config next_;
  int t_ = 0;
  int hold_ = 0;        // steps the fallback keeps control for
  int dense_skip_ = 0;  // steps left that skip the stages after a dense one (dense_recheck)
  int64_t best_distance_sum_ = 0;        // lowest sum of goal distances so far (watch_progress)
  int stalled_ = 0;                      // steps since it was reached
  bool dense_ = false;                   // this step's conflicts percolated (stage ②)
  bool cut_ = false;                     // a stage of this step stopped at the time limit
  const Budget* step_budget_ = nullptr;  // the budget of the step running (fallback_step)
  // Share of the step time limit below which the fallback estimates unknown distances.
  static constexpr double kEstimateReserve = 0.1;
  static constexpr size_t kExactShare = 16;  // 1 / share of the agents with exact distances
  // Agents first in priority order that get exact distances even past the step's deadline
  // (the rest of the exact share only before it).
  static constexpr size_t kAlwaysExact = 8;
  std::vector<uint8_t> exact_;  // fallback_step: 2 always exact, 1 exact before the deadline
  // fallback_step: each agent's distances at its neighbours and its cell (kFanout slots, in
  // the grid's neighbour order, its own cell last), looked up in parallel before the PIBT step.
  static constexpr size_t kFanout = 5;
  static constexpr int32_t kNotLookedUp = -2;  // an agent's last slot: its step was fixed
  std::vector<int32_t> fan_dist_;
  double pibt_step_ms_ = -1;  // recent cost of one PIBT step over everyone (only read by late())
  double fallback_cost_ms_ = -1;  // the last fallback_step's fixed cost (see there)
  std::optional<DistanceOracle> dist_;
  std::optional<kernels::PibtKernel> kernel_;  // the fallback's, see fallback_kernel()
  kernels::PibtKernel& fallback_kernel();      // built at the first fallback step
  std::optional<TransitionChecker> checker_;
  kernels::PibtPriorities priorities_;

  // Per-step buffers, reused.
  PathTable paths_;
  kernels::HorizonReservationTable committed_table_;
  std::vector<uint8_t> committed_;
  ConflictSet conflicts_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> all_, remaining_, replanned_;
  std::vector<uint8_t> replan_ok_;
  GroupList groups_;
  std::vector<uint8_t> group_ok_;
  std::vector<int> failed_group_;
  std::vector<int> order_;
  std::vector<int32_t> goal_dist_;  // watch_progress: each agent's distance where it stands
  // The rescue's plan (its first configuration is where it started) and the next one to
  // execute; due: the guard has fired often enough; tried: at most one search per run, and
  // none once goals have changed (lifelong runs).
  std::vector<Config> rescue_plan_;
  size_t rescue_next_ = 0;
  bool rescue_due_ = false;
  bool rescue_tried_ = false;

  // Statistics since reset().
  struct Totals {
    int64_t steps = 0;
    int64_t finalized_stage1 = 0;  // conflict-free after individual planning
    int64_t finalized_stage2 = 0;  // conflict-free after individual planning + replanning
    int64_t groups = 0;
    int max_groups = 0;
    int64_t largest_group_sum = 0;
    int largest_group_max = 0;
    int64_t congestion_events = 0;  // failed groups handed to the congestion module
    int64_t congestion_rounds = 0;
    int64_t commit_conflicts = 0;     // solved groups that clashed with an earlier group
    int64_t fallbacks = 0;            // steps the stages gave up, taken by the PIBT fallback
    int64_t held_steps = 0;           // steps after those that it kept control (fallback_hold)
    int64_t stall_fallbacks = 0;      // times the livelock guard handed control to it
    int64_t dense_steps = 0;          // steps whose conflicts percolated (dense_agents)
    int64_t dense_unconstrained = 0;  // of those, PIBT without the committed agents' steps
    int64_t dense_skipped = 0;        // steps after them without stages (dense_recheck)
    int64_t deadline_fallbacks = 0;   // steps cut short by the per-step time limit (late())
    int64_t fallback_estimates = 0;   // fallback distances estimated to end a step in time
    int64_t guided_steps = 0;         // steps whose window the guide gave (stages ①-⑤ skipped)
    int64_t rescue_searches = 0;      // LaCAM rescues started (at most one per run)
    int64_t rescue_steps = 0;         // steps executed from a rescue's plan
    std::array<double, kNumStages> stage_ms{};
    std::array<double, kNumStages> stage_ms_max{};
  } totals_;
};

}  // namespace mapfbench::fhhf
