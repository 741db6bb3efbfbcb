include: cycle-a.yaml
