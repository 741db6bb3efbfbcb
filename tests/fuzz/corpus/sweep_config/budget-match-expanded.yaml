maps: [tiny-10-10.map]
scenarios: {files: tiny-10-10-random-*.scen}
agents: [2]
planners:
  - planner: pibt
    label: 'pibt-{max_steps}'
    params: {max_steps: [100, 200]}
  - planner: pibt
    label: matched
    params: {swap: true}
    budget: {match: pibt-200}
