# The first paper's experiments at full size over ten seeds on the iCub-like rig: every number as mean and
# standard deviation over the seeds, beside the paper's; histogram-equalised against
# uniform neurons per seed. About 5 minutes on two cores (docs/batch.md, "Batch training").
#   eyehand sweep assets/sweeps/reproduce_seeds_icub_like.yaml --out out/sweep_icub_like --jobs 2
experiment: reproduce
settings: {}
seeds: {from: 1, count: 10}
rigs: [../rigs/icub_like.yaml]            # relative to this file
slurm: {time: "01:00:00", memory: 2G, cpus: 2, points_per_task: 1}
