# When can pixels not recover depth? The second paper's Table 2 row (SRC pixels -> ball)
# under each condition that could explain its 14 cm: detection noise (shared with the
# teacher's triangulation or not), camera noise (sim_noisy), the head fixating each ball,
# the iCub's small baseline, a humanoid's head over the shoulder (docs/experiments.md, "Pointing: when
# pixels do not recover depth"). 6 conditions x 4 rigs x 3 seeds = 72 points at quick
# sizes, about 12 minutes on two cores.
#   eyehand sweep assets/sweeps/pointing_depth_conditions.yaml --out out/pointing_depth --jobs 2
experiment: pointing reproduce
settings: {quick: true}
list:
  - {}
  - {detection_noise: 1.0}
  - {detection_noise: 2.0}
  - {detection_noise: 1.0, teacher_own_detection: true}
  - {detection_noise: 2.0, teacher_own_detection: true}
  - {fixate_each: true}
seeds: [1, 2, 3]
rigs: [../rigs/sim_head_in_front.yaml, ../rigs/sim_noisy.yaml, ../rigs/sim_icub_baseline.yaml, ../rigs/sim_head_over_shoulder.yaml]
