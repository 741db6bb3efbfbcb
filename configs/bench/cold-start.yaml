# Cold-start parity: five repeats of the same instances for FHHF, LaCAM and PIBT, so the first
# run of each instance can be compared with the median of its repeats (bench/cold-start.sh runs
# this config in process and with isolation: process, and prints the ratios).
# 2 maps x 2 N x 1 scenario x 5 seeds = 20 instances x 3 planners = 60 runs.
name: cold-start
maps: [../../data/maps/warehouse-small.map, ../../data/maps/random-64-64-10-seed1.map]
scenarios: {files: '../../data/scen/{map}-random-1.scen'}
agents: [50, 200]
repeats: 5
horizons: [5]
time_limit_s: 60
threads: 2
planners:
  - planner: fhhf
  - planner: lacam
  - planner: pibt
    threads: 1
