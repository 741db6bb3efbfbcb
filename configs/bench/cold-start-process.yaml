# configs/bench/cold-start.yaml with every run in its own forked child (isolation: process).
include: cold-start.yaml
name: cold-start-process
isolation: process
