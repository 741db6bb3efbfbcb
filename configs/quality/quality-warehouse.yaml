# warehouse-20-40-10-2-2, N = 300 / 600 / 900: 15 instances x 4 = 60 runs.
include: quality-common.yaml
name: quality-warehouse
maps: ['${MAPF_BENCH_DIR}/maps/warehouse-20-40-10-2-2.map']
agents: [300, 600, 900]
