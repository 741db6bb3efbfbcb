# den312d, N = 244 (10 % of its free cells): 5 instances x 4 = 20 runs.
include: quality-common.yaml
name: quality-den312d
maps: ['${MAPF_BENCH_DIR}/maps/den312d.map']
agents: [244]
