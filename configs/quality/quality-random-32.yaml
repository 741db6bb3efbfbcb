# random-32-32-10, N = 150 / 300: 10 instances x 4 = 40 runs.
include: quality-common.yaml
name: quality-random-32
maps: ['${MAPF_BENCH_DIR}/maps/random-32-32-10.map']
agents: [150, 300]
