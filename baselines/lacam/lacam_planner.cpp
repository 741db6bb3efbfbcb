// The `lacam` and `lacam_star` planners: one LacamSearch under two names (LaCAM, AAAI-23, stopping
// at the first solution, with the defaults Kei18/lacam2 runs with; engineered anytime LaCAM*,
// IJCAI-23/AAMAS-24, whose defaults are the ones Kei18/lacam3 runs with: its main.cpp and its
// published experiment configurations).
#include "baselines/lacam/lacam_search.hpp"
#include "mapfbench/registry.hpp"

namespace mapfbench::baselines {
namespace {

class LacamPlanner final : public Planner {
 public:
  LacamPlanner(Params& params, const Context& ctx)
      : options_(LacamOptions::read(params)), seed_(ctx.seed) {}

  Capabilities capabilities() const override {
    return {options_.anytime, false,
            options_.pibt_runs > 1 || (options_.anytime && options_.refine)};
  }

  PlanResult solve(const Instance& instance, const Budget& budget, Observer& obs) override {
    LacamSearch search(instance, options_, seed_);
    return search.run(budget, obs);
  }

 private:
  LacamOptions options_;
  uint64_t seed_;
};

}  // namespace

MAPFBENCH_REGISTER(Planner, LacamPlanner, "lacam",
                   "LaCAM (Okumura, AAAI-23) as Kei18/lacam2 runs by default: first solution, "
                   "PIBT with swap, other engineering options off")
MAPFBENCH_REGISTER(Planner, LacamPlanner, "lacam_star",
                   "LaCAM* (Okumura, IJCAI-23) anytime, with the Engineering LaCAM* options "
                   "(AAMAS-24) on",
                   LacamOptions::star_defaults())

}  // namespace mapfbench::baselines
