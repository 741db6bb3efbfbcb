maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2, 4]
seeds: [0, 1]
planners: [{planner: pibt}]
