# Stage 4 swapped: adapted PIBT (paper) vs prioritized space-time A* as the group replanner.
# 60 instances x 2 x 2 = 240 runs: each
# also with fhhf_plus (the same stages plus windowed LNS refinement).
include: ablation-common.yaml
name: ablation-resolver
planners:
  - planner: fhhf
    label: 'fhhf-{resolver}'
    params: {resolver: [pibt, prioritized]}
  - planner: fhhf_plus
    label: 'fhhf_plus-{resolver}'
    params: {resolver: [pibt, prioritized]}
