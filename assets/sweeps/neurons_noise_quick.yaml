# Neurons per dimension N on the clean and the noisy simulated rig, three seeds each
# (2 x 2 x 3 = 12 points at quick sizes).
#   eyehand sweep assets/sweeps/neurons_noise_quick.yaml --out out/sweep_neurons --jobs 2
experiment: reproduce
settings: {quick: true}
grid:
  neurons: [8, 10]
seeds: [1, 2, 3]
rigs: [../rigs/sim_head_in_front.yaml, ../rigs/sim_noisy.yaml]   # one geometry, without and with camera noise
