# A hardware rig: sim_head_in_front.yaml (the URDF's head placement; add sim.yaml's
# fixed_joints: and home: for a head beside the arm) with other "backend:" lines and their
# parameters; everything else (names, tick, the protocols that use it) stays. The arm and the
# gripper are ROBOTIS Dynamixel X-series servos on one bus (IDs 1-9), the head a
# FLIR / Directed Perception PTU-D46. The camera here is the mock's, so that the file runs
# against the emulators alone; on the rig replace it with the opencv backend (docs/hardware.md,
# "Real hardware": source, calibration). Without the devices, run their emulators behind the
# same paths:
#
#   build/bin/eyehand emulate dynamixel --link /tmp/eyehand_dynamixel &
#   build/bin/eyehand emulate ptu --baud 115200 --link /tmp/eyehand_ptu &
#   build/bin/eyehand probe --rig assets/rigs/hw_example.yaml
#   build/bin/eyehand probe --rig assets/rigs/hw_example.yaml --move arm_joint_2 3
#
# On the real rig follow docs/hardware.md, "Bringing up real hardware": point "port:" at the devices
# (/dev/serial/by-id/... survives replugging), find IDs and rates with eyehand scan, set the
# servos' return delay to 0 and the PTU to 115200 baud, and set each joint's sign and offset
# so that the joint angles are the URDF's. Each joint's max_velocity is the device's profile
# speed and, as no model: or group max_velocity: is given here, also the rig's step limit:
# no set point moves further than max_velocity x tick per tick.
name: lab
seed: 1
tick: 0.040                          # the camera's 25 Hz frame clock paces the loop
stale_tolerance: 0.020               # s: joint states within 20 ms of the frame

backends:
  dynamixel:
    port: /tmp/eyehand_dynamixel     # e.g. /dev/serial/by-id/usb-FTDI_..._U2D2-if00-port0
    baud: 1000000                    # the servos' (factory: 57600); eyehand scan finds it
    timeout: 0.05                    # s per transaction; expiry is a device_error naming the bus
    retries: 1
    release: false                   # true: torque off at the end (the arm falls); default: hold
    rearm: false                     # true: re-arm a servo that lost power without asking
  ptu:
    port: /tmp/eyehand_ptu           # e.g. /dev/serial/by-id/usb-FTDI_..._-if00-port0
    baud: 115200                     # set with @(115200,0,T); the factory's 9600 cannot keep a 40 ms tick
    timeout: 0.25                    # s per reply

components:
  arm:
    backend: dynamixel               # was: sim
    joints:                          # servo ID, and how its angle maps to the URDF joint
      arm_joint_1: {id: 1, sign: 1, offset: 0.0, lower: -2.96705973, upper: 2.96705973, max_velocity: 1.5}
      arm_joint_2: {id: 2, sign: 1, offset: 0.0, lower: -2.00712864, upper: 2.00712864, max_velocity: 1.5}
      arm_joint_3: {id: 3, sign: 1, offset: 0.0, lower: -2.96705973, upper: 2.96705973, max_velocity: 1.5}
      arm_joint_4: {id: 4, sign: 1, offset: 0.0, lower: -2.00712864, upper: 2.00712864, max_velocity: 1.5}
      arm_joint_5: {id: 5, sign: 1, offset: 0.0, lower: -2.96705973, upper: 2.96705973, max_velocity: 2.0}
      arm_joint_6: {id: 6, sign: 1, offset: 0.0, lower: -2.00712864, upper: 2.00712864, max_velocity: 2.0}
      arm_joint_7: {id: 7, sign: 1, offset: 0.0, lower: -2.96705973, upper: 2.96705973, max_velocity: 2.0}
  head:
    backend: ptu                     # was: sim
    joints:                          # pan first, then tilt; limits inside the unit's PN..PX, TN..TX
      head_pan_joint: {sign: 1, offset: 0.0, lower: -2.7, upper: 2.7, max_velocity: 2.0}
      head_tilt_joint: {sign: 1, offset: 0.0, lower: -0.8, upper: 0.5, max_velocity: 2.0}
  gripper:
    backend: dynamixel               # the fingers hang off the arm's bus
    joints:                          # linear fingers: gear_ratio is servo rad per finger m;
                                     # goal_current (A): current-based position mode, so that
                                     # closing on an object holds it instead of overloading
      gripper_finger_left_joint: {id: 8, prismatic: true, gear_ratio: 50.0, offset: 0.02, lower: 0.0, upper: 0.04, max_velocity: 0.1, goal_current: 0.3}
      gripper_finger_right_joint: {id: 9, prismatic: true, gear_ratio: 50.0, offset: 0.02, lower: 0.0, upper: 0.04, max_velocity: 0.1, goal_current: 0.3}
  stereo:
    backend: mock                    # was: sim; on the rig: opencv (docs/hardware.md, "Real hardware")
    clock: host_steady               # stamps on the devices' clock ...
    latency: 0.06                    # s: ... a frame's exposure this long before delivery
    width: 640
    height: 480
    fx: 686.2                        # from the calibration
    fy: 686.2
    cx: 319.5
    cy: 239.5
