maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
planners:
  - planner: fhhf
    params: {grouper.radius: -1}
