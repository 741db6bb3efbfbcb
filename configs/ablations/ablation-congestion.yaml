# Stage 5 swapped: enlarge-and-retry (paper) vs none (a failed group goes straight to the
# fallback). 60 instances x 2 x 2 = 240 runs: each
# also with fhhf_plus (the same stages plus windowed LNS refinement).
include: ablation-common.yaml
name: ablation-congestion
planners:
  - planner: fhhf
    label: 'fhhf-{congestion}'
    params: {congestion: [enlarge, none]}
  - planner: fhhf_plus
    label: 'fhhf_plus-{congestion}'
    params: {congestion: [enlarge, none]}
