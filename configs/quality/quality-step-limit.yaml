# fhhf_plus under a 100 ms per-step time limit on warehouse-20-40-10-2-2, N = 300 / 600 / 900,
# at its defaults (with the `lacam_star` guide, whose search is spread over the spare time of
# several steps and stops at each step's deadline minus the stage reserve) and without the guide:
# SOC/LB, step p99 and overruns. Scenarios random-1..5: 15 instances x 2 = 30 runs.
include: quality-common.yaml
name: quality-step-limit
maps: ['${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-2.map']
agents: [300, 600, 900]
step_time_limit_ms: 100
planners:
  - planner: fhhf_plus
  - planner: fhhf_plus
    label: 'fhhf_plus-no_guide'
    params: {guide: none}
