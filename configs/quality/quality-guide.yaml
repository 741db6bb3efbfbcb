# The guide of fhhf_plus (the `lacam_star` guide: a whole plan past the horizon, LaCAM* under a
# node budget, its search spread over the spare time of several steps, kept while followed and
# LNS-refined every step; docs/quality.md, "The guide") against the same without it and with its
# search on one step, on the settings off the warehouse where the window alone falls short:
# random-32-32-10 N = 150 / 300, room-32-32-4 N = 68, den312d N = 244, random-64-64-10 N = 500,
# ht_chantry N = 746. fhhf_plus (its defaults) against lacam_star at the matched budget: the
# per-map configs. Scenarios random-1..5: 30 instances x 2 = 60 runs.
include: quality-common.yaml
name: quality-guide
maps:
  - {path: '${MAPF_BENCH_DIR}/maps/random-32-32-10.map', agents: [150, 300]}
  - {path: '${MAPF_BENCH_DIR}/maps/room-32-32-4.map', agents: [68]}
  - {path: '${MAPF_BENCH_DIR}/maps/den312d.map', agents: [244]}
  - {path: '${MAPF_BENCH_DIR}/maps/random-64-64-10.map', agents: [500]}
  - {path: '${MAPF_BENCH_DIR}/maps/ht_chantry.map', agents: [746]}
planners:
  - planner: fhhf_plus
    label: 'fhhf_plus-no_guide'
    params: {guide: none}
  - planner: fhhf_plus
    label: 'fhhf_plus-one_step_guide'
    params: {guide.search_steps: 0}
