# FHHF at warehouse density: warehouse-20-40-10-2-2 with the 10,000-agent scenarios
# (scen-10k), N = 2000 / 4000 / 7000 / 10000, 2 threads, against `lacam`'s first solution.
# Bars (docs/fhhf.md, "At scale"): solved, step p99 <= 100 ms at 10,000 agents, TNBE <= 0.1 x
# lacam's, per-step cost close to linear in N. 4 N x 3 scenarios x 2 planners = 24 runs.
name: scale-density
maps: ['${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-2.map']
scenarios: {files: '${MAPF_BENCH_DIR}/scen-10k/{map}-10000agents-*.scen', first: 3}
agents: [2000, 4000, 7000, 10000]
repeats: 1
horizons: [10]
time_limit_s: 300
threads: 2
planners:
  - planner: fhhf
    label: fhhf
  - planner: lacam
    label: lacam
