// FHHF (Li, Zanardi, Zardini, "MAPF via Finite-Horizon Hierarchical Factorization"): the
// per-timestep pipeline of stages 1-6 over swappable components, parallel with TBB.
//
// Determinism: every parallel stage writes only its own agent's or group's slots, and every
// merge runs in a fixed order (agent id, group order), so a seed gives the same solution for
// any thread count. Distance queries for one agent come from one thread at a time, because each
// parallel loop is over agents or over disjoint groups.
#include "planners/fhhf/fhhf_planner.hpp"

#include <tbb/blocked_range.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>

#include "mapfbench/parallel.hpp"
#include "mapfbench/registry.hpp"

namespace mapfbench::fhhf {
namespace {

template <class I>
std::unique_ptr<I> make_component(Params& params, const Context& ctx, const std::string& def,
                                  const std::string& doc, const char* role = I::kRole) {
  const std::string name = params.component(role, def, doc);
  Params child = params.child(role);
  return Registry<I>::instance().create(name, child, ctx);
}

// A parallel loop over chunks of `range`; a range of one chunk (at most its grain) runs on the
// calling thread: a TBB dispatch costs about a microsecond, as much as a whole stage of the
// smallest instances. The same chunks either way, each writing only its own slots, so the
// result does not depend on it.
template <class Body>
void for_chunks(const tbb::blocked_range<int>& range, const Body& body) {
  if (range.empty()) return;
  if (!range.is_divisible()) {
    body(range);
    return;
  }
  mapfbench::parallel_for(range, body);
}

double ms_since(Clock::time_point& t0) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t0).count();
  t0 = now;
  return ms;
}

}  // namespace

FhhfPlanner::FhhfPlanner(Params& params, const Context& ctx)
    : seed_(ctx.seed),
      horizon_(params.get<int>("horizon", 10, "planning horizon H (timesteps)", at_least(1))),
      full_horizon_(horizon_),
      ramp_horizon_(params.get<int>(
          "ramp_horizon", 1,
          "horizon of the first step, doubled every step up to `horizon` (0: every step plans "
          "`horizon` steps, as the paper and its configs). The first action then costs a short "
          "plan instead of H steps for every agent (TNBE); the refiner is skipped while the "
          "horizon is short",
          at_least(0))),
      max_steps_(params.get<int>("max_steps", 20000, "step limit before giving up", at_least(1))),
      replan_rounds_(params.get<int>(
          "replan_rounds", 1,
          "stage-2 rounds of replanning conflicting agents around committed ones", at_least(0))),
      stall_is_failure_(params.get<bool>(
          "stall_is_failure", true,
          "treat a group plan with no progress over the horizon as failed (congestion)")),
      protect_goals_(params.get<bool>(
          "protect_goals", true,
          "commit agents resting on their goals in stage 2 (released only by congestion)")),
      fallback_swap_(params.get<bool>(
          "fallback_swap", true,
          "the swap operation in the one-step PIBT fallback: without it two agents meeting "
          "head-on in a one-wide corridor push each other back and forth forever")),
      fallback_hold_(params.get<int>(
          "fallback_hold", -1,
          "steps the one-step PIBT fallback keeps control once it had to step in (-1: the "
          "horizon H); alternating its steps with the stages' plans can undo what it started, "
          "e.g. two agents swapping order in a one-wide corridor",
          at_least(-1))),
      dense_agents_(params.get<int>(
          "dense_agents", 1500,
          "when more agents than this still conflict after stage 1, grouping would give one "
          "giant group: the step is then one PIBT step over them with the committed agents' "
          "first steps fixed (0: never). Above the paper's densities",
          at_least(0))),
      dense_recheck_(params.get<int>(
          "dense_recheck", 1,
          "after a step whose conflicts percolated (dense_agents), the next dense_recheck - 1 "
          "steps skip stages 1-5 and are one PIBT step over everyone (stage 1 of a dense step "
          "plans every agent for H steps to commit a few); 1: every step checks",
          at_least(1))),
      stall_steps_(params.get<int>(
          "stall_steps", 30,
          "when the sum of the agents' goal distances has not reached a new minimum for this "
          "many steps, the one-step PIBT fallback takes control (for fallback_hold steps): the "
          "receding horizon can oscillate forever, e.g. two agents behind a line of agents "
          "resting on their goals (0: never)",
          at_least(0))),
      landmarks_(params.get<int>(
          "landmarks", 8,
          "landmarks of the distance oracle's heuristic (one BFS each, once per run; 0: "
          "Manhattan only). Distances stay exact whatever the value",
          at_least(0))),
      rescue_after_(params.get<int>(
          "rescue_after", 32,
          "after the livelock guard has handed control to the fallback this many times in a "
          "run (a livelock neither the stages nor PIBT get out of, e.g. one-wide mazes), one "
          "LaCAM search (the `lacam` baseline's defaults) from the current configuration, "
          "within what is left of the run's time limit, and its plan executed to the goals. "
          "Not under a per-step time limit, not after a goal change (0: never)",
          at_least(0))) {
  individual_ = make_component<IndividualPlanner>(params, ctx, "balanced_greedy",
                                                  "stage 1: individual H-step planner");
  replanner_ = make_component<IndividualPlanner>(
      params, ctx, "spacetime_astar",
      "stage 2: replanner of conflicting agents around the committed ones", "replanner");
  detector_ = make_component<ConflictDetector>(params, ctx, "spatial_hash",
                                               "stage 2: conflict detector over the horizon");
  grouper_ = make_component<Grouper>(params, ctx, "reachability",
                                     "stage 3: grouping of the conflicting agents");
  resolver_ = make_component<ConflictResolver>(params, ctx, "pibt",
                                               "stage 4: group replanner around committed agents");
  congestion_ = make_component<CongestionModule>(params, ctx, "enlarge",
                                                 "stage 5: what to do with a group that failed");
  refiner_ = make_component<PlanRefiner>(
      params, ctx, "none",
      "after stage 5: refinement of the joint H-step plan in the step's budget");
  guide_ = make_component<PlanGuide>(
      params, ctx, "none",
      "before stage 1: a plan past the horizon whose next H steps, when it has one, are the "
      "step's window (stages 1-5 skipped)");
}

