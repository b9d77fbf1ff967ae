# Someone else's robot on the simulated rig: the KUKA KR5 sixx R650 that Debian's
# dart-doc ships (tools/deps.txt), with a stereo pair the URDF does not have, declared
# here on the world beside the arm, and a mono camera in the hand. docs/your-own-robot.md, "Bring your own robot", walks through it.
# Units: SI and radians. Keys: docs/rig-file-reference.md.
name: kr5_example
seed: 1
tick: 0.040

model: "/usr/share/doc/dart/data/urdf/KR5/KR5 sixx R650.urdf"
# That URDF lays the arm along world +y (its fixed world joint: 0.5 m along -y, then
# -1.57 rad about x). The inverse of that joint stands it upright, its base on the ground.
base: {xyz: [0, 0, 0.5], rpy: [1.5707963267948966, 0, 0]}

backends:
  sim:
    physics:
      self_collision: adjacent_excluded   # none | base | adjacent_excluded | all
    initial: {shoulder_pitch: 0.4, elbow_pitch: -1.2, wrist_pitch: 0.8}

components:
  arm:
    backend: sim
    joints: [shoulder_yaw, shoulder_pitch, elbow_pitch, elbow_roll, wrist_pitch, wrist_roll]
  stereo:
    backend: sim
    mount:
      link: world                 # or any URDF link, e.g. palm for a camera in the hand
      xyz: [1.4, -0.6, 1.1]       # midway between the eyes, m
      look_at: [0.3, 0.0, 0.45]   # a point on the optical axis; image up is world +z
    baseline: 0.12                # m
    width: 640
    height: 480
    fx: 600
    fy: 600
    cx: 319.5
    cy: 239.5
  wrist:
    kind: camera                  # a mono camera; a rig may have any number of them
    backend: sim
    mount:
      link: palm                  # moves with the hand
      xyz: [0, 0, 0.08]           # the optical centre in the palm's frame, m
      rpy: [0, 0, 0]              # looking along the palm's +z
    width: 320
    height: 240
