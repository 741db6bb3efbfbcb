# What each of fhhf_plus's departures from the paper's fhhf contributes on random-64-64-10,
# N = 500:
# fhhf_plus, then with one of them undone (no refinement, the paper's PIBT resolver, H = 10), the
# earlier defaults (H = 20, 32 refinement iterations per step), and with the LaCAM group resolver
# added between prioritized planning and PIBT, and without the horizon ramp (every step, the
# first too, plans 25 steps), and without the `lacam_star` guide (a whole plan past the horizon,
# a default), with its search on one step instead of spread over several, and with its work per
# step unbounded (no expansion counts).
# Scenarios random-1..3: 3 instances x 11 = 33 runs (fhhf itself: quality-random-64.yaml).
include: quality-common.yaml
name: quality-ablation-random-64
maps: ['${MAPF_BENCH_DIR}/maps/random-64-64-10.map']
scenarios: {files: '${MAPF_BENCH_DIR}/scen/{map}-random-*.scen', first: 3}
agents: [500]
planners:
  - planner: fhhf_plus
  - planner: fhhf_plus
    label: 'fhhf_plus-no_refiner'
    params: {refiner: none}
  - planner: fhhf_plus
    label: 'fhhf_plus-pibt_resolver'
    params: {resolver: pibt}
  - planner: fhhf_plus
    label: 'fhhf_plus-H10'
    params: {horizon: 10}
  - planner: fhhf_plus
    label: 'fhhf_plus-H20'
    params: {horizon: 20}
  - planner: fhhf_plus
    label: 'fhhf_plus-iter32'
    params: {refiner.iterations: 32}
  - planner: fhhf_plus
    label: 'fhhf_plus-no_ramp'
    params: {ramp_horizon: 0}
  - planner: fhhf_plus
    label: 'fhhf_plus-lacam_resolver'
    params: {resolver.second: first_then, resolver.second.first: lacam,
             resolver.second.second: pibt}
  - planner: fhhf_plus
    label: 'fhhf_plus-no_guide'
    params: {guide: none}
  - planner: fhhf_plus
    label: 'fhhf_plus-one_step_guide'
    params: {guide.search_steps: 0}
  - planner: fhhf_plus
    label: 'fhhf_plus-unbounded_guide'
    params: {guide.lns_expansions: -1, guide.search_refine_expansions: -1}
