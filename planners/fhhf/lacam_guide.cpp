// FHHF guide `lacam` (not in the paper): a whole plan from the current configuration to the goals,
// kept across steps while the agents follow it and improved every step. It is found once by
// baselines/lacam's LacamSearch (LaCAM, Okumura, AAAI-23: its first solution, under a node
// budget) and refined by the same package's LnsRefiner (the LNS of "Engineering LaCAM*",
// AAMAS-24) on what is left of it, so the window each step executes is a stretch of a plan that
// sees to the end, where stages 1-5 see H steps. A guide that does not fit its budget is absent
// (the stages plan) and tried again after a back-off.
//
// The search is spread over several steps (`search_steps`, 4), so that it fits a per-step time
// limit and no step pays for all of it: on a step the stages planned, the guide keeps the first k
// steps of that step's window (conflict-free) and starts the search from the configuration k
// steps on; the next steps execute the kept stretch unchanged and each continues the search
// (LacamSearch::advance) with its share of the node budget in what is left of the step. Where the
// stretch ends the search's best plan takes over; with none, a search the deadline cut is tried
// again over twice the steps (up to H), otherwise it is dropped and the back-off starts.
#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "baselines/lacam/lacam_search.hpp"
#include "baselines/lacam/lns_refiner.hpp"
#include "mapfbench/kernels/path_reservation_table.hpp"
#include "mapfbench/parallel.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/rng.hpp"
#include "planners/fhhf/plan_guide.hpp"
#include "planners/fhhf/stage_reserve.hpp"

namespace mapfbench::fhhf {
namespace {

using baselines::LnsRefiner;
using kernels::PathReservationTable;

class LacamGuide final : public PlanGuide {
 public:
  LacamGuide(Params& params, const Context& ctx) : seed_(ctx.seed) {
    max_nodes_ = params.get<int>(
        "max_nodes", 2000,
        "LaCAM search iterations to find the guide from the current configuration; none found "
        "by then: no guide (the stages plan) until the back-off has passed. A count, not a "
        "time, so results do not depend on the machine or the thread count",
        at_least(1));
    passes_ = params.get<int>(
        "passes", 1,
        "LNS rounds over the rest of the guide per step (each: `refiners` independent passes "
        "in parallel, the cheapest kept)",
        at_least(0));
    initial_passes_ = params.get<int>(
        "initial_passes", 0,
        "LNS rounds on the step a new guide is found, before its first step is executed "
        "(LaCAM's first solution is far from the best)",
        at_least(0));
    max_subsets_ = params.get<int>(
        "subsets", 8,
        "LNS iterations (subsets re-planned) per pass at most: one re-plan of a subset of a "
        "long plan on a large map costs up to refine_max_subset space-time searches of 200,000 "
        "nodes, so a step's LNS is kept small",
        at_least(1));
    backoff_ = params.get<int>(
        "backoff", 8,
        "steps without a guide after a search that did not find one; doubled after each such "
        "search (so a map where the guide never fits pays its budget a few times only)",
        at_least(1));
    search_steps_ = params.get<int>(
        "search_steps", 4,
        "steps one search is spread over (-1: the horizon H): on a step the stages planned, the "
        "search starts from the end of its first search_steps steps, which the next steps "
        "execute unchanged, each continuing the search with max_nodes / search_steps more "
        "iterations inside what is left of the step; its plan takes over where that stretch "
        "ends. 0: the whole search on one step, from where the agents stand (no window kept)",
        at_least(-1));
    max_search_steps_ = params.get<int>(
        "max_search_steps", -1,
        "a spread search that ends without a plan after the step's deadline cut its share (a "
        "per-step time limit) is retried at once over twice as many steps, up to this many (-1: "
        "the horizon H); at the most, or when its node budget ran out, the back-off starts",
        at_least(-1));
    lns_expansions_ = params.get<int>(
        "lns_expansions", 50000,
        "space-time A* expansions each LNS pass of a step may spend (-1: no bound but `subsets`): "
        "on a maze with a thousand agents a subset's searches along long crowded paths cost "
        "hundreds of thousands; a count, so results stay reproducible",
        at_least(-1));
    search_refine_expansions_ = params.get<int>(
        "search_refine_expansions", 200000,
        "the same bound for each pass of the refinement rounds inside the guide's LaCAM* search "
        "(lacam_star's refinement, which its node budget counts in subsets, not in work; -1: "
        "none)",
        at_least(-1));
    // The search's own options (LacamOptions, as `lacam` and `lacam_star` read them): LaCAM's
    // first solution by default; `refiners` and `refine_max_subset` also shape the guide's LNS.
    options_ = baselines::LacamOptions::read(params);
    if (search_refine_expansions_ >= 0) options_.refine_max_expansions = search_refine_expansions_;
    refiners_ = options_.refiners;
    max_subset_ = options_.refine_max_subset;
  }

