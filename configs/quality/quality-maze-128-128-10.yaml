# maze-128-128-10, N = 1000 (10 % of its free cells is 1481; its scenarios hold 1000):
# 5 instances x 4 = 20 runs.
include: quality-common.yaml
name: quality-maze-128-128-10
maps: ['${MAPF_BENCH_DIR}/maps/maze-128-128-10.map']
agents: [1000]
