# room-32-32-4, N = 68 (10 % of its free cells): 5 instances x 4 = 20 runs.
include: quality-common.yaml
name: quality-room-32-32-4
maps: ['${MAPF_BENCH_DIR}/maps/room-32-32-4.map']
agents: [68]