Capabilities FhhfPlanner::capabilities() const {
  Capabilities c = OnlinePlanner::capabilities();
  c.multithreaded = true;
  c.goal_changes = true;
  return c;
}

void FhhfPlanner::reset(const Instance& instance) {
  const int n = instance.num_agents();
  grid_ = instance.grid;
  goals_ = instance.goals;
  current_ = instance.starts;
  next_.assign(size_t(n), 0);
  t_ = 0;
  hold_ = 0;
  dense_skip_ = 0;
  best_distance_sum_ = std::numeric_limits<int64_t>::max();
  stalled_ = 0;
  pibt_step_ms_ = -1;
  // Nothing map-sized per agent here: the oracle searches only when queried (inside the
  // TNBE clock, in parallel, during the first individual planning).
  dist_.emplace(*grid_, goals_, landmarks_);
  kernel_.reset();  // the fallback's, built at its first step (fallback_kernel): most runs on
                    // the small maps never need its two map-sized tables, inside TNBE
  checker_.emplace(*grid_);
  priorities_.reset(n, seed_);
  horizon_ = ramp_step_horizon(0);
  paths_.resize(n, horizon_);
  committed_table_.reset(horizon_, size_t(n));
  committed_.assign(size_t(n), 0);
  conflicts_.flagged.assign(size_t(n), 0);
  all_.resize(size_t(n));
  std::iota(all_.begin(), all_.end(), 0);
  order_ = all_;
  totals_ = Totals{};
  individual_->begin_run(n, horizon_);
  replanner_->begin_run(n, horizon_);
  refiner_->begin_run(n, full_horizon_);  // it runs only at the full horizon
  guide_->begin_run(instance);
  rescue_plan_.clear();
  rescue_next_ = 0;
  rescue_due_ = rescue_tried_ = false;
}

int FhhfPlanner::ramp_step_horizon(int t) const {
  if (ramp_horizon_ == 0) return full_horizon_;
  int64_t h = ramp_horizon_;
  for (int k = 0; k < t && h < full_horizon_; ++k) h *= 2;
  return int(std::min<int64_t>(h, full_horizon_));
}

// The ramp's steps are planned exactly as a step of that horizon would be: the plans, the
// committed table and the individual planners' buffers all have its width (a few re-sizes per
// run, only while the horizon grows).
void FhhfPlanner::set_step_horizon(int h) {
  if (h == horizon_) return;
  const int n = int(current_.size());
  horizon_ = h;
  paths_.resize(n, horizon_);
  committed_table_.reset(horizon_, size_t(n));
  individual_->begin_run(n, horizon_);
  replanner_->begin_run(n, horizon_);
}

StageContext FhhfPlanner::context() {
  StageContext ctx;
  ctx.grid = grid_.get();
  ctx.goals = goals_;
  ctx.current = current_;
  ctx.dist = &*dist_;
  ctx.priority = priorities_.values();
  ctx.horizon = horizon_;
  ctx.t = t_;
  ctx.seed = seed_;
  return ctx;
}

void FhhfPlanner::commit(int agent) {
  committed_[size_t(agent)] = 1;
  committed_table_.add(agent, paths_.row(agent));
}

void FhhfPlanner::rebuild_committed() {
  committed_table_.clear();
  for (int a : all_)
    if (committed_[size_t(a)]) committed_table_.add(a, paths_.row(a));
}

