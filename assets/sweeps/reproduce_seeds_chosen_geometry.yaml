# reproduce_seeds.yaml on the geometry `eyehand geometry` chose (assets/rigs/
# sim_chosen_geometry.yaml): the first paper's experiments at full size over ten seeds
# (README.md, "Rig geometry"). About 7 minutes on two cores.
#   eyehand sweep assets/sweeps/reproduce_seeds_chosen_geometry.yaml --out out/sweep_chosen --jobs 2
experiment: reproduce
settings: {}
seeds: {from: 1, count: 10}
rigs: [../rigs/sim_chosen_geometry.yaml]   # relative to this file
slurm: {time: "01:00:00", memory: 2G, cpus: 2, points_per_task: 1}
