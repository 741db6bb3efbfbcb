maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: {from: 1, to: 2000000000}
planners: [{planner: pibt}]