bool FhhfPlanner::fits_committed(std::span<const int> group) const {
  return std::all_of(group.begin(), group.end(),
                     [&](int a) { return committed_table_.path_allowed(paths_.row(a)); });
}

// One timestep: the paper's stages ① to ⑥ in order, each timed for the statistics.
// Shortcuts (finish_step): the fallback holding control, percolated conflicts, and, only under a
// per-step time limit, a step whose stages would overrun it.
const Config& FhhfPlanner::step(const Budget& budget) {
  std::array<double, kNumStages> ms{};
  auto t0 = Clock::now();
  cut_ = false;
  step_budget_ = &budget;
  priorities_.advance(current_, goals_);
  if (horizon_ != full_horizon_) set_step_horizon(ramp_step_horizon(t_));  // the ramp, if any
  if (rescue_next_ < rescue_plan_.size()) return rescue_step(t0, ms);
  const bool watched = watch_progress(budget);
  if (rescue_due_ && rescue(budget)) return rescue_step(t0, ms);
  if (hold_ > 0) return finish_step(t0, ms, kHeld);
  if (!watched) return finish_step(t0, ms, kLate);
  if (dense_skip_ > 0) return finish_step(t0, ms, kDenseSkip);
  StageContext ctx = context();
  ctx.budget = &budget;             // a resolver's search stops at the step's deadline
  if (follow_guide(ctx, budget)) {  // the guide's window replaces stages ① to ⑤
    // Its own LNS refines it past the window; the window refiner would move it off the guide.
    ms[kIndividual] = ms_since(t0);
    execute_first_step(false);  // ⑥
    ms[kMerge] = ms_since(t0);
    record_stage_times(ms);
    return current_;
  }
  const bool planned = plan_individually(ctx, budget);  // ①
  ms[kIndividual] = ms_since(t0);
  if (!planned || late(budget)) return finish_step(t0, ms, kLate);
  const bool replanned = commit_conflict_free(ctx, budget);  // ②
  ms[kDetect] = ms_since(t0);
  if (!replanned) return finish_step(t0, ms, kLate);
  if (dense_) return finish_step(t0, ms, kDense);
  if (late(budget)) return finish_step(t0, ms, kLate);
  group_conflicting(ctx);  // ③
  ms[kGroup] = ms_since(t0);
  const bool resolved = resolve_groups(ctx, budget);  // ④
  ms[kResolve] = ms_since(t0);
  if (!resolved || late(budget)) return finish_step(t0, ms, kLate);
  const bool gave_up = !relieve_congestion(ctx, budget);  // ⑤
  ms[kCongestion] = ms_since(t0);
  if (cut_) return finish_step(t0, ms, kLate);
  if (!gave_up) refine_plans(ctx, budget);
  if (!gave_up) offer_window(ctx, budget);  // a guide may start its search from this window
  ms[kRefine] = ms_since(t0);
  execute_first_step(gave_up);  // ⑥
  ms[kMerge] = ms_since(t0);
  record_stage_times(ms);
  return current_;
}

// Livelock guard, before the stages: progress is a new minimum of the sum of the agents' goal
// distances (every agent's own distance can rise and fall while they make way for each other;
// the sum reaching a new minimum is what an oscillation never does). The distances of the cells
// the agents stand on are usually known to the oracle; when they are not (an agent pushed off
// its search's band, a new goal) they cost a search, so they are asked for in parallel over
// agents. Under a step time limit that loop checks the clock too; cut short, the step skips the
// check (false: the step is the fallback's).
bool FhhfPlanner::watch_progress(const Budget& budget) {
  if (stall_steps_ == 0) return true;
  const int n = int(current_.size());
  goal_dist_.resize(size_t(n));
  std::atomic<bool> stop{false};
  for_chunks(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& r) {
    for (int a = r.begin(); a < r.end(); ++a) {
      if (cut(budget, stop)) return;
      goal_dist_[size_t(a)] = dist_->get(a, current_[size_t(a)]);
    }
  });
  if (stop.load()) return false;
  int64_t sum = 0;
  for (int32_t d : goal_dist_) sum += d;
  if (sum < best_distance_sum_) {
    best_distance_sum_ = sum;
    stalled_ = 0;
    return true;
  }
  if (++stalled_ < stall_steps_ || hold_ > 0) return true;
  ++totals_.stall_fallbacks;
  if (rescue_after_ > 0 && !rescue_tried_ && totals_.stall_fallbacks >= rescue_after_ &&
      !budget.has_step_time_limit())
    rescue_due_ = true;
  stalled_ = 0;
  hold_ = fallback_hold_ < 0 ? horizon_ : fallback_hold_;
  return true;
}

