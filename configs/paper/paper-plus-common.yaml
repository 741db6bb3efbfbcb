# The paper's protocol with fhhf_plus in place of fhhf (the -plus configs include their paper
# config, then this file, whose `planners` replaces the paper's): fhhf_plus at each horizon
# against LaCAM* given fhhf_plus's total time.
planners:
  - planner: fhhf_plus
    label: fhhf_plus
  - planner: lacam_star
    label: lacam_star
    budget: {match: fhhf_plus}
