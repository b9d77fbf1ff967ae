# reproduce_seeds.yaml on a further candidate of `eyehand geometry` (assets/rigs/
# sim_head_high.yaml: the head higher, arm_joint_3 held at 135 deg too): the first
# paper's experiments at full size over ten seeds (docs/experiments.md, "Rig geometry"). About
# 6 minutes on two cores.
#   eyehand sweep assets/sweeps/reproduce_seeds_head_high.yaml --out out/sweep_head_high --jobs 2
experiment: reproduce
settings: {}
seeds: {from: 1, count: 10}
rigs: [../rigs/sim_head_high.yaml]   # relative to this file
slurm: {time: "01:00:00", memory: 2G, cpus: 2, points_per_task: 1}
