# The refinement stage after stage 5 (not in the paper): none (paper) vs windowed LNS, and
# windowed LNS at 8 and 128 neighbourhoods per step (fhhf_plus's default is 32).
# 60 instances x 4 = 240 runs.
include: ablation-common.yaml
name: ablation-refiner
planners:
  - planner: fhhf
    label: 'fhhf-{refiner}'
    params: {refiner: [none, window_lns]}
  - planner: fhhf_plus
    label: 'fhhf_plus-iterations'
    params: {refiner.iterations: [8, 128]}
