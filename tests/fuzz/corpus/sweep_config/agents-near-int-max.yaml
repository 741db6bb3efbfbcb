maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: {from: 2147483600, to: 2147483647, step: 100}
planners: [{planner: pibt}]
