# The generated warehouse as a family of problems at N = 1,000: FHHF against PIBT on tasks
# seeds 0 to 9, 5,000 steps (docs/lifelong.md, "The generated warehouse as a family of
# problems").
#   build/mapfbench sweep configs/lifelong/warehouse-seeds-1000.yaml --out results/lifelong-seeds-1000
#   python3 analysis/lifelong.py seeds results/lifelong-seeds-1000 --base pibt --other fhhf
name: lifelong-warehouse-seeds-1000
seeds: [0]
threads: 2
time_limit_s: 3600
step_time_limit_ms: 100
maps:
  - {generate: warehouse, shelf_cols: 20, shelf_rows: 40, shelf_length: 10, shelf_width: 2,
     corridor: 2}
agents: [1000]
lifelong:
  steps: 5000
  scheduler: greedy
  tasks: {seeds: {from: 0, count: 10}, errands: 1, reveal: 1.5}
planners:
  - planner: fhhf
  - planner: pibt
