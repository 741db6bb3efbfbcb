maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
seeds: {from: 18446744073709551615, count: 2}
planners: [{planner: pibt}]
