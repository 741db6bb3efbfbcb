// Parameter reading for LaCAM / LaCAM*; the doc strings are what `mapfbench list` prints.
#include "baselines/lacam/lacam_options.hpp"

#include <algorithm>

namespace mapfbench::baselines {

LacamOptions LacamOptions::read(Params& p) {
  const LacamOptions d;  // the `lacam` defaults; other names register their own
  LacamOptions o;
  o.anytime = p.get<bool>("anytime", d.anytime,
                          "LaCAM* (IJCAI-23): after the first solution keep searching with "
                          "g-values, rewiring and pruning until the budget ends (eventually "
                          "optimal); false stops at the first solution");
  o.swap = p.get<bool>("swap", d.swap,
                       "the swap operation in PIBT (LaCAM2 and LaCAM3 always run with it), so two "
                       "agents meeting head-on in a corridor pass each other at the next "
                       "branching cell");
  o.scatter =
      p.get<bool>("scatter", d.scatter,
                  "Engineering LaCAM*: before the search, collision-averse spatial paths "
                  "(at most scatter_margin longer than shortest, re-planned in passes while "
                  "collisions drop) whose next cell PIBT tries first (space utilisation)");
  o.scatter_margin =
      p.get<int>("scatter_margin", d.scatter_margin,
                 "how many steps longer than its shortest path a scatter path may be", at_least(0));
  o.pibt_runs = p.get<int>("pibt_runs", d.pibt_runs,
                           "Engineering LaCAM*: PIBT runs per expansion with different tie-breaks "
                           "(Monte-Carlo generation); the successor with the least edge cost + "
                           "heuristic is kept; runs in parallel",
                           at_least(1));
  o.restart_prob = p.get<double>("restart_prob", d.restart_prob,
                                 "probability that reaching an already known configuration pushes "
                                 "the initial configuration instead (random restart; LaCAM2 and "
                                 "LaCAM3 both run with 0.001)",
                                 in_range(0.0, 1.0));
  o.random_insert_prob =
      p.get<double>("random_insert_prob", d.random_insert_prob,
                    "Engineering LaCAM*: after the first solution, probability of expanding a "
                    "random open node instead of the newest (random node insertion: diversifies "
                    "the anytime search)",
                    in_range(0.0, 1.0));
  o.refine = p.get<bool>("refine", d.refine,
                         "Engineering LaCAM*: LNS refinement of the incumbent (re-plan random "
                         "subsets of agents with space-time A*, keep them when SOC does not "
                         "grow); anytime only");
  o.refiners = p.get<int>("refiners", d.refiners,
                          "independent refiners per refinement round, run in parallel (TBB); the "
                          "best result is kept (fixed, so results do not depend on threads)",
                          at_least(1));
  o.refine_max_subset = p.get<int>("refine_max_subset", d.refine_max_subset,
                                   "largest agent subset one LNS step re-plans (the size is drawn "
                                   "in [1, this] per pass)",
                                   at_least(1));
  o.search_iters_per_refine =
      p.get<int>("search_iters_per_refine", d.search_iters_per_refine,
                 "LaCAM* search iterations between two refinement rounds (the search and the "
                 "refiners alternate deterministically)",
                 at_least(1));
  o.priority_divisor =
      p.get<int>("priority_divisor", d.priority_divisor,
                 "the initial PIBT priority of an agent is its start distance divided by this; "
                 "0 divides by the number of agents (LaCAM2), LaCAM3 divides by 10000. Only the "
                 "order matters, and it differs only where distances exceed the divisor",
                 at_least(0));
  return o;
}

ParamDefaults LacamOptions::star_defaults(const ParamDefaults& over) {
  static const ParamDefaults kStar = {{"anytime", "true"}, {"scatter", "true"},
                                      {"pibt_runs", "10"}, {"random_insert_prob", "0.01"},
                                      {"refine", "true"},  {"priority_divisor", "10000"}};
  ParamDefaults out = over;
  for (const auto& kv : kStar)
    if (std::none_of(over.begin(), over.end(), [&](const auto& o) { return o.first == kv.first; }))
      out.push_back(kv);
  return out;
}

}  // namespace mapfbench::baselines