// ① Individual H-step plans, in parallel over agents. Under a step time limit the chunks check
// the clock: one long stage (new far goals in lifelong runs, the first step on a large map) must
// not overrun the step, the fallback takes it instead.
bool FhhfPlanner::plan_individually(const StageContext& ctx, const Budget& budget) {
  const int n = int(current_.size());
  replan_ok_.assign(size_t(n), 1);
  std::atomic<bool> stop{false};
  for_chunks(tbb::blocked_range<int>(0, n, 8), [&](const tbb::blocked_range<int>& r) {
    for (int a = r.begin(); a < r.end(); ++a) {
      if (cut(budget, stop)) return;
      replan_ok_[size_t(a)] = individual_->plan(ctx, a, SpaceTimeObstacles{}, paths_.row(a));
    }
  });
  return !stop.load();
}

// ② Conflict detection; conflict-free agents committed, the rest replanned around them.
bool FhhfPlanner::commit_conflict_free(const StageContext& ctx, const Budget& budget) {
  const int n = int(current_.size());
  detector_->detect(ctx, all_, paths_, conflicts_);
  std::fill(committed_.begin(), committed_.end(), 0);
  committed_table_.clear();
  remaining_.clear();
  for (int a : all_) {
    // An agent resting on its goal is committed even when others' plans run through it: being
    // pushed off a goal costs the whole time it had already waited there, a passer's detour a
    // step or two. If it really is in the way, the congestion module releases it.
    const bool resting = protect_goals_ && current_[size_t(a)] == goals_[size_t(a)] &&
                         paths_.row(a)[size_t(horizon_)] == goals_[size_t(a)];
    if (replan_ok_[size_t(a)] && (resting || !conflicts_.flagged[size_t(a)]))
      commit(a);
    else
      remaining_.push_back(a);
  }
  totals_.finalized_stage1 += n - int64_t(remaining_.size());
  dense_ = dense_agents_ > 0 && int(remaining_.size()) > dense_agents_;
  if (dense_) dense_skip_ = dense_recheck_ - 1;
  pairs_ = conflicts_.pairs;
  for (int round = 0; round < replan_rounds_ && !remaining_.empty() && !dense_; ++round)
    if (!replan_around_committed(ctx, budget)) return false;
  totals_.finalized_stage2 += n - int64_t(remaining_.size());
  return true;
}

// One round of stage ②'s replanning: the remaining agents replanned in parallel around the
// committed ones; those conflict-free among themselves too are committed.
bool FhhfPlanner::replan_around_committed(const StageContext& ctx, const Budget& budget) {
  const SpaceTimeObstacles obstacles(&committed_table_);
  const int m = int(remaining_.size());
  replan_ok_.assign(size_t(m), 0);
  std::atomic<bool> stop{false};
  for_chunks(tbb::blocked_range<int>(0, m, 4), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i < r.end(); ++i) {
      if (cut(budget, stop)) return;
      const int a = remaining_[size_t(i)];
      // Only a replan that gets closer counts: waiting out the horizon behind a committed agent
      // that will not move is left to the resolver and the congestion module.
      replan_ok_[size_t(i)] =
          replanner_->plan(ctx, a, obstacles, paths_.row(a)) && progresses(ctx, a, paths_.row(a));
    }
  });
  if (stop.load()) return false;
  replanned_.clear();
  for (int i = 0; i < m; ++i)
    if (replan_ok_[size_t(i)]) replanned_.push_back(remaining_[size_t(i)]);
  detector_->detect(ctx, replanned_, paths_, conflicts_);
  pairs_.insert(pairs_.end(), conflicts_.pairs.begin(), conflicts_.pairs.end());
  size_t keep = 0;
  for (int i = 0; i < m; ++i) {
    const int a = remaining_[size_t(i)];
    if (replan_ok_[size_t(i)] && !conflicts_.flagged[size_t(a)])
      commit(a);
    else
      remaining_[keep++] = a;
  }
  remaining_.resize(keep);
  return true;
}

// ③ Grouping of the still-conflicting agents.
void FhhfPlanner::group_conflicting(const StageContext& ctx) {
  pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                              [&](const std::pair<int, int>& p) {
                                return committed_[size_t(p.first)] || committed_[size_t(p.second)];
                              }),
               pairs_.end());
  grouper_->group(ctx, remaining_, pairs_, groups_);
  const int G = groups_.size();
  int largest = 0;
  for (int g = 0; g < G; ++g) largest = std::max(largest, int(groups_.group(g).size()));
  totals_.groups += G;
  totals_.max_groups = std::max(totals_.max_groups, G);
  totals_.largest_group_sum += largest;
  totals_.largest_group_max = std::max(totals_.largest_group_max, largest);
}