  void begin_run(const Instance& instance) override {
    instance_.grid = instance.grid;
    instance_.starts = instance.starts;
    instance_.goals = instance.goals;
    dist_.reset();
    plan_.clear();
    lns_.clear();
    drop_search();
    span_ = 0;
    retry_at_ = 0;
    wait_ = backoff_;
    overshoot_ms_ = 0;
    totals_ = Totals{};
  }

  bool window(const StageContext& ctx, PathTable& paths, const Budget& budget) override {
    const bool given = guide_window(ctx, paths, budget);
    overshot();
    return given;
  }

  // Starts a spread search (search_steps != 0) on a step the stages planned, when there is no
  // guide, none is being searched and the back-off has passed: the window's first k + 1 rows are
  // kept (k = search_steps, at most H) and the search starts from row k with its first share.
  void planned(const StageContext& ctx, const PathTable& paths, const Budget& budget) override {
    start_search(ctx, paths, budget);
    overshot();
  }

  Json stats() const override {
    Json j = Json::object();
    j["searches"] = totals_.searches;
    j["searches_failed"] = totals_.searches_failed;
    j["abandoned"] = totals_.abandoned;
    j["guided_steps"] = totals_.guided_steps;
    j["lns_rounds"] = totals_.rounds;
    j["lns_improvements"] = totals_.improvements;
    j["first_soc"] = totals_.first_soc;
    j["soc_saved"] = totals_.saved;
    j["kept_steps"] = totals_.kept_steps;
    j["searches_dropped"] = totals_.dropped;
    j["search_nodes"] = totals_.search_nodes;
    j["span_doublings"] = totals_.span_doublings;
    j["goal_changes"] = totals_.goal_changes;
    j["lns_expansions"] = totals_.lns_expansions;
    j["lns_pass_expansions_max"] = totals_.lns_pass_max;
    return j;
  }

 private:
  bool guide_window(const StageContext& ctx, PathTable& paths, const Budget& budget) {
    const int n = int(ctx.current.size());
    if (!std::equal(ctx.goals.begin(), ctx.goals.end(), instance_.goals.begin(),
                    instance_.goals.end())) {  // new goals (lifelong): the guide is void
      if (search_) ++totals_.dropped;
      drop_search();  // (before the tables it searches with go)
      instance_.goals.assign(ctx.goals.begin(), ctx.goals.end());
      dist_.reset();
      lns_.clear();
      plan_.clear();
      // The next search waits `backoff` steps with the goals unchanged: in a lifelong run they
      // change every few steps, and a plan to goals about to change is not worth its search
      // (each would also build a distance table per agent).
      retry_at_ = ctx.t + backoff_;
      ++totals_.goal_changes;
    }
    instance_.starts.assign(ctx.current.begin(), ctx.current.end());
    // Still valid when the last step was the one it planned: then it is re-based one step on.
    if (!plan_.empty()) {
      bool followed = true;
      for (int a = 0; a < n && followed; ++a)
        followed = PathReservationTable::position(plan_[size_t(a)], 1) == ctx.current[size_t(a)];
      if (followed) {
        for (Path& p : plan_)
          if (p.size() > 1) p.erase(p.begin());
      } else {
        ++totals_.abandoned;
        plan_.clear();
      }
    }
    const Budget capped = reserved(budget);
    int rounds = passes_;
    if (plan_.empty() && search_) {  // a search spread over the steps of a kept window
      const int j = ctx.t - search_t0_;
      if (j < 1 || j > steps_ ||
          !std::equal(ctx.current.begin(), ctx.current.end(),
                      kept_[size_t(std::clamp(j, 0, steps_))].begin())) {
        ++totals_.dropped;  // the window was left (a fallback step, a failed merge)
        drop_search();
        return false;
      }
      if (j < steps_) {
        advance_search(j, capped);
        ++totals_.kept_steps;
        for (int a = 0; a < n; ++a) {
          auto row = paths.row(a);
          for (int k = 0; k <= ctx.horizon; ++k)
            row[size_t(k)] = kept_[size_t(std::min(j + k, steps_))][size_t(a)];
        }
        return true;
      }
      if (!take_search(ctx)) return false;  // where the window ends: its plan, or none
      rounds = initial_passes_;
    } else if (plan_.empty()) {
      if (search_steps_ != 0 || ctx.t < retry_at_ || !search(ctx, capped)) return false;
      rounds = initial_passes_;
    }
    for (int r = 0; r < rounds && !capped.expired(); ++r) improve(ctx, r, capped);
    ++totals_.guided_steps;
    for (int a = 0; a < n; ++a) {
      auto row = paths.row(a);
      for (int k = 0; k <= ctx.horizon; ++k)
        row[size_t(k)] = PathReservationTable::position(plan_[size_t(a)], k);
    }
    return true;
  }

