maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
isolation: process
memory_limit_mb: 4294967296
planners: [{planner: pibt}]
