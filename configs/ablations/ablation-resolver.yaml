# Stage 4 swapped: adapted PIBT (paper) vs prioritized space-time A* vs LaCAM's windowed search
# (`lacam`, committed agents as obstacles) as the group replanner, and LaCAM inserted between
# fhhf_plus's prioritized planning and its PIBT (prioritized, then lacam where it fails, then pibt).
# 60 instances x (3 + 4) = 420 runs; fhhf_plus is the same stages plus windowed LNS refinement.
include: ablation-common.yaml
name: ablation-resolver
planners:
  - planner: fhhf
    label: 'fhhf-{resolver}'
    params: {resolver: [pibt, prioritized, lacam]}
  - planner: fhhf_plus
    label: 'fhhf_plus-{resolver}'
    params: {resolver: [pibt, prioritized, lacam]}
  - planner: fhhf_plus
    label: 'fhhf_plus-prioritized_lacam_pibt'
    params: {resolver.second: first_then, resolver.second.first: lacam,
             resolver.second.second: pibt}
