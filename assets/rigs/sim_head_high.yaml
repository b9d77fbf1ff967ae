# A further candidate of `eyehand geometry` (docs/experiments.md, "Rig geometry"): the search run again
# holding arm_joint_3 too. The head stands higher, its cameras' centre at (1.0, 1.0, 2.4) m,
# and the arm holds arm_joint_3 at 135 deg as well as arm_joint_5 at 0. Stage 2 comes out
# below the paper's error on both joints; stage 1 worse than on the default rig. Not the
# default: the pointing experiment's box and the hand-eye tests are not placed for it.
# Everything else is sim.yaml's.
# Units: SI and radians. Relative paths resolve against this file's folder.
name: sim_head_high
seed: 1                  # every random draw (render noise, ...) derives from it
tick: 0.040              # control tick, s (25 Hz, as in the papers)
stale_tolerance: 0.020   # max |joint stamp - frame stamp| within one observation, s

model: ../urdf/eyehand_rig.urdf   # the robot, whatever drives it (kinematics, viewers, the sim backend)
fixed_joints:
  head_post_joint: {xyz: [1.0, 1.0, 0.85], rpy: [0, 0, -2.00451]}   # cameras' centre at (1.0, 1.0, 2.4) m
home:
  arm_joint_5: 0.0       # rad: the hand's LED side faces the head
  arm_joint_3: 2.35619449 # rad, 135 deg (the experiments' home: 90 deg)

backends:
  sim:                   # shared by every component with "backend: sim"
    physics:
      substeps: 10       # physics steps per tick (0.004 s each at a 0.040 s tick)
    render:
      noise_stddev: 0.0  # Gaussian sensor noise, intensity levels (0-255); seeded from seed
      msaa_samples: 0
    target:              # the blue target LED placed by TargetPlacer
      radius: 0.006      # m: smaller than the hand LED, so that a reached target hides inside it
      rgba: [0.1, 0.2, 1.0, 1.0]

components:
  arm:
    backend: sim
    joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7]
  head:
    backend: sim
    joints: [head_pan_joint, head_tilt_joint]
  gripper:
    backend: sim
    joints: [gripper_finger_left_joint, gripper_finger_right_joint]
  stereo:
    backend: sim
    left_frame: camera_left_optical_frame
    right_frame: camera_right_optical_frame
    width: 640           # pixels
    height: 480
    fx: 686.2            # pixels (HFOV ~50 deg at 640 px, a Bumblebee2 with 3.8 mm lenses)
    fy: 686.2
    cx: 319.5
    cy: 239.5