  void start_search(const StageContext& ctx, const PathTable& paths, const Budget& budget) {
    if (search_steps_ == 0 || !plan_.empty() || search_ || ctx.t < retry_at_) return;
    const int n = int(ctx.current.size());
    if (span_ == 0) span_ = search_steps_ < 0 ? ctx.horizon : search_steps_;
    steps_ = std::min(span_, ctx.horizon);
    deadline_cut_ = false;
    kept_.resize(size_t(steps_) + 1);
    for (int k = 0; k <= steps_; ++k) {
      kept_[size_t(k)].resize(size_t(n));
      for (int a = 0; a < n; ++a) kept_[size_t(k)][size_t(a)] = paths.row(a)[size_t(k)];
    }
    ++totals_.searches;
    if (!dist_) dist_ = std::make_shared<DistanceTable>(*instance_.grid, instance_.goals);
    search_instance_.grid = instance_.grid;
    search_instance_.goals = instance_.goals;
    search_instance_.starts = kept_[size_t(steps_)];
    search_t0_ = ctx.t;
    share_ = (int64_t(max_nodes_) + steps_ - 1) / steps_;
    // Keyed by the step it starts on, as search() is.
    search_ = std::make_unique<baselines::LacamSearch>(
        search_instance_, options_, counter_hash(seed_, 0, uint64_t(ctx.t), RngPurpose::lacam, 11),
        dist_);
    advance_search(0, reserved(budget));
  }

  // The step's budget with the stage reserve kept (under a per-step time limit the merge and a
  // fallback must still fit); without one, the run's deadline only.
  // Its work stops in units (a search iteration, an LNS subset) that can run past the deadline,
  // so the deadline is also pulled in by how far the guide's last calls overshot it (a decaying
  // maximum, see overshot()). Clock-dependent only under a step time limit.
  Budget reserved(const Budget& budget) {
    Budget b = budget;
    guard_ = std::nullopt;
    if (const auto d = b.deadline(); d && b.has_step_time_limit()) {
      guard_ =
          *d - std::chrono::duration_cast<Clock::duration>(
                   std::chrono::duration<double, std::milli>(stage_reserve_ms(b) + overshoot_ms_));
      b.with_deadline(*guard_);
    }
    return b;
  }
  void overshot() {
    if (!guard_) return;
    const double over = std::chrono::duration<double, std::milli>(Clock::now() - *guard_).count();
    overshoot_ms_ = std::max(0.0, std::max(over, 0.8 * overshoot_ms_));
    guard_ = std::nullopt;
  }

