# The hand-eye paper's rig on someone else's arm: the KUKA KR5 sixx R650 of Debian's
# dart-doc (tools/deps.txt), with eyehand's pan-tilt stereo head on its floor post beside
# the arm and a red marker on the flange, both composed into one model by attach:.
# docs/your-own-robot.md, "Bring your own robot", walks through it. Units: SI and radians.
# Keys: docs/rig-file-reference.md.
#
# The experiments' roles on this robot (its experiments: section below):
#   arm group: arm; experiment joints: shoulder_pitch (joint 0) and elbow_pitch (joint 1),
#     both about the arm's horizontal axis, so the hand moves in the world's x-z plane;
#     the others held at home: below. Range with the marker in view from the head's
#     start: shoulder_pitch [0.0, 0.8], elbow_pitch [-1.6, -0.8] rad (the marker's fixating
#     pan then spans [-13, 14] deg, its tilt [-39, -24] deg; 1.41 to 1.61 m away).
#   gaze joints: head_pan_joint (pan, about world z) and head_tilt_joint (tilt); the head
#     looks along the post's +x at pan = tilt = 0, and positive pan turns it left, positive
#     tilt up (assets/README.md, "The head"). Start: pan 0, tilt -0.51 rad (the marker at home).
#   hand marker: link hand_marker (attach: hand below), 12 mm red sphere, 42 mm beyond the
#     palm frame along the flange's axis.
#   cyclopean optical frame: camera_optical_frame (on the pan and tilt axes' intersection).
#   pointing arm: the arm group's six joints; shoulder link: bicep (shoulder_pitch's child);
#     reach from the shoulder_pitch axis to the marker about 0.70 m.
name: kr5_pan_tilt
seed: 1
tick: 0.040

model: "/usr/share/doc/dart/data/urdf/KR5/KR5 sixx R650.urdf"
# That URDF lays the arm along world +y (its fixed world joint: 0.5 m along -y, then
# -1.57 rad about x). The inverse of that joint stands it upright, its base on the ground.
base: {xyz: [0, 0, 0.5], rpy: [1.5707963267948966, 0, 0]}
attach:
  head:     # eyehand's head on its post, 1.25 m to the arm's right, turned to face its workspace
    model: ../urdf/pan_tilt_head.urdf
    parent: world
    xyz: [0.45, -1.25, 0]       # the post's foot on the floor, m
    rpy: [0, 0, 1.6506]         # pan = 0 looks along (-0.08, 1.0, 0): at the hand's plane, y = 0
  hand:     # the marker the KR5 lacks, on the flange
    model: ../urdf/hand_marker.urdf
    parent: palm
    xyz: [0.042, 0, 0]          # the palm's flange face is at x = 0.028; the sphere's radius 0.012
home:       # where the experiments hold the joints they do not move, and where the rig starts
  shoulder_pitch: 0.4
  elbow_pitch: -1.2
  wrist_pitch: 0.8              # the flange level, its marker facing +x
  head_tilt_joint: -0.51        # the cameras look down at the hand at home

# The roles above, for the experiments (README, "Run the experiments on your robot").
experiments:
  arm:
    group: arm
    joints: [shoulder_pitch, elbow_pitch]     # joint 0 and joint 1
    home: {}                                  # the others: the top-level home: above
    stage1: {lower: [0.0, -1.6], upper: [0.8, -0.8], start: [0.4, -1.2]}
    stage2: {lower: [0.0, -1.6], upper: [0.8, -0.8]}
  gaze:
    group: head
    pan: head_pan_joint
    tilt: head_tilt_joint
    start: [0.0, -0.51]                       # the marker at home
    optical_frame: camera_optical_frame
  hand_marker: {link: hand_marker, color: red}    # radius: its sphere, 12 mm
  target_marker: {radius: 0.006, color: blue}
  # No pointing: the arm has six joints, the pointing teacher moves seven.

backends:
  sim:
    physics:
      self_collision: adjacent_excluded

components:
  arm:
    backend: sim
    joints: [shoulder_yaw, shoulder_pitch, elbow_pitch, elbow_roll, wrist_pitch, wrist_roll]
  head:
    backend: sim
    joints: [head_pan_joint, head_tilt_joint]
  stereo:
    backend: sim
    left_frame: camera_left_optical_frame
    right_frame: camera_right_optical_frame
    width: 640                  # pixels, as eyehand's own head (a Bumblebee2 with 3.8 mm lenses)
    height: 480
    fx: 686.2
    fy: 686.2
    cx: 319.5
    cy: 239.5
