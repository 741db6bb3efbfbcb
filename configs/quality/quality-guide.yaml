# fhhf_plus with the `lacam_star` guide (a whole plan past the horizon, LaCAM* under a node
# budget, kept while followed and LNS-refined every step) on the settings off the warehouse where
# the window falls short: random-32-32-10 N = 150 / 300, room-32-32-4 N = 68, den312d N = 244,
# random-64-64-10 N = 500, ht_chantry N = 746. Each guided run is paired with lacam_star given
# its total time; the guide is not a fhhf_plus default (docs/quality.md, "The guide").
# Scenarios random-1..5: 30 instances x 2 = 60 runs (fhhf_plus itself: the per-map configs).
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
    label: 'fhhf_plus-guide'
    params: {guide: lacam_star}
  - planner: lacam_star
    budget: {match: fhhf_plus-guide}