// ④ Groups replanned in parallel around the committed agents, then committed in group order;
// a group that clashes with an earlier one (possible with groupers that do not guarantee
// independence) is treated as failed.
bool FhhfPlanner::resolve_groups(const StageContext& ctx, const Budget& budget) {
  const int G = groups_.size();
  group_ok_.assign(size_t(G), 0);
  std::atomic<bool> stop{false};
  for_chunks(tbb::blocked_range<int>(0, G, 1), [&](const tbb::blocked_range<int>& r) {
    for (int g = r.begin(); g < r.end(); ++g) {
      if (cut(budget, stop)) return;
      group_ok_[size_t(g)] = solve_group(ctx, groups_.group(g), /*require_progress=*/true);
    }
  });
  if (stop.load()) return false;
  for (int g = 0; g < G; ++g) {
    if (!group_ok_[size_t(g)]) continue;
    const auto members = groups_.group(g);
    if (!fits_committed(members)) {
      group_ok_[size_t(g)] = 0;
      ++totals_.commit_conflicts;
      continue;
    }
    for (int a : members) commit(a);
  }
  return true;
}

// ⑤ Congestion: failed groups enlarged and retried one by one (each retry sees everything
// committed so far), bounded by the module. False when it gave up, or under a step time limit
// when the next group would not fit any more (`cut_`): the step is the fallback's.
bool FhhfPlanner::relieve_congestion(const StageContext& ctx, const Budget& budget) {
  const int G = groups_.size();
  for (int g = 0; g < G; ++g) {
    if (group_ok_[size_t(g)]) continue;
    if (late(budget)) {
      cut_ = true;
      return false;
    }
    ++totals_.congestion_events;
    const auto members = groups_.group(g);
    failed_group_.assign(members.begin(), members.end());
    if (!resolve_failed_group(ctx, failed_group_)) return false;
  }
  return true;
}

// After ⑤, not in the paper: the refiner improves the joint plan of a step whose every agent is
// committed (the plans stay mutually conflict-free, so the committed table is not needed again).
void FhhfPlanner::refine_plans(const StageContext& ctx, const Budget& budget) {
  if (horizon_ < full_horizon_) return;  // the ramp's short first steps: their cost is TNBE
  if (std::all_of(committed_.begin(), committed_.end(), [](uint8_t c) { return c != 0; }))
    refiner_->refine(ctx, paths_, budget);
}

// Before ①, not in the paper: a guide's window (conflict-free, from C_t) stands for the plans of
// stages ① to ⑤, every agent committed. Only at the full horizon (the ramp's steps are TNBE's).
bool FhhfPlanner::follow_guide(const StageContext& ctx, const Budget& budget) {
  if (horizon_ < full_horizon_ || !guide_->window(ctx, paths_, budget)) return false;
  std::fill(committed_.begin(), committed_.end(), uint8_t{1});
  ++totals_.guided_steps;
  return true;
}

// Before ⑥, not in the paper: the step's final window, every agent committed, at the full
// horizon, handed to the guide (a search spread over the next steps starts from its end).
void FhhfPlanner::offer_window(const StageContext& ctx, const Budget& budget) {
  if (horizon_ < full_horizon_ ||
      !std::all_of(committed_.begin(), committed_.end(), [](uint8_t c) { return c != 0; }))
    return;
  guide_->planned(ctx, paths_, budget);
}

// ⑥ Merge and execute the first step only.
void FhhfPlanner::execute_first_step(bool fallback) {
  if (fallback || !merge_first_step()) {
    ++totals_.fallbacks;
    fallback_step();
    hold_ = fallback_hold_ < 0 ? horizon_ : fallback_hold_;
  }
  current_.swap(next_);
  ++t_;
}

// A step that skips stages ③ to ⑤: while the fallback holds control (its step, stages ① and ②
// skipped too), or when the conflicts percolated (`dense`: one PIBT step over the conflicting
// agents around the committed ones' first steps, which costs about one PIBT step over
// everyone instead of replanning one giant group).
const Config& FhhfPlanner::finish_step(Clock::time_point t0, std::array<double, kNumStages>& ms,
                                       Shortcut why) {
  const auto start = Clock::now();
  fallback_cost_ms_ = -1;
  if (why == kDense) {
    ++totals_.dense_steps;
    if (!pibt_around_committed()) {  // a committed step left someone no cell: plain PIBT
      ++totals_.dense_unconstrained;
      fallback_step();
    }
  } else {
    if (why == kHeld) {
      --hold_;
      ++totals_.held_steps;
    } else if (why == kDenseSkip) {
      --dense_skip_;
      ++totals_.dense_skipped;
    } else {
      ++totals_.deadline_fallbacks;
    }
    fallback_step();
  }
  // What a one-step PIBT costs here (slow moving average): the reserve late() keeps for it.
  // A fallback's exact searches fill the time it is given, so it reports its fixed cost.
  const double took = fallback_cost_ms_ >= 0
                          ? fallback_cost_ms_
                          : std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  pibt_step_ms_ = pibt_step_ms_ < 0 ? took : 0.8 * pibt_step_ms_ + 0.2 * took;
  current_.swap(next_);
  ++t_;
  ms[kMerge] = ms_since(t0);
  record_stage_times(ms);
  return current_;
}

