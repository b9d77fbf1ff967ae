# What a hardware rig looks like. It is sim.yaml with other "backend:" lines and
# their parameters; everything else (names, tick, the protocols that use it) stays.
# The backends named here (schunk_lwa, directed_perception_ptu, bumblebee2) are
# plugins that do not ship with eyehand: `eyehand backends` lists what is found.
# Loading this file fails with "unknown backend" until they are installed.
name: lab
seed: 1
tick: 0.040                          # the camera's 25 Hz frame clock paces the loop
stale_tolerance: 0.020               # s: joint states within 20 ms of the frame

plugin_path: [/usr/local/lib/eyehand/plugins]   # then $EYEHAND_PLUGIN_PATH

components:
  arm:
    backend: schunk_lwa              # was: sim
    port: /dev/ttyUSB0               # backend parameters, read by the plugin
    joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4, arm_joint_5, arm_joint_6, arm_joint_7]
  head:
    backend: directed_perception_ptu # was: sim
    port: /dev/ttyUSB1
    joints: [head_pan_joint, head_tilt_joint]
  gripper:
    backend: schunk_lwa              # the gripper hangs off the arm's bus
    port: /dev/ttyUSB0
    joints: [gripper_finger_left_joint, gripper_finger_right_joint]
  stereo:
    backend: bumblebee2              # was: sim
    serial: 12345678
    width: 640
    height: 480
    fx: 686.2                        # from the calibration
    fy: 686.2
    cx: 319.5
    cy: 239.5
