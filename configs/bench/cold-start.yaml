# Cold-start parity (bench/cold-start.sh runs this in process and with isolation: process, and
# prints the ratios): five copies of the same run, back to back, for FHHF, LaCAM and PIBT on four
# instances, so the first copy of each can be compared with the median of the others. The
# copies differ only in their time limit, which gives each its own run_id; no run comes near it.
# Copies, not seeds: FHHF's first step does different work for different seeds (up to 1.7x
# here), which would hide what this measures.
# 2 maps x 2 N x 1 scenario = 4 instances x 3 planners x 5 copies = 60 runs.
name: cold-start
maps: [../../data/maps/warehouse-small.map, ../../data/maps/random-64-64-10-seed1.map]
scenarios: {files: '../../data/scen/{map}-random-1.scen'}
agents: [50, 200]
horizons: [5]
threads: 2
planners:
  - {planner: fhhf, label: fhhf-1, time_limit_s: 60}
  - {planner: fhhf, label: fhhf-2, time_limit_s: 61}
  - {planner: fhhf, label: fhhf-3, time_limit_s: 62}
  - {planner: fhhf, label: fhhf-4, time_limit_s: 63}
  - {planner: fhhf, label: fhhf-5, time_limit_s: 64}
  - {planner: lacam, label: lacam-1, time_limit_s: 60}
  - {planner: lacam, label: lacam-2, time_limit_s: 61}
  - {planner: lacam, label: lacam-3, time_limit_s: 62}
  - {planner: lacam, label: lacam-4, time_limit_s: 63}
  - {planner: lacam, label: lacam-5, time_limit_s: 64}
  - {planner: pibt, label: pibt-1, time_limit_s: 60, threads: 1}
  - {planner: pibt, label: pibt-2, time_limit_s: 61, threads: 1}
  - {planner: pibt, label: pibt-3, time_limit_s: 62, threads: 1}
  - {planner: pibt, label: pibt-4, time_limit_s: 63, threads: 1}
  - {planner: pibt, label: pibt-5, time_limit_s: 64, threads: 1}
