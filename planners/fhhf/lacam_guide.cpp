// FHHF guide `lacam` (not in the paper): a whole plan from the current configuration to the goals,
// kept across steps while the agents follow it and improved every step. It is found once by
// baselines/lacam's LacamSearch (LaCAM, Okumura, AAAI-23: its first solution, under a node
// budget) and refined by the same package's LnsRefiner (the LNS of "Engineering LaCAM*",
// AAMAS-24) on what is left of it, so the window each step executes is a stretch of a plan that
// sees to the end, where stages 1-5 see H steps. A guide that does not fit its budget is absent
// (the stages plan) and tried again after a back-off.
#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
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
    // The search's own options (LacamOptions, as `lacam` and `lacam_star` read them): LaCAM's
    // first solution by default; `refiners` and `refine_max_subset` also shape the guide's LNS.
    options_ = baselines::LacamOptions::read(params);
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
    retry_at_ = 0;
    wait_ = backoff_;
    totals_ = Totals{};
  }

  bool window(const StageContext& ctx, PathTable& paths, const Budget& budget) override {
    const int n = int(ctx.current.size());
    if (!std::equal(ctx.goals.begin(), ctx.goals.end(), instance_.goals.begin(),
                    instance_.goals.end())) {  // new goals (lifelong): the guide is void
      instance_.goals.assign(ctx.goals.begin(), ctx.goals.end());
      dist_.reset();
      lns_.clear();
      plan_.clear();
      retry_at_ = 0;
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
    if (plan_.empty()) {
      if (ctx.t < retry_at_ || !search(ctx, capped)) return false;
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
    return j;
  }

 private:
  // The step's budget with the stage reserve kept (under a per-step time limit the merge and a
  // fallback must still fit); without one, the run's deadline only.
  static Budget reserved(const Budget& budget) {
    Budget b = budget;
    if (const auto d = b.deadline(); d && b.has_step_time_limit())
      b.with_deadline(*d - std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double, std::milli>(stage_reserve_ms(b))));
    return b;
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
    if (r.status != Status::solved) {
      ++totals_.searches_failed;
      retry_at_ = ctx.t + wait_;
      wait_ = wait_ >= (1 << 20) ? wait_ : 2 * wait_;
      return false;
    }
    plan_ = LnsRefiner::to_paths(instance_, r.solution);
    int64_t soc = 0;
    for (const Path& p : plan_) soc += LnsRefiner::cost(p);
    if (totals_.first_soc < 0) totals_.first_soc = soc;
    return true;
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
      outcomes_[size_t(r)] = lns_[size_t(r)].refine(plan_, s, max_subsets_, max_subset_, budget);
    });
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
  int backoff_ = 8;
  baselines::LacamOptions options_;  // LaCAM's defaults: the first solution

  // Run state.
  Instance instance_;  // starts = C_t (the LNS plans from there), the goals
  std::shared_ptr<DistanceTable> dist_;
  std::vector<Path> plan_;  // per agent, from C_t, trimmed at its final arrival
  std::vector<LnsRefiner> lns_;
  std::vector<LnsRefiner::Outcome> outcomes_;
  int retry_at_ = 0;
  int wait_ = 8;
  struct Totals {
    int64_t searches = 0;
    int64_t searches_failed = 0;
    int64_t abandoned = 0;  // guides the executed step left (a refined window, a fallback)
    int64_t guided_steps = 0;
    int64_t rounds = 0;
    int64_t improvements = 0;
    int64_t first_soc = -1;
    int64_t saved = 0;  // SOC the LNS removed from the guides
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
                   {"anytime", "true"}, {"scatter", "true"}, {"pibt_runs", "10"},
                   {"random_insert_prob", "0.01"}, {"refine", "true"}, {"refine_max_subset", "8"},
                   {"priority_divisor", "10000"})

}  // namespace mapfbench::fhhf
