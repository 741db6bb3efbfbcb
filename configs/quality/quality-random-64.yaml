# random-64-64-10, N = 300 / 500: 10 instances x 4 = 40 runs.
include: quality-common.yaml
name: quality-random-64
maps: ['${MAPF_BENCH_DIR}/maps/random-64-64-10.map']
agents: [300, 500]
