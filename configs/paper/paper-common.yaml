# Shared by the paper's experiments (Li, Zanardi, Zardini, "Multi-Agent Path Finding via
# Finite-Horizon Hierarchical Factorization", Sec. III): FHHF at H in {5, 10, 15, 20} against
# LaCAM* with the matched budget (LaCAM*'s limit on a run is FHHF's total planning time on the
# same map, scenario, agents and seed: one LaCAM* run per FHHF run), 25 scenarios x 8 seeds =
# 200 runs per point, 12 threads as in the paper (set `threads` to your cores).
# The including file names the map, its scenarios and the agent counts. `ramp_horizon: 0`: every
# step plans H steps, as in the paper (fhhf's default ramps the first steps' horizon 1, 2, 4, ...
# up to H for an earlier first action).
horizons: [5, 10, 15, 20]
repeats: 8
time_limit_s: 300
threads: 12
planners:
  - planner: fhhf
    label: fhhf
    params: {ramp_horizon: 0}
  - planner: lacam_star
    label: lacam_star
    budget: {match: fhhf}
