name: mock with faults
seed: 7
tick: 0.02
stale_tolerance: 0.01
backends:
  mock: {shoulder: [0.25, 0.0, 0.80], upper_arm: 0.3, forearm: 0.3, head: [-0.2, 0.0, 1.25], shoulder_joint: 0, elbow_joint: 2}
components:
  arm:
    backend: mock
    joints: [a, b, c]
    lower: [-1, -1, -1]
    upper: [1, 1, 1]
    initial: [0, 0.5, -0.5]
    prismatic: [false, false, true]
    time_constant: 0.05
    faults: {latency_ticks: 2, noise_stddev: 0.001, freeze_after_ticks: 100, fail_after_ticks: 200}
  head: {backend: mock, time_constant: 0.03}
  eye:
    backend: mock
    kind: stereo_camera
    width: 320
    height: 240
    fx: 300
    fy: 300
    clock: host_steady
    latency: 0.05
    led_radius: 0.01
    faults: {drop_every: 10, duplicate_every: 7, drop_probability: 0.01, duplicate_probability: 0.02}
