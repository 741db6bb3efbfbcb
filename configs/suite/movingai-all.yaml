# The "everything" sweep: the paper's protocol (paper-common.yaml: FHHF at H in {5, 10, 15, 20}
# against LaCAM* with the matched budget) on every MovingAI map data/fetch-benchmark.sh pins (30 of
# the 33), each at three densities: 25 %, 50 % and 100 % of the agents its scenarios hold
# (MovingAI's random scenarios hold min(1000, free cells / 2) agents; the comment on each map gives
# agents per free cell). 5 random scenarios per map (what every map has), 1 seed:
# 30 maps x 3 N x 5 scenarios = 450 instances x 8 runs = 3600 runs. Meant for a cluster
# (scripts/slurm-sweep.sh); `threads` is paper-common's 12.
include: ../paper/paper-common.yaml
name: suite-movingai
scenarios: {files: '${MAPF_BENCH_DIR}/scen/{map}-random-*.scen', first: 5}
repeats: 1
maps:
  - {path: '${MAPF_BENCH_DIR}/maps/Berlin_1_256.map', agents: [250, 500, 1000]}  # 0.5, 1.1, 2.1 %
  - {path: '${MAPF_BENCH_DIR}/maps/Boston_0_256.map', agents: [250, 500, 1000]}  # 0.5, 1.0, 2.1 %
  - {path: '${MAPF_BENCH_DIR}/maps/brc202d.map', agents: [250, 500, 1000]}  # 0.6, 1.2, 2.3 %
  - {path: '${MAPF_BENCH_DIR}/maps/den312d.map', agents: [250, 500, 1000]}  # 10.2, 20.4, 40.9 %
  - {path: '${MAPF_BENCH_DIR}/maps/den520d.map', agents: [250, 500, 1000]}  # 0.9, 1.8, 3.5 %
  - {path: '${MAPF_BENCH_DIR}/maps/empty-16-16.map', agents: [32, 64, 128]}  # 12.5, 25.0, 50.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/empty-32-32.map', agents: [128, 256, 512]}  # 12.5, 25.0, 50.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/empty-48-48.map', agents: [250, 500, 1000]}  # 10.9, 21.7, 43.4 %
  - {path: '${MAPF_BENCH_DIR}/maps/empty-8-8.map', agents: [8, 16, 32]}  # 12.5, 25.0, 50.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/ht_chantry.map', agents: [250, 500, 1000]}  # 3.4, 6.7, 13.4 %
  - {path: '${MAPF_BENCH_DIR}/maps/ht_mansion_n.map', agents: [250, 500, 1000]}  # 2.8, 5.6, 11.2 %
  - {path: '${MAPF_BENCH_DIR}/maps/lt_gallowstemplar_n.map', agents: [250, 500, 1000]}  # 2.5, 5.0, 10.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/maze-128-128-1.map', agents: [250, 500, 1000]}  # 3.1, 6.1, 12.2 %
  - {path: '${MAPF_BENCH_DIR}/maps/maze-128-128-10.map', agents: [250, 500, 1000]}  # 1.7, 3.4, 6.7 %
  - {path: '${MAPF_BENCH_DIR}/maps/maze-128-128-2.map', agents: [250, 500, 1000]}  # 2.3, 4.6, 9.2 %
  - {path: '${MAPF_BENCH_DIR}/maps/maze-32-32-4.map', agents: [99, 198, 395]}  # 12.5, 25.1, 50.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/orz900d.map', agents: [250, 500, 1000]}  # 0.3, 0.5, 1.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/ost003d.map', agents: [250, 500, 1000]}  # 1.9, 3.8, 7.6 %
  - {path: '${MAPF_BENCH_DIR}/maps/Paris_1_256.map', agents: [250, 500, 1000]}  # 0.5, 1.1, 2.1 %
  - {path: '${MAPF_BENCH_DIR}/maps/random-32-32-10.map', agents: [115, 231, 461]}  # 12.5, 25.1, 50.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/random-32-32-20.map', agents: [102, 205, 409]}  # 12.5, 25.0, 49.9 %
  - {path: '${MAPF_BENCH_DIR}/maps/random-64-64-10.map', agents: [250, 500, 1000]}  # 6.8, 13.6, 27.1 %
  - {path: '${MAPF_BENCH_DIR}/maps/random-64-64-20.map', agents: [250, 500, 1000]}  # 7.6, 15.3, 30.6 %
  - {path: '${MAPF_BENCH_DIR}/maps/room-32-32-4.map', agents: [85, 171, 341]}  # 12.5, 25.1, 50.0 %
  - {path: '${MAPF_BENCH_DIR}/maps/room-64-64-16.map', agents: [250, 500, 1000]}  # 6.9, 13.7, 27.4 %
  - {path: '${MAPF_BENCH_DIR}/maps/w_woundedcoast.map', agents: [250, 500, 1000]}  # 0.7, 1.5, 2.9 %
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-10-20-10-2-1.map', agents: [250, 500, 1000]}  # 4.4, 8.8, 17.5 %
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-10-20-10-2-2.map', agents: [250, 500, 1000]}  # 2.6, 5.1, 10.2 %
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-1.map', agents: [250, 500, 1000]}  # 1.1, 2.2, 4.4 %
  - {path: '${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-2.map', agents: [250, 500, 1000]}  # 0.6, 1.3, 2.6 %
