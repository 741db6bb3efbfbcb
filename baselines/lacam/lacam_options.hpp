// The parameters shared by `lacam` and `lacam_star`: one search, every engineering option of
// Okumura's "Engineering LaCAM*" (AAMAS-24) a switch. The field initialisers are `lacam`'s
// defaults; `lacam_star` registers its own over them (lacam_planner.cpp).
#pragma once

#include <cstdint>
#include <limits>

#include "mapfbench/params.hpp"

namespace mapfbench::baselines {

struct LacamOptions {
  bool anytime = false;     // LaCAM*: keep refining after the first solution until the budget ends
  bool swap = true;         // PIBT with the swap operation (LaCAM2 and LaCAM3 always have it)
  bool scatter = false;     // space-utilisation paths steer PIBT (LaCAM3's "scatter")
  int scatter_margin = 10;  // how much longer than shortest a scatter path may be
  int pibt_runs = 1;        // PIBT runs per expansion, keep the best (Monte-Carlo generation)
  double restart_prob = 0.001;        // reaching a known configuration: restart from the start
  double random_insert_prob = 0.0;    // after the first solution: expand a random open node
  bool refine = false;                // LNS refinement of the incumbent (anytime only)
  int refiners = 4;                   // independent refiners per round, run in parallel
  int refine_max_subset = 30;         // the largest subset a refiner re-plans at once
  int search_iters_per_refine = 100;  // search iterations between refinement rounds
  int priority_divisor = 0;  // initial priority = start distance / this (0: / N, as LaCAM2)
  // Space-time A* expansions one refiner's pass of a refinement round may spend (a count, so
  // deterministic). Not a parameter of `lacam`/`lacam_star` (unbounded there, as published):
  // an online caller (FHHF's guide) sets it to bound the work one call of the search does.
  int64_t refine_max_expansions = std::numeric_limits<int64_t>::max();

  // Reads every option from `p` (ranges checked), with the initialisers above as the defaults
  // unless the registered name gives its own.
  static LacamOptions read(Params& p);

  // `lacam_star`'s registered defaults over the initialisers (the options Kei18/lacam3 runs
  // with), the one list every name that searches as lacam_star does registers (the planner, the
  // FHHF guide), so they cannot drift apart; `over` first (its keys replace the list's).
  static ParamDefaults star_defaults(const ParamDefaults& over = {});
};

}  // namespace mapfbench::baselines
