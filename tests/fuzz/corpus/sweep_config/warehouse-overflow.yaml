maps: [{generate: warehouse, shelf_cols: 2147483647, shelf_length: 2147483647, corridor: 2147483647}]
scenarios: {generate: random}
agents: [2]
planners: [{planner: pibt}]
