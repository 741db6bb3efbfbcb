maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
seeds: {from: 9223372036854775807, count: 2}
planners: [{planner: pibt}]