  bool search(const StageContext& ctx, const Budget& budget) {
    ++totals_.searches;
    if (!dist_) dist_ = std::make_shared<DistanceTable>(*instance_.grid, instance_.goals);
    Budget b = budget;
    b.with_max_nodes(max_nodes_);
    // Keyed by the step: a guide searched again later searches differently.
    baselines::LacamSearch lacam(
        instance_, options_, counter_hash(seed_, 0, uint64_t(ctx.t), RngPurpose::lacam, 11), dist_);
    Observer quiet;
    PlanResult r = lacam.run(b, quiet);
    totals_.search_nodes +=
        r.stats.value("iterations", int64_t{0}) + r.stats.value("refine_iterations", int64_t{0});
    if (r.status != Status::solved) {
      fail(ctx);
      return false;
    }
    set_plan(LnsRefiner::to_paths(instance_, r.solution));
    return true;
  }

  // The spread search's share of step j of its window: its node count brought to (j + 1)
  // shares (a share the deadline cut is made up on the next step), inside `budget`.
  void advance_search(int j, const Budget& budget) {
    Budget b = budget;
    b.with_max_nodes(std::min<int64_t>(max_nodes_, share_ * (j + 1)));
    Observer quiet;
    const int64_t before = search_->nodes_used();
    const bool more = search_->advance(b, quiet);
    totals_.search_nodes += search_->nodes_used() - before;
    if (more && search_->nodes_used() < b.max_nodes()) deadline_cut_ = true;
  }

  // Where the kept window ends (C_t is its last row, where the search started): the search's
  // best plan becomes the guide; without one the back-off starts.
  bool take_search(const StageContext& ctx) {
    const Solution& sol = search_->incumbent();
    if (sol.empty()) {
      const int most = max_search_steps_ < 0 ? ctx.horizon : std::max(1, max_search_steps_);
      if (deadline_cut_ && steps_ < most) {  // time, not nodes, was short: a longer stretch
        ++totals_.span_doublings;
        span_ = std::min(2 * steps_, most);
      } else {
        fail(ctx);
      }
      drop_search();
      return false;
    }
    set_plan(LnsRefiner::to_paths(search_instance_, sol));
    drop_search();
    return true;
  }

  void drop_search() {
    search_.reset();
    kept_.clear();
    steps_ = 0;
  }

  void fail(const StageContext& ctx) {
    ++totals_.searches_failed;
    retry_at_ = ctx.t + wait_;
    wait_ = wait_ >= (1 << 20) ? wait_ : 2 * wait_;
  }

  void set_plan(std::vector<Path>&& plan) {
    plan_ = std::move(plan);
    int64_t soc = 0;
    for (const Path& p : plan_) soc += LnsRefiner::cost(p);
    if (totals_.first_soc < 0) totals_.first_soc = soc;
  }

  // One LNS round over the rest of the guide (from C_t): `refiners_` passes from the same plan
  // with their own seeds, in parallel, the cheapest kept when it is cheaper.
  void improve(const StageContext& ctx, int round, const Budget& budget) {
    if (lns_.empty()) {
      dist_->complete_all();  // the parallel passes read every agent's table at once
      for (int r = 0; r < refiners_; ++r) lns_.emplace_back(instance_, *dist_);
    }
    ++totals_.rounds;
    outcomes_.resize(size_t(refiners_));
    mapfbench::parallel_for(0, refiners_, [&](int r) {
      const uint64_t s = counter_hash(seed_, uint64_t(r), uint64_t(ctx.t), RngPurpose::refine,
                                      uint64_t(round) + 1);
      outcomes_[size_t(r)] = lns_[size_t(r)].refine(
          plan_, s, max_subsets_, max_subset_, budget,
          lns_expansions_ < 0 ? std::numeric_limits<int64_t>::max() : int64_t(lns_expansions_));
    });
    for (const auto& o : outcomes_) {
      totals_.lns_expansions += o.expansions;
      totals_.lns_pass_max = std::max(totals_.lns_pass_max, o.expansions);
    }
    int64_t old = 0;
    for (const Path& p : plan_) old += LnsRefiner::cost(p);
    int best = 0;
    for (int r = 1; r < refiners_; ++r)
      if (outcomes_[size_t(r)].soc < outcomes_[size_t(best)].soc) best = r;
    if (outcomes_[size_t(best)].soc >= old) return;
    ++totals_.improvements;
    totals_.saved += old - outcomes_[size_t(best)].soc;
    plan_ = std::move(outcomes_[size_t(best)].paths);
  }

