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
  - planner: fhhf_plus
  - planner: windowed
