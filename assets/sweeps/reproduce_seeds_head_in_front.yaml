# reproduce_seeds.yaml on the rig's first geometry, the head in front of the arm (assets/
# rigs/sim_head_in_front.yaml), the documented negative result: the first paper's
# experiments at full size over ten seeds (docs/experiments.md, "Rig geometry"). About 13 minutes
# on two cores.
#   eyehand sweep assets/sweeps/reproduce_seeds_head_in_front.yaml --out out/sweep_head_in_front --jobs 2
experiment: reproduce
settings: {}
seeds: {from: 1, count: 10}
rigs: [../rigs/sim_head_in_front.yaml]   # relative to this file
slurm: {time: "01:00:00", memory: 2G, cpus: 2, points_per_task: 1}