  uint64_t seed_;
  int max_nodes_ = 2000;
  int passes_ = 1;
  int initial_passes_ = 0;
  int refiners_ = 2;
  int max_subset_ = 30;
  int max_subsets_ = 8;
  int lns_expansions_ = 50000;
  int search_refine_expansions_ = 200000;
  int backoff_ = 8;
  int search_steps_ = 4;
  int max_search_steps_ = -1;
  baselines::LacamOptions options_;  // LaCAM's defaults: the first solution

  // Run state.
  Instance instance_;  // starts = C_t (the LNS plans from there), the goals
  std::shared_ptr<DistanceTable> dist_;
  std::vector<Path> plan_;  // per agent, from C_t, trimmed at its final arrival
  std::vector<LnsRefiner> lns_;
  std::vector<LnsRefiner::Outcome> outcomes_;
  int retry_at_ = 0;
  int wait_ = 8;
  // The spread search (search_steps != 0): started on step search_t0_ from kept_[steps_] (the
  // end of that step's window, kept_[k] = the configuration k steps on), share_ nodes a step.
  Instance search_instance_;  // starts = kept_[steps_]; the search holds a pointer to it
  std::unique_ptr<baselines::LacamSearch> search_;
  std::vector<Config> kept_;
  int steps_ = 0;
  int search_t0_ = 0;
  int64_t share_ = 0;
  // Under a step time limit: this call's deadline, and how far recent calls ran past theirs.
  std::optional<Clock::time_point> guard_;
  double overshoot_ms_ = 0;
  int span_ = 0;               // the next search's steps (0: search_steps, not yet resolved)
  bool deadline_cut_ = false;  // a share of this search stopped at the step's deadline
  struct Totals {
    int64_t searches = 0;
    int64_t searches_failed = 0;
    int64_t abandoned = 0;  // guides the executed step left (a refined window, a fallback)
    int64_t guided_steps = 0;
    int64_t rounds = 0;
    int64_t improvements = 0;
    int64_t first_soc = -1;
    int64_t saved = 0;           // SOC the LNS removed from the guides
    int64_t kept_steps = 0;      // steps that executed a spread search's kept window
    int64_t dropped = 0;         // spread searches dropped: their window was left, new goals
    int64_t search_nodes = 0;    // search iterations and LNS subsets, over all searches
    int64_t goal_changes = 0;    // steps on which new goals voided the guide or its search
    int64_t span_doublings = 0;  // searches retried over twice the steps (max_search_steps)
    int64_t lns_expansions = 0;  // space-time A* expansions of the per-step LNS passes
    int64_t lns_pass_max = 0;    // the most one pass spent (at most lns_expansions + 1)
  } totals_;
};

}  // namespace

MAPFBENCH_REGISTER(PlanGuide, LacamGuide, "lacam",
                   "a whole plan to the goals (LaCAM's first solution under a node budget), kept "
                   "while followed and LNS-refined every step; its next H steps are the window")
// The same with the search of `lacam_star` (anytime LaCAM*, scatter, Monte-Carlo PIBT, random
// insertion, LNS refinement inside the search). Scatter's paths are built in at most 16 passes
// (and half the time left: only the safety net cuts them) and carry most of the gain: on
// random-32-32-10, N = 300, random-1, the guide's first plan costs 7131 with them, 8613 without.
// Its LNS re-plans subsets of at most 8 agents (lacam_star: 30): the search's node budget counts
// a subset as one node, and on ht_chantry (N = 746) subsets of 30 along long crowded paths took
// more than a minute in one step; with 8 the guide on random-32-32-10 stays as good.
MAPFBENCH_REGISTER(PlanGuide, LacamGuide, "lacam_star",
                   "as `lacam`, the guide found by anytime LaCAM* (lacam_star's options) within "
                   "the node budget",
                   baselines::LacamOptions::star_defaults({{"refine_max_subset", "8"}}))

}  // namespace mapfbench::fhhf
