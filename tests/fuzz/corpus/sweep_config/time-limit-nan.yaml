maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
time_limit_s: .nan
planners: [{planner: pibt}]
