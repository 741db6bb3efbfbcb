# Time to first action on every MovingAI map: fhhf (its defaults, H = 10) against
# `lacam` (LaCAM2's defaults) at N = 10 % of the free cells (at most 1000), scenarios random-1..5:
# 30 maps x 5 scenarios x 2 planners = 300 runs. The ratio of interest is fhhf's TNBE over
# lacam's on the same instance (docs/fhhf.md, "At scale"). For measurements, prefer
# bench/scale/measure.py, which alternates the planners on each instance and records the load.
name: scale-maps
scenarios: {files: '${MAPF_BENCH_DIR}/scen/{map}-random-*.scen', first: 5}
repeats: 1
horizons: [10]
time_limit_s: 120
threads: 2
planners:
  - planner: fhhf
    label: fhhf
  - planner: lacam
    label: lacam
maps:
  - {path: '${MAPF_BENCH_DIR}/maps/Berlin_1_256.map', agents: [1000]}  # 47540 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/Boston_0_256.map', agents: [1000]}  # 47768 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/Paris_1_256.map', agents: [1000]}  # 47240 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/brc202d.map', agents: [1000]}  # 43151 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/den312d.map', agents: [244]}  # 2445 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/den520d.map', agents: [1000]}  # 28178 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/empty-16-16.map', agents: [25]}  # 256 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/empty-32-32.map', agents: [102]}  # 1024 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/empty-48-48.map', agents: [230]}  # 2304 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/empty-8-8.map', agents: [6]}  # 64 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/ht_chantry.map', agents: [746]}  # 7461 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/ht_mansion_n.map', agents: [895]}  # 8959 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/lt_gallowstemplar_n.map', agents: [1000]}  # 10021 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/maze-128-128-1.map', agents: [819]}  # 8191 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/maze-128-128-10.map', agents: [1000]}  # 14818 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/maze-128-128-2.map', agents: [1000]}  # 10858 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/maze-32-32-4.map', agents: [79]}  # 790 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/orz900d.map', agents: [1000]}  # 96603 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/ost003d.map', agents: [1000]}  # 13214 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/random-32-32-10.map', agents: [92]}  # 922 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/random-32-32-20.map', agents: [81]}  # 819 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/random-64-64-10.map', agents: [368]}  # 3687 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/random-64-64-20.map', agents: [327]}  # 3270 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/room-32-32-4.map', agents: [68]}  # 682 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/room-64-64-16.map', agents: [364]}  # 3646 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/w_woundedcoast.map', agents: [1000]}  # 34020 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-10-20-10-2-1.map', agents: [569]}  # 5699 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-10-20-10-2-2.map', agents: [977]}  # 9776 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-1.map', agents: [1000]}  # 22599 free cells
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-2.map', agents: [1000]}  # 38756 free cells
