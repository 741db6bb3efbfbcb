# Throughput against team size on a generated warehouse (MovingAI's warehouse-20-40-10-2-2
# layout, 340 x 164 with two-cell corridors): random one-errand tasks, 1.5 x N open at once,
# N = 200 / 1,000 / 4,000, 5,000 steps.
#   build/mapfbench sweep configs/lifelong/warehouse.yaml --out results/lifelong-warehouse
#   python3 analysis/lifelong.py figure results/lifelong-warehouse --out throughput.png
include: lifelong-common.yaml
name: lifelong-warehouse
maps:
  - {generate: warehouse, shelf_cols: 20, shelf_rows: 40, shelf_length: 10, shelf_width: 2,
     corridor: 2}
agents: [200, 1000, 4000]
lifelong:
  steps: 5000
  scheduler: greedy
  tasks: {seeds: [0], errands: 1, reveal: 1.5}
