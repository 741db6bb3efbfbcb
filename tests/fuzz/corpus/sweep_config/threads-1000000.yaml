maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
threads: 1000000
planners: [{planner: pibt}]
