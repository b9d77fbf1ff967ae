experiment: evaluate
settings: {networks: rig.yaml}
grid:
  quick: [true, false]
seeds: [1, 2, 3]