// Under a per-step time limit only (so without one nothing depends on the clock): true when
// what is left of the step would not cover the next stage and the fallback. The next stage is
// estimated generously as a quarter of the limit, the fallback as twice its recent cost.
bool FhhfPlanner::late(const Budget& budget) const {
  if (!budget.has_step_time_limit()) return false;
  const double reserve = 0.25 * budget.step_time_limit_ms() + 2.0 * std::max(0.0, pibt_step_ms_);
  return budget.remaining_ms() < reserve;
}

bool FhhfPlanner::cut(const Budget& budget, std::atomic<bool>& flag) const {
  if (!budget.has_step_time_limit()) return false;
  if (flag.load(std::memory_order_relaxed)) return true;
  if (!late(budget)) return false;
  flag.store(true, std::memory_order_relaxed);
  return true;
}

bool FhhfPlanner::pibt_around_committed() {
  const int n = int(current_.size());
  // Agents resting on their goals stay free: fixed, they would block a corridor forever (the
  // congestion module that releases them is skipped on these steps); PIBT pushes them if needed.
  for (int a = 0; a < n; ++a) {
    const bool fixed = committed_[size_t(a)] && current_[size_t(a)] != goals_[size_t(a)];
    next_[size_t(a)] = fixed ? paths_.row(a)[1] : kernels::PibtKernel::kUndecided;
  }
  if (!fallback_kernel().constraints_consistent(current_, next_)) return false;
  priorities_.sort(order_);
  if (!pibt_step()) return false;
  return !checker_->check(current_, next_, t_).has_value();
}

kernels::PibtKernel& FhhfPlanner::fallback_kernel() {
  if (!kernel_) {
    kernel_.emplace(*grid_);
    if (fallback_swap_) kernel_->set_swap(goals_);
  }
  return *kernel_;
}

void FhhfPlanner::record_stage_times(const std::array<double, kNumStages>& ms) {
  step_budget_ = nullptr;
  ++totals_.steps;
  for (int s = 0; s < kNumStages; ++s) {
    totals_.stage_ms[size_t(s)] += ms[size_t(s)];
    totals_.stage_ms_max[size_t(s)] = std::max(totals_.stage_ms_max[size_t(s)], ms[size_t(s)]);
  }
}

bool FhhfPlanner::resolve_failed_group(const StageContext& ctx, std::vector<int>& group) {
  for (int round = 0;; ++round) {
    // Each round replans a larger group: under a step time limit one that would not fit any
    // more ends the step (the fallback's).
    if (round > 0 && ctx.budget != nullptr && late(*ctx.budget)) {
      cut_ = true;
      return false;
    }
    if (!congestion_->enlarge(ctx, round, group, committed_, paths_)) return false;
    ++totals_.congestion_rounds;
    bool released = false;
    for (int a : group)
      if (committed_[size_t(a)]) {
        committed_[size_t(a)] = 0;
        released = true;
      }
    if (released) rebuild_committed();
    // Progress is still required once enlarged: accepting stalled plans here lets the group
    // oscillate forever, while the one-step PIBT fallback (persistent priorities) does not.
    if (!solve_group(ctx, group, /*require_progress=*/true) || !fits_committed(group)) continue;
    for (int a : group) commit(a);
    return true;
  }
}

bool FhhfPlanner::progresses(const StageContext& ctx, int agent,
                             std::span<const int32_t> path) const {
  const int32_t end = ctx.dist->get(agent, path[size_t(horizon_)]);
  return end == 0 || end < ctx.dist->get(agent, path[0]);
}

bool FhhfPlanner::solve_group(const StageContext& ctx, std::span<const int> group,
                              bool require_progress) {
  if (!resolver_->resolve(ctx, group, committed_table_, paths_)) return false;
  if (!stall_is_failure_ || !require_progress) return true;
  // A plan in which nobody gets closer over the whole horizon (and someone is not home) is a
  // congestion too: typically two agents facing each other with the only passing place held
  // by a committed agent. Reporting it lets the congestion module release that agent.
  int64_t before = 0, after = 0;
  for (int a : group) {
    before += ctx.dist->get(a, ctx.current[size_t(a)]);
    after += ctx.dist->get(a, paths_.row(a)[size_t(horizon_)]);
  }
  return after == 0 || after < before;
}

bool FhhfPlanner::merge_first_step() {
  const int n = int(current_.size());
  for (int a = 0; a < n; ++a) {
    if (!committed_[size_t(a)]) return false;
    next_[size_t(a)] = paths_.row(a)[1];
  }
  // Defensive: the stages guarantee validity, but the executed step is checked once more so a
  // faulty component can only cost a fallback, never an invalid step.
  return !checker_->check(current_, next_, t_).has_value();
}

