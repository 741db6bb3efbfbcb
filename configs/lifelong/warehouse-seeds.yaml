# The generated warehouse as a family of problems: FHHF against PIBT on tasks seeds 0 to 19 at
# N = 200, 5,000 steps (docs/lifelong.md, "The generated warehouse as a family of problems").
# One tasks seed's sign can be decided by where the greedy scheduler happens to send the agents;
# this sweep reports the whole family. N = 1,000: configs/lifelong/warehouse-seeds-1000.yaml.
#   build/mapfbench sweep configs/lifelong/warehouse-seeds.yaml --out results/lifelong-seeds
#   python3 analysis/lifelong.py seeds results/lifelong-seeds --base pibt --other fhhf
name: lifelong-warehouse-seeds
seeds: [0]
threads: 2
time_limit_s: 3600
step_time_limit_ms: 100
maps:
  - {generate: warehouse, shelf_cols: 20, shelf_rows: 40, shelf_length: 10, shelf_width: 2,
     corridor: 2}
agents: [200]
lifelong:
  steps: 5000
  scheduler: greedy
  tasks: {seeds: {from: 0, count: 20}, errands: 1, reveal: 1.5}
planners:
  - planner: fhhf
  - planner: pibt
