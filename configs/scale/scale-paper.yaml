# The paper's operating point, checked for regressions: warehouse-20-40-10-2-2, N = 900, H = 10,
# scenarios random-1..5, fhhf against `lacam`. Bars: fhhf TNBE <= 50 ms on a quiet machine,
# SOC/LB <= 1.045, step p99 <= 10 ms. 5 scenarios x 2 planners = 10 runs.
name: scale-paper
maps: ['${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-2.map']
scenarios: {files: '${MAPF_BENCH_DIR}/scen/{map}-random-*.scen', first: 5}
agents: [900]
repeats: 1
horizons: [10]
time_limit_s: 120
threads: 2
planners:
  - planner: fhhf
    label: fhhf
  - planner: lacam
    label: lacam
