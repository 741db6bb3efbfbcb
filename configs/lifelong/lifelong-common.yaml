# What every lifelong MAPF measurement shares (docs/lifelong.md): 5,000 steps, the greedy task
# scheduler, one per-step time limit for every planner, 2 threads, and the four planners. The
# files including this one name the instances.
seeds: [0]
threads: 2
time_limit_s: 3600
step_time_limit_ms: 100
planners:
  - planner: fhhf
  - planner: pibt
  # fhhf_plus's registered defaults (H = 25, 128 refinement iterations per step) are chosen on
  # one-shot instances and fill a 100 ms step; lifelong runs take a shorter horizon and fewer
  # iterations (measured: docs/lifelong.md, "fhhf_plus for lifelong runs").
  - planner: fhhf_plus
    label: fhhf_plus-lifelong
    params: {horizon: 10, refiner.iterations: 32}
  - planner: windowed
