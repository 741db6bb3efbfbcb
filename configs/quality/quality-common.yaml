# Shared by the quality measurements of fhhf_plus (docs/quality.md): fhhf_plus (its defaults, H =
# 25) against LaCAM* given fhhf_plus's total time on the same instance (the paper's matched
# budget), with the paper's fhhf (H = 10) and LaCAM's first solution beside them for reference.
# MovingAI maps from $MAPF_BENCH_DIR, scenarios random-1..5, one seed, 2 threads (the measuring
# machine's cores). No `horizons`: each FHHF runs at its own default.
# The including file names the map and its agent counts; every instance gets 4 runs.
scenarios: {files: '${MAPF_BENCH_DIR}/scen/{map}-random-*.scen', first: 5}
repeats: 1
time_limit_s: 120
threads: 2
planners:
  - planner: fhhf_plus
  - planner: lacam_star
    budget: {match: fhhf_plus}
  - planner: fhhf
  - planner: lacam
