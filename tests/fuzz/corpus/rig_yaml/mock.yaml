# A mock rig: no physics, no OpenGL. Joints follow commands through first-order
# dynamics; the stereo camera draws the hand LED (red) and the target (blue) as
# discs where a toy model of the rig puts them. For testing control loops and
# their error paths: uncomment a "faults:" entry to inject one.
name: mock
seed: 1
tick: 0.040

backends:
  mock:
    shoulder: [0.25, 0.0, 0.80]   # m, world frame of the toy two-link arm
    upper_arm: 0.30               # m
    forearm: 0.30                 # m
    head: [-0.20, 0.0, 1.25]      # m, midpoint of the two eyes

components:
  arm:
    backend: mock                 # joints default to arm_joint_1..7
    time_constant: 0.05           # s
    # faults:
    #   latency_ticks: 2          # states arrive two ticks late (observe() says kStale)
    #   noise_stddev: 0.001       # rad, Gaussian on measured positions
    #   freeze_after_ticks: 100   # state stops updating (same sequence number)
    #   fail_after_ticks: 200     # read/write return kDeviceError
  head:
    backend: mock                 # head_pan_joint, head_tilt_joint
    time_constant: 0.03
  gripper:
    backend: mock
  stereo:
    backend: mock
    width: 640
    height: 480
    fx: 686.2
    fy: 686.2
    led_radius: 0.01              # m
    # faults:
    #   drop_every: 10            # every 10th frame missing (kNoData)
    #   duplicate_every: 7        # every 7th frame repeats the previous one (kStale)
    #   drop_probability: 0.01
    #   noise_stddev: 2.0         # pixel noise, intensity levels
