# Stage 3 swapped: reachability grouping (paper) vs connected components of the conflict graph
# vs one group of every conflicting agent. 60 instances x 3 x 2 = 360 runs: each
# also with fhhf_plus (the same stages plus windowed LNS refinement).
include: ablation-common.yaml
name: ablation-grouper
planners:
  - planner: fhhf
    label: 'fhhf-{grouper}'
    params: {grouper: [reachability, conflict_components, single_group]}
  - planner: fhhf_plus
    label: 'fhhf_plus-{grouper}'
    params: {grouper: [reachability, conflict_components, single_group]}
