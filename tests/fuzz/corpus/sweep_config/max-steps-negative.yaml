maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
planners:
  - planner: pibt
    params: {max_steps: -1}
