# ht_chantry, N = 746 (10 % of its free cells): 5 instances x 4 = 20 runs.
include: quality-common.yaml
name: quality-ht_chantry
maps: ['${MAPF_BENCH_DIR}/maps/ht_chantry.map']
agents: [746]
