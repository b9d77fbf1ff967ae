# Ours beside the paper's stage 2: how many context neurons K along each arm joint the
# network seeing the origin's posture should have, on the default rig over ten seeds.
# K is chosen by the cross-validated sweep score on the training samples
# (stage2.he_conditioned.sweep_score), never by the test samples (docs/experiments.md, "Reproducing
# the papers"). 30 full runs, about 16 minutes on two cores.
#   eyehand sweep assets/sweeps/context_neurons_seeds.yaml --out out/context_neurons --jobs 2
experiment: reproduce
settings: {}
grid: {context_neurons: [2, 3, 4]}
seeds: {from: 1, count: 10}
rigs: [../rigs/sim.yaml]            # relative to this file
slurm: {time: "01:00:00", memory: 2G, cpus: 2, points_per_task: 1}
