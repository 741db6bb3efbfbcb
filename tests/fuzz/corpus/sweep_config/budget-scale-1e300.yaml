maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
planners:
  - planner: pibt
  - planner: pibt
    label: m
    budget: {match: pibt, scale: 1e300}
