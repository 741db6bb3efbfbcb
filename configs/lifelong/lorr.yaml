# The five League of Robot Runners example problems (LORR_DIR: the folder holding
# random.domain/, room.domain/, warehouse.domain/, city.domain/ and game.domain/), each at its
# own team size, 5,000 steps.
#   LORR_DIR=... build/mapfbench sweep configs/lifelong/lorr.yaml --out results/lifelong-lorr
#   python3 analysis/lifelong.py table results/lifelong-lorr
include: lifelong-common.yaml
name: lifelong-lorr
lifelong:
  steps: 5000
  scheduler: greedy
  problems: ['${LORR_DIR}/*.domain/*.json']
