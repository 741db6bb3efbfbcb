# A minute-long lifelong sweep on the maps shipped in data/ (no download): throughput against
# team size for every lifelong planner, 500 steps.
#   build/mapfbench sweep configs/lifelong/quick.yaml --out results/lifelong-quick
#   python3 analysis/lifelong.py table results/lifelong-quick
name: lifelong-quick
maps: [../../data/maps/warehouse-small.map, ../../data/maps/random-32-32-10-seed1.map]
agents: [20, 60, 120]
threads: 2
time_limit_s: 600
step_time_limit_ms: 100
lifelong:
  steps: 500
  scheduler: greedy
  tasks: {seeds: [0], errands: 1, reveal: 1.5}
planners:
  - planner: fhhf
  - planner: pibt
  - planner: windowed