void FhhfPlanner::fallback_step() {
  // One-step PIBT over all agents without constraints always yields a valid step, whatever
  // distances it is given. Under a step time limit, once less than kEstimateReserve of the
  // limit is left, a distance the oracle does not know without searching is estimated by its
  // admissible heuristic instead (`fallback_estimates`): an unknown distance can cost a search
  // across the map (a new goal), and the step must end in time. Without a limit it never is.
  // The agents first in priority order (kExactShare of them) get exact distances while
  // kEstimateReserve is left too (their searches make later steps cheap; past it they cost
  // the deadline: a 10,000-agent first step took 1.5 s with all of them exact), the first
  // kAlwaysExact of them always, so every agent, its priority rising while it is away from its
  // goal, gets them in turn and the run progresses even under a limit no step can meet.
  //
  // PIBT is sequential, but which distances it asks for is known before: every agent's at its
  // neighbours and its own cell. Those are looked up in parallel over agents first (the
  // oracle's hash probes and searches were most of a 10,000-agent fallback); what PIBT asks
  // beyond them (the swap operation's corridor walk) is asked when needed. Exact distances are
  // the same whoever asks first, so without a limit the step is the one it was.
  priorities_.sort(order_);
  std::fill(next_.begin(), next_.end(), kernels::PibtKernel::kUndecided);
  pibt_step();
}

// One PIBT step (with swap) over the agents whose next_ is undecided, in order_, the decided
// ones fixed: the fallback's, and the percolated step's. Its distance look-ups are the ones
// fallback_step describes, under a step time limit too.
bool FhhfPlanner::pibt_step() {
  const Budget* budget = step_budget_;
  const bool timed = budget != nullptr && budget->has_step_time_limit();
  // Enough left for the PIBT step itself after the distances (its recent fixed cost).
  const double reserve =
      timed ? kEstimateReserve * budget->step_time_limit_ms() + std::max(0.0, pibt_step_ms_) : 0.0;
  const auto started = Clock::now();
  if (timed) {
    exact_.assign(order_.size(), 0);
    const size_t first = std::min(order_.size(), order_.size() / kExactShare + 1);
    for (size_t k = 0; k < first; ++k) exact_[size_t(order_[k])] = k < kAlwaysExact ? 2 : 1;
  }
  std::atomic<bool> hurry{false};
  std::atomic<int64_t> estimates{0};
  auto dist = [&](int i, int32_t c) {
    if (timed && exact_[size_t(i)] != 2) {
      if (const int32_t k = dist_->peek(i, c); k >= 0) return k;
      if (hurry.load(std::memory_order_relaxed) || budget->remaining_ms() < reserve) {
        hurry.store(true, std::memory_order_relaxed);
        estimates.fetch_add(1, std::memory_order_relaxed);
        return dist_->lower_bound(i, c);
      }
    }
    return dist_->get(i, c);
  };
  const int n = int(current_.size());
  fan_dist_.resize(size_t(n) * kFanout);
  for_chunks(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& r) {
    for (int a = r.begin(); a < r.end(); ++a) {
      int32_t* out = &fan_dist_[size_t(a) * kFanout];
      if (next_[size_t(a)] != kernels::PibtKernel::kUndecided) {
        out[kFanout - 1] = kNotLookedUp;  // fixed: asked only by swaps
        continue;
      }
      const int32_t here = current_[size_t(a)];
      size_t k = 0;
      for (int32_t c : grid_->neighbors(here)) out[k++] = dist(a, c);
      out[kFanout - 1] = dist(a, here);
    }
  });
  auto d = [&](int i, int32_t c) {
    const int32_t here = current_[size_t(i)];
    const int32_t* in = &fan_dist_[size_t(i) * kFanout];
    if (in[kFanout - 1] == kNotLookedUp) return dist(i, c);
    if (c == here) return in[kFanout - 1];
    size_t k = 0;
    for (int32_t u : grid_->neighbors(here)) {
      if (u == c) return in[k];
      ++k;
    }
    return dist(i, c);
  };
  const auto looked_up = Clock::now();
  const bool ok = fallback_kernel().step(current_, next_, order_, d, seed_, t_);
  // Fixed cost: the PIBT step, and the look-ups unless they hurried (then they filled the time
  // they had; estimating costs about what the PIBT step does).
  const auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const double kernel_ms = ms(looked_up, Clock::now());
  fallback_cost_ms_ = hurry.load() ? 2 * kernel_ms : kernel_ms + ms(started, looked_up);
  totals_.fallback_estimates += estimates.load();
  return ok;
}

