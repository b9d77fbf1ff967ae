# The default rig (sim.yaml) with camera sensor noise of 6 grey levels: the chosen geometry
# measured without the flattering noise-free images (docs/experiments.md, "Reproducing the papers").
# Otherwise identical to sim.yaml; sim_noisy.yaml is the same noise with the head in front.
# Every command's --rig takes a file like this one; a hardware rig differs only in
# the "backend:" lines and their parameters (see hw_example.yaml).
# Units: SI and radians. Relative paths resolve against this file's folder.
name: sim_camera_noise
seed: 1                  # every random draw (render noise, ...) derives from it
tick: 0.040              # control tick, s (25 Hz, as in the papers)
stale_tolerance: 0.020   # max |joint stamp - frame stamp| within one observation, s

model: ../urdf/eyehand_rig.urdf   # the robot, whatever drives it (kinematics, viewers, the sim backend)
fixed_joints:
  head_post_joint: {xyz: [1.0, 1.8, 0.05], rpy: [0, 0, -1.7736]}   # cameras' centre at (1.0, 1.8, 1.6) m
home:
  arm_joint_5: 0.0       # rad: the hand's LED side faces the head
# The pointing experiment's balls: straight ahead of the arm, out of its reach (1.11 m and
# more from the shoulder). Seen from this head, the pointing arm hides none of them (the
# experiment's own box, placed for the URDF's head, loses a fifth of its draws behind it).
pointing_cube: {lo: [1.15, -0.35, 1.00], hi: [1.85, 0.35, 1.70]}

backends:
  sim:                   # shared by every component with "backend: sim"
    physics:
      substeps: 10       # physics steps per tick (0.004 s each at a 0.040 s tick)
    render:
      noise_stddev: 6.0  # Gaussian sensor noise, intensity levels (0-255); seeded from seed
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
