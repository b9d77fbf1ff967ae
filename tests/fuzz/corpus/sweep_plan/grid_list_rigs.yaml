experiment: reproduce
settings: {quick: true}
grid:
  neurons: [8, 10, 12]
list:
  - {sigma: 0.035}
  - {sigma: 0.05, eta: 0.1}
seeds: {from: 4, count: 3}
rigs: [rig.yaml, missing.yaml]
slurm: {partition: debug, time: "00:30:00", memory: 2G, cpus: 2, points_per_task: 3}