Json FhhfPlanner::stats() const {
  const double steps = double(std::max<int64_t>(1, totals_.steps));
  const double n = double(std::max<size_t>(1, current_.size()));
  static constexpr std::array<const char*, kNumStages> kNames = {
      "individual", "detect", "group", "resolve", "congestion", "refine", "merge"};
  Json stage_mean = Json::object(), stage_max = Json::object();
  for (int s = 0; s < kNumStages; ++s) {
    stage_mean[kNames[size_t(s)]] = totals_.stage_ms[size_t(s)] / steps;
    stage_max[kNames[size_t(s)]] = totals_.stage_ms_max[size_t(s)];
  }
  Json j = Json::object();
  j["steps"] = totals_.steps;
  j["finalized_stage1_frac_mean"] = double(totals_.finalized_stage1) / steps / n;
  j["finalized_stage2_frac_mean"] = double(totals_.finalized_stage2) / steps / n;
  j["groups_mean"] = double(totals_.groups) / steps;
  j["groups_max"] = totals_.max_groups;
  j["largest_group_mean"] = double(totals_.largest_group_sum) / steps;
  j["largest_group_max"] = totals_.largest_group_max;
  j["congestion_events"] = totals_.congestion_events;
  j["congestion_rounds"] = totals_.congestion_rounds;
  j["commit_conflicts"] = totals_.commit_conflicts;
  j["fallbacks"] = totals_.fallbacks;
  j["fallback_held_steps"] = totals_.held_steps;
  j["stall_fallbacks"] = totals_.stall_fallbacks;
  j["dense_steps"] = totals_.dense_steps;
  j["dense_unconstrained_steps"] = totals_.dense_unconstrained;
  j["dense_skipped_steps"] = totals_.dense_skipped;
  j["deadline_fallbacks"] = totals_.deadline_fallbacks;
  j["fallback_estimates"] = totals_.fallback_estimates;
  j["stage_ms_mean"] = stage_mean;
  j["stage_ms_max"] = stage_max;
  j["refiner"] = refiner_->stats();
  j["guided_steps"] = totals_.guided_steps;
  j["guide"] = guide_->stats();
  j["rescue_searches"] = totals_.rescue_searches;
  j["rescue_steps"] = totals_.rescue_steps;
  j["distance_expansions"] = dist_ ? dist_->total_expansions() : 0;
  j["distance_landmarks"] = dist_ ? dist_->num_landmarks() : 0;
  j["distance_bfs_agents"] = dist_ ? dist_->bfs_searches() : 0;
  j["distance_local_answers"] = dist_ ? dist_->local_answers() : 0;
  j["distance_local_expansions"] = dist_ ? dist_->local_expansions() : 0;
  if (dist_ && dist_->goal_cache_hits() > 0) j["goal_cache_hits"] = dist_->goal_cache_hits();
  return j;
}

MAPFBENCH_REGISTER(Planner, FhhfPlanner, "fhhf",
                   "FHHF: online finite-horizon hierarchical factorization (Li et al.)")

// The strongest configuration measured (docs/quality.md): a 20-step horizon, prioritized
// space-time A* as the group resolver (the paper's PIBT where it fails: prioritized alone left
// dense maps to the fallback for good) and windowed LNS refinement of every step's joint plan.
// Same class, other defaults; `fhhf` stays the paper's.
// fhhf_plus's defaults, measured (docs/quality.md): H = 25 with 128 refinement iterations per step
// beat H = 20 with 32 on the crowded warehouse (N = 900: 1.013 -> 1.009, the longer window routes
// agents around gaps that resting agents close) and on the dense random-32-32-10 (1.83 -> 1.48).
// The horizon ramps up from 2 (2, 4, 8, 16, 25 over the first five steps, no refinement before
// 25): the first action no longer waits for 25-step plans of every agent (warehouse N = 900:
// TNBE about 250 -> 50 ms, SOC/LB 1.0091 -> 1.0093 on random-1).
// The `lacam_star` guide (lacam_guide.cpp: a whole plan past the horizon, its search spread over
// several steps, LNS-refined every step within a count of space-time A* expansions) is a default
// since that work is bounded per step: maze-128-128-10 N = 1000, where its unbounded LNS did not
// end in 120 s, now ends (random-1: about 25 s, SOC/LB 1.266; without the guide about 1.34).
MAPFBENCH_REGISTER(Planner, FhhfPlanner, "fhhf_plus",
                   "FHHF, H = 25 (ramped up from 2 over the first steps), prioritized then PIBT "
                   "group resolver, windowed LNS refinement (128 iterations per step), guided by "
                   "a LaCAM* plan to the goals",
                   {"horizon", "25"}, {"ramp_horizon", "2"}, {"resolver", "first_then"},
                   {"refiner", "window_lns"}, {"refiner.iterations", "128"},
                   {"guide", "lacam_star"})

}  // namespace mapfbench::fhhf
