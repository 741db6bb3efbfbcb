# fhhf_plus at its defaults (the `lacam_star` guide among them: a whole plan past the horizon,
# LaCAM* under a node budget, its search spread over the spare time of several steps, kept while
# followed and LNS-refined every step within a count of space-time A* expansions;
# docs/quality.md, "The guide") against lacam_star given its total time on the same instance, on
# every setting of the quality bars in one sweep. Scenarios random-1..5: 55 instances x 2 = 110
# runs (fhhf and lacam beside them: the per-map configs).
include: quality-common.yaml
name: quality-guide
# The maze and the settings the unguided fhhf_plus missed come first.
maps:
  - {path: '${MAPF_BENCH_DIR}/maps/maze-128-128-10.map', agents: [1000]}
  - {path: '${MAPF_BENCH_DIR}/maps/random-32-32-10.map', agents: [150, 300]}
  - {path: '${MAPF_BENCH_DIR}/maps/ht_chantry.map', agents: [746]}
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-2.map', agents: [300, 600, 900]}
  - {path: '${MAPF_BENCH_DIR}/maps/random-64-64-10.map', agents: [300, 500]}
  - {path: '${MAPF_BENCH_DIR}/maps/room-32-32-4.map', agents: [68]}
  - {path: '${MAPF_BENCH_DIR}/maps/den312d.map', agents: [244]}
planners:
  - planner: fhhf_plus
  - planner: lacam_star
    budget: {match: fhhf_plus}
