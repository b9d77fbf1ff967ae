# The default rig: the simulated eyehand rig (Bullet physics + headless EGL renderer), with
# the geometry `eyehand geometry` chose (docs/experiments.md, "Rig geometry"): the head stands beside the
# arm, and the arm holds arm_joint_5 at 0. sim_head_in_front.yaml is the URDF's own placement.
# Every command's --rig takes a file like this one; a hardware rig differs only in
# the "backend:" lines and their parameters (see hw_example.yaml).
# Units: SI and radians. Relative paths resolve against this file's folder.
name: sim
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
# What the experiments use of this robot (README, "Run the experiments on your robot").
# Angles in rad (degrees in the comments), written to 17 digits so that they are the
# values the papers' ranges give.
experiments:
  arm:
    group: arm
    joints: [arm_joint_2, arm_joint_4]    # the papers' joint 0 (shoulder) and joint 1 (elbow)
    home: {arm_joint_3: 1.5707963267948966, arm_joint_5: 1.5707963267948966, arm_joint_6: -0.52359877559829882}
                                          # 90, 90, -30 deg (the top-level home: holds arm_joint_5 at 0)
    stage1:                               # stage 1's motion, and where `track` starts it
      lower: [-0.6981317007977318, 0.7853981633974483]   # -40, 45 deg
      upper: [0.5235987755982988, 1.6580627893946132]    # 30, 95 deg
      start: [-0.08726646259971647, 1.2217304763960306]  # -5, 70 deg
    stage2:                               # stage 2's origins and the reaching targets
      lower: [-0.6981317007977318, 0.7853981633974483]
      upper: [0.5235987755982988, 1.6580627893946132]
  gaze:
    group: head
    pan: head_pan_joint
    tilt: head_tilt_joint
    start: [0.0, -0.3490658503988659]     # 0, -20 deg: the hand mid-range is below the horizon
    optical_frame: camera_optical_frame   # cyclopean, on the pan and tilt axes
    mount: head_post_joint                # the fixed joint `eyehand geometry` moves
  hand_marker: {link: hand_led, color: red}     # radius: the link's sphere, 12 mm
  target_marker: {radius: 0.006, color: blue}   # backends.sim.target below
  pointing:
    joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7]
    home: [0.0, -0.0872664626, 1.5707963268, 1.2217304764, 1.5707963268, -0.5235987756, 0.0]  # the IK's seed: elbow bent
    start_target: [1.40, -0.75, 1.35]     # every solve starts from the solution for this point
    shoulder: arm_joint_2                 # its frame's origin, on arm_joint_1's axis
    reach: 0.98                           # m from the shoulder
    projection_radius: 0.95               # balls beyond reach are aimed at on this sphere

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
