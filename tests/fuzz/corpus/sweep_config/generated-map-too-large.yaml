maps: [{generate: random, width: 100000, height: 100000}]
scenarios: {generate: random}
agents: [2]
planners: [{planner: pibt}]
