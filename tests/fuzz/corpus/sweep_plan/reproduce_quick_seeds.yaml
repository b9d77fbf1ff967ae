# The first paper's experiments at quick sizes over ten seeds: every number as mean and
# standard deviation over the seeds, beside the paper's; histogram-equalised against
# uniform neurons per seed.
#   eyehand sweep assets/sweeps/reproduce_quick_seeds.yaml --out out/sweep_seeds --jobs 2
experiment: reproduce
settings: {quick: true}
seeds: {from: 1, count: 10}
rigs: [../rigs/sim.yaml]            # relative to this file
slurm: {time: "00:30:00", memory: 2G, cpus: 1, points_per_task: 1}
