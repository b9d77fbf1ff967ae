# The second paper's experiment at its size (50 restarts per learner) over ten seeds, on
# the default rig and the iCub-like rig: every number as mean and standard deviation over
# the seeds, each learner's restart spread beside it (docs/experiments.md, "Pointing").
#   eyehand sweep assets/sweeps/pointing_seeds.yaml --out out/pointing_seeds --jobs 2
experiment: pointing reproduce
settings: {}
seeds: {from: 1, count: 10}
rigs: [../rigs/sim.yaml, ../rigs/icub_like.yaml]   # relative to this file
slurm: {time: "01:00:00", memory: 2G, cpus: 2, points_per_task: 1}
