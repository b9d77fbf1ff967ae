#!/usr/bin/env python3
"""Writes icub_like.urdf: an iCub-like upper body, from the iCub's published kinematics.

Plain python3 standard library, deterministic: running it twice gives byte-identical
output. No third-party model file is read or copied; every number below is written here
from the iCub project's published tables, and says where it comes from:

  [arms]  iCub Forward Kinematics - Arms, DH table "left arm v1" and "right arm v1"
          (icub-tech-iit documentation, docs/icub_kinematics/icub-forward-kinematics/
          icub-forward-kinematics-arms.md); joint ranges as iKin states them
          (robotology/icub-main, src/libraries/iKin/src/iKinFwd.cpp, iCubArm, version 1).
  [head]  iCub Forward Kinematics - Head, "V1" tables of the right and left eye (the same
          documentation, icub-forward-kinematics-head.md; its joint poses: eyes at
          (-62.81, -+34, 340.8) mm from the root); ranges as iKinFwd.cpp's iCubEye "v1".
  [root]  iCub Forward Kinematics: the root frame is on the torso pitch axis between the
          legs, z up, x backwards, y to the robot's right (icub-forward-kinematics.md);
          T_Ro0 is the same matrix in every table.
  [legs]  iCub Forward Kinematics - Legs V1: hip 119.9 mm below the root, thigh 223.6 mm,
          shin 213 mm, ankle to sole 41 mm: the root stands about 0.60 m above the floor.
  [cams]  320x240 images; fx ~ 220 px (iKinGazeCtrl's example calibration, fx 219.057 left
          and 225.904 right); the baseline is the head table's +-34 mm, 68 mm.

Every link of a DH chain is a URDF link whose frame is the DH frame just after its joint
turned; joint i's <origin> is the fixed part of DH link i-1, Rz(offset) Tz(d) Tx(a) Rx(alpha),
and its axis is that frame's z. So a URDF joint angle is the iCub's own joint angle.

Eyes: no <mimic>. The chain is eyes_tilt -> eyes_version (about the axis through the
midpoint of the eyes, carrying the cyclopean optical frame) -> one vergence joint per
eye, l_eye_vergence and r_eye_vergence, each about its eye's own axis and both positive
inward, so that commanding both to Vg/2 verges by Vg. The iCub's eye angles are then
L = version + l_eye_vergence and R = version - r_eye_vergence, exactly its
L = Vs + Vg/2, R = Vs - Vg/2 (icub-vergence-version.md); what differs is where a turned
eye sits: it swings about the midpoint instead of its own centre (34 mm x (1 - cos Vs)
along the line of sight, 34 mm x sin Vs sideways). assets/README.md says why.

Meshes: none; visuals and collisions are URDF boxes, cylinders and spheres, placed here
in the root frame at the zero posture and carried into each link's frame.

Usage: python3 generate_icub_like.py [output.urdf]   (default: icub_like.urdf beside this script)
"""

import math
import os
import sys

PI = math.pi
DEG = PI / 180.0

# ------------------------------------------------------------------ published tables
# Each DH row: (name, a m, d m, alpha rad, offset rad, lower deg, upper deg). theta = q + offset.

# [arms] left arm v1 from the root: three torso links, then the seven arm joints.
LEFT_ARM = [
    ("torso_pitch",      0.032,      0.0,      PI / 2, 0.0,        -22.0,  84.0),
    ("torso_roll",       0.0,       -0.0055,   PI / 2, -PI / 2,    -39.0,  39.0),
    ("torso_yaw",        0.0233647, -0.1433,  -PI / 2, 105 * DEG,  -59.0,  59.0),
    ("l_shoulder_pitch", 0.0,        0.10774, -PI / 2, PI / 2,     -95.5,   5.0),
    ("l_shoulder_roll",  0.0,        0.0,      PI / 2, -PI / 2,      0.0, 160.8),
    ("l_shoulder_yaw",   0.015,      0.15228, -PI / 2, 75 * DEG,   -37.0, 100.0),
    ("l_elbow",         -0.015,      0.0,      PI / 2, 0.0,          5.5, 106.0),
    ("l_wrist_prosup",   0.0,        0.1373,   PI / 2, -PI / 2,    -50.0,  50.0),
    ("l_wrist_pitch",    0.0,        0.0,      PI / 2, PI / 2,     -65.0,  10.0),
    ("l_wrist_yaw",      0.0625,    -0.016,    0.0,    0.0,        -25.0,  25.0),
]
# [arms] right arm v1 (its torso rows 0 and 1 are the left arm's).
RIGHT_ARM = LEFT_ARM[:2] + [
    ("torso_yaw",       -0.0233647, -0.1433,   PI / 2, -105 * DEG, -59.0,  59.0),
    ("r_shoulder_pitch", 0.0,       -0.10774,  PI / 2, -PI / 2,    -95.5,   5.0),
    ("r_shoulder_roll",  0.0,        0.0,     -PI / 2, -PI / 2,      0.0, 160.8),
    ("r_shoulder_yaw",  -0.015,     -0.15228, -PI / 2, -105 * DEG, -37.0, 100.0),
    ("r_elbow",          0.015,      0.0,      PI / 2, 0.0,          5.5, 106.0),
    ("r_wrist_prosup",   0.0,       -0.1373,   PI / 2, -PI / 2,    -50.0,  50.0),
    ("r_wrist_pitch",    0.0,        0.0,      PI / 2, PI / 2,     -65.0,  10.0),
    ("r_wrist_yaw",      0.0625,     0.016,    0.0,    PI,         -25.0,  25.0),
]
# [head] left eye V1 (the right eye's row eyes_tilt has d = +0.034). The last row is the
# eye's pan, here split into version and vergence (module docstring).
LEFT_EYE = LEFT_ARM[:2] + [
    ("torso_yaw",        0.00231,   -0.1933,  -PI / 2, -PI / 2,    -59.0,  59.0),
    ("neck_pitch",       0.033,      0.0,      PI / 2, PI / 2,     -40.0,  30.0),
    ("neck_roll",        0.0,        0.001,   -PI / 2, -PI / 2,    -70.0,  60.0),
    ("neck_yaw",        -0.054,      0.0825,  -PI / 2, PI / 2,     -55.0,  55.0),
    ("eyes_tilt",        0.0,       -0.034,   -PI / 2, 0.0,        -35.0,  15.0),
    ("eye_pan",          0.0,        0.0,      PI / 2, -PI / 2,    -50.0,  50.0),
]
HALF_BASELINE = 0.034  # [head] the eyes_tilt row's d: the eyes sit +-34 mm along the tilt axis

# [root] T_Ro0: the DH base frame in the root frame.
T_RO0 = [[0.0, -1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
ROOT_HEIGHT = 0.60  # [legs] 0.1199 + 0.2236 + 0.213 + 0.041 = 0.598 m, rounded

# Chosen here (not published): vergence ranges, efforts, velocities, damping, masses.
VERGENCE_RANGE_DEG = (-10.0, 30.0)  # each eye; the iCub's eye pan is +-50 deg in all
EFFORT = {"torso": 40.0, "shoulder": 20.0, "elbow": 12.0, "wrist": 4.0, "neck": 8.0, "eyes": 2.0}
VELOCITY = {"torso": 1.5, "shoulder": 2.0, "elbow": 2.0, "wrist": 3.0, "neck": 2.0, "eyes": 4.0}
DAMPING = {"torso": 2.0, "shoulder": 0.5, "elbow": 0.3, "wrist": 0.1, "neck": 0.3, "eyes": 0.02}

# Colours: iCub-like white covers and dark grey joints, nothing red-dominant but the marker.
MATERIALS = [
    ("icub_white", (0.9, 0.9, 0.88, 1.0)),
    ("icub_grey", (0.55, 0.57, 0.6, 1.0)),
    ("icub_dark", (0.18, 0.19, 0.21, 1.0)),
    ("icub_blue", (0.25, 0.35, 0.55, 1.0)),
    ("eye_black", (0.05, 0.05, 0.05, 1.0)),
    ("led_red", (1.0, 0.0, 0.0, 1.0)),  # "led..." materials are drawn emissive
]
MARKER_RADIUS = 0.012   # m, as eyehand's own hand LED
MARKER_IN_HAND = (0.085, 0.0, 0.0)  # in the hand's DH frame (x along the fingers), 28 mm clear of the fingertips


# ------------------------------------------------------------------ 4x4 helpers

def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1.0, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]]


def trans(x, y, z):
    m = identity()
    m[0][3], m[1][3], m[2][3] = x, y, z
    return m


def dh_fixed(a, d, alpha, offset):
    """The fixed part of a DH link: Rz(offset) Tz(d) Tx(a) Rx(alpha)."""
    return matmul(matmul(rot_z(offset), trans(a, 0, d)), rot_x(alpha))


def inverse(m):
    r = [[m[j][i] for j in range(3)] for i in range(3)]
    t = [-sum(r[i][k] * m[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [t[0]], r[1] + [t[1]], r[2] + [t[2]], [0.0, 0.0, 0.0, 1.0]]


def apply(m, p):
    return tuple(sum(m[i][k] * p[k] for k in range(3)) + m[i][3] for i in range(3))


def rpy(m):
    """URDF rpy (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation."""
    pitch = math.atan2(-m[2][0], math.hypot(m[0][0], m[1][0]))
    if math.hypot(m[0][0], m[1][0]) < 1e-12:  # gimbal lock: put it all in roll
        return (math.atan2(-m[1][2], m[1][1]), pitch, 0.0)
    return (math.atan2(m[2][1], m[2][2]), pitch, math.atan2(m[1][0], m[0][0]))


def num(v):
    text = "%.12g" % v
    return "0" if text in ("-0", "0") else text


def xyz_rpy(m):
    r = rpy(m)
    return 'xyz="%s %s %s" rpy="%s %s %s"' % tuple(num(v) for v in (m[0][3], m[1][3], m[2][3]) + r)


def along(p, q):
    """Pose (in the frame of p and q) of a cylinder from p to q: centre, z along q - p."""
    d = [q[i] - p[i] for i in range(3)]
    length = math.sqrt(sum(v * v for v in d))
    z = [v / length for v in d]
    helper = [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0]
    x = [helper[1] * z[2] - helper[2] * z[1], helper[2] * z[0] - helper[0] * z[2], helper[0] * z[1] - helper[1] * z[0]]
    n = math.sqrt(sum(v * v for v in x))
    x = [v / n for v in x]
    y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]]
    m = [[x[0], y[0], z[0], (p[0] + q[0]) / 2], [x[1], y[1], z[1], (p[1] + q[1]) / 2],
         [x[2], y[2], z[2], (p[2] + q[2]) / 2], [0.0, 0.0, 0.0, 1.0]]
    return m, length


# ------------------------------------------------------------------ the tree

class Robot:
    def __init__(self):
        self.links = {}    # name -> dict(pose=root_T_link at q = 0, shapes=[...], mass=..)
        self.order = []
        self.joints = []   # dicts in document order

    def link(self, name, pose):
        self.links[name] = {"pose": pose, "shapes": []}
        self.order.append(name)

    def joint(self, name, kind, parent, child, origin, axis=(0, 0, 1), limits=None, group=None):
        pose = matmul(self.links[parent]["pose"], origin)
        self.link(child, pose)
        self.joints.append({"name": name, "type": kind, "parent": parent, "child": child, "origin": origin,
                            "axis": axis, "limits": limits, "group": group})

    # Shapes are placed in base_link's frame at q = 0 and stored in their link's frame.
    def cylinder(self, link, p, q, radius, material, collide=True):
        inv = inverse(self.links[link]["pose"])
        pose, length = along(apply(inv, p), apply(inv, q))
        self.links[link]["shapes"].append(("cylinder", pose, (radius, length), material, collide))

    def box(self, link, pose, size, material, collide=True):
        self.links[link]["shapes"].append(("box", matmul(inverse(self.links[link]["pose"]), pose), size, material, collide))

    def sphere(self, link, centre, radius, material, collide=True):
        pose = matmul(inverse(self.links[link]["pose"]), trans(*centre))
        self.links[link]["shapes"].append(("sphere", pose, (radius,), material, collide))

    def origin_of(self, link):
        p = self.links[link]["pose"]
        return (p[0][3], p[1][3], p[2][3])


def dh_chain(robot, rows, parent, links, groups, first_origin):
    """Adds the revolute joints `rows` below `parent`, returning the last link and the
    fixed part of the last row (the frame after the last joint)."""
    origin = first_origin
    for (name, a, d, alpha, offset, lo, hi), child, group in zip(rows, links, groups):
        robot.joint(name, "revolute", parent, child, origin, limits=(lo * DEG, hi * DEG), group=group)
        parent = child
        origin = dh_fixed(a, d, alpha, offset)
    return parent, origin


def build():
    r = Robot()
    # The stand: base_link on the floor, x forward; the iCub root above it, turned so that
    # its x (backwards) points along -x of the stand.
    r.link("base_link", identity())
    r.joint("root_joint", "fixed", "base_link", "root_link", matmul(trans(0, 0, ROOT_HEIGHT), rot_z(PI)))
    root_in_world = r.links["root_link"]["pose"]
    to_root = inverse(root_in_world)

    torso_links = ["torso_1", "torso_2", "chest"]
    chest, _ = dh_chain(r, LEFT_ARM[:3], "root_link", torso_links, ["torso"] * 3, T_RO0)
    arm_groups = ["shoulder"] * 3 + ["elbow"] + ["wrist"] * 3
    for side, rows in (("l", LEFT_ARM), ("r", RIGHT_ARM)):
        links = [side + s for s in ("_shoulder_1", "_shoulder_2", "_upper_arm", "_elbow_1", "_forearm", "_wrist_1", "_hand")]
        hand, hand_fixed = dh_chain(r, rows[3:], chest, links, arm_groups, dh_fixed(*rows[2][1:5]))
        r.joint(side + "_hand_dh_frame_joint", "fixed", hand, side + "_hand_dh_frame", hand_fixed)
    neck_links = ["neck_1", "neck_2", "head"]
    head, tilt_origin = dh_chain(r, LEFT_EYE[3:6], chest, neck_links, ["neck"] * 3, dh_fixed(*LEFT_EYE[2][1:5]))
    tilt = LEFT_EYE[6]
    r.joint("eyes_tilt", "revolute", head, "eyes_tilt_link", tilt_origin, limits=(tilt[5] * DEG, tilt[6] * DEG), group="eyes")
    pan = LEFT_EYE[7]
    eye_frame = dh_fixed(*pan[1:5])  # the eye's DH frame: z along the line of sight, x right, y down
    # eyes_tilt row with d = 0: the midpoint of the eyes, on the tilt axis.
    r.joint("eyes_version", "revolute", "eyes_tilt_link", "eyes_version_link", dh_fixed(0.0, 0.0, tilt[3], tilt[4]),
            limits=(pan[5] * DEG, pan[6] * DEG), group="eyes")
    r.joint("cyclopean_optical_joint", "fixed", "eyes_version_link", "cyclopean_optical_frame", eye_frame)
    lo, hi = VERGENCE_RANGE_DEG
    # The left eye's d = -0.034 along the tilt axis is +0.034 along y after the row's Rx(-pi/2).
    for side, y, axis in (("l", HALF_BASELINE, (0, 0, 1)), ("r", -HALF_BASELINE, (0, 0, -1))):
        r.joint(side + "_eye_vergence", "revolute", "eyes_version_link", side + "_eye", trans(0, y, 0), axis=axis,
                limits=(lo * DEG, hi * DEG), group="eyes")
        r.joint(side + "_eye_optical_joint", "fixed", side + "_eye", side + "_eye_optical_frame", eye_frame)
    r.joint("l_hand_marker_joint", "fixed", "l_hand_dh_frame", "l_hand_marker", trans(*MARKER_IN_HAND))

    # ---- shapes at q = 0, placed in base_link's frame; root(p) is a point given in the
    # iCub's root frame (x backwards, y to the right, z up), root_box a box aligned with it.
    def root(p):
        return apply(root_in_world, p)

    def root_box(link, centre, size, material, collide=True):
        r.box(link, matmul(root_in_world, trans(*centre)), size, material, collide)

    r.box("base_link", trans(0, 0, 0.015), (0.40, 0.40, 0.03), "icub_dark")
    r.cylinder("base_link", (0, 0, 0.03), (0, 0, ROOT_HEIGHT - 0.085), 0.035, "icub_grey")
    root_box("root_link", (0.0, 0.0, -0.05), (0.10, 0.16, 0.10), "icub_grey")
    root_box("chest", (0.01, 0.0, 0.135), (0.11, 0.14, 0.19), "icub_white")
    for side in ("l", "r"):
        shoulder = r.origin_of(side + "_shoulder_2")     # the three shoulder axes meet here
        elbow = r.origin_of(side + "_elbow_1")
        elbow_end = r.origin_of(side + "_forearm")       # 15 mm on (the DH a of the elbow row)
        wrist = r.origin_of(side + "_wrist_1")
        r.cylinder(side + "_shoulder_1", r.origin_of(side + "_shoulder_1"), shoulder, 0.025, "icub_dark", collide=False)
        r.sphere(side + "_shoulder_2", shoulder, 0.034, "icub_grey", collide=False)
        r.cylinder(side + "_upper_arm", shoulder, elbow, 0.028, "icub_white")
        r.sphere(side + "_elbow_1", elbow, 0.026, "icub_dark", collide=False)
        r.cylinder(side + "_forearm", elbow_end, wrist, 0.024, "icub_white")
        r.sphere(side + "_wrist_1", wrist, 0.018, "icub_dark", collide=False)
        # Palm and fingers in the hand's DH frame (x along the fingers, the palm's plane x-y).
        hand_frame = r.links[side + "_hand_dh_frame"]["pose"]
        r.box(side + "_hand", matmul(hand_frame, trans(-0.03, 0.0, 0.0)), (0.07, 0.06, 0.025), "icub_blue")
        r.box(side + "_hand", matmul(hand_frame, trans(0.025, 0.0, 0.0)), (0.04, 0.055, 0.018), "icub_grey", collide=False)
    r.cylinder("neck_2", root((-0.008, 0.0, 0.225)), root((-0.008, 0.0, 0.29)), 0.02, "icub_dark", collide=False)
    # The head shell's front stays 20 mm behind the eyes' plane: an eye swung back by the
    # version (module docstring) stays outside it to |version| = 36 deg.
    eyes_x = apply(to_root, r.origin_of("cyclopean_optical_frame"))[0]
    r.sphere("head", root((eyes_x + 0.020 + 0.055, 0.0, 0.345)), 0.055, "icub_white")
    for side in ("l", "r"):
        centre = apply(to_root, r.origin_of(side + "_eye"))
        # The eyeball behind the optical centre (root x is backwards): the camera never sees it.
        r.sphere(side + "_eye", root((centre[0] + 0.014, centre[1], centre[2])), 0.012, "eye_black", collide=False)
    r.sphere("l_hand_marker", r.origin_of("l_hand_marker"), MARKER_RADIUS, "led_red", collide=False)
    return r


# Masses (kg), chosen for an iCub-sized upper body (about 11 kg moving).
MASSES = {
    "base_link": 15.0, "root_link": 2.0, "torso_1": 0.3, "torso_2": 0.3, "chest": 4.0,
    "neck_1": 0.1, "neck_2": 0.15, "head": 0.8, "eyes_tilt_link": 0.05, "eyes_version_link": 0.05,
    "l_eye": 0.02, "r_eye": 0.02, "l_hand_marker": 0.005,
}
for _side in ("l", "r"):
    MASSES.update({_side + "_shoulder_1": 0.15, _side + "_shoulder_2": 0.15, _side + "_upper_arm": 0.6,
                   _side + "_elbow_1": 0.1, _side + "_forearm": 0.45, _side + "_wrist_1": 0.05, _side + "_hand": 0.2})


def solid_inertia(kind, size, mass):
    """Principal moments (kg m^2) of a uniform solid in its own frame (cylinder along z)."""
    if kind == "box":
        x, y, z = size
        return (mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12)
    if kind == "cylinder":
        radius, length = size
        side = mass * (3 * radius * radius + length * length) / 12
        return (side, side, mass * radius * radius / 2)
    radius = size[0]
    return (0.4 * mass * radius * radius,) * 3


def inertial_xml(link, data):
    mass = MASSES.get(link)
    if mass is None:
        return []
    # The link's first collision shape (else its first visual) carries the mass; a link
    # without shapes gets a 20 mm sphere at its origin.
    shapes = [s for s in data["shapes"] if s[4]] or data["shapes"]
    if shapes:
        kind, pose, size, _, _ = shapes[0]
    else:
        kind, pose, size = "sphere", identity(), (0.02,)
    ixx, iyy, izz = solid_inertia(kind, size, mass)
    return ['    <inertial>',
            '      <origin %s/>' % xyz_rpy(pose),
            '      <mass value="%s"/>' % num(mass),
            '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>' % (num(ixx), num(iyy), num(izz)),
            '    </inertial>']


def geometry_xml(kind, size):
    if kind == "box":
        return '<box size="%s %s %s"/>' % tuple(num(v) for v in size)
    if kind == "cylinder":
        return '<cylinder radius="%s" length="%s"/>' % (num(size[0]), num(size[1]))
    return '<sphere radius="%s"/>' % num(size[0])


def urdf(robot):
    out = ['<?xml version="1.0"?>',
           '<!-- Generated by generate_icub_like.py: do not edit; change the generator and run it',
           '     (python3 assets/urdf/icub_like/generate_icub_like.py). An iCub-like upper body on a',
           '     fixed stand, written from the iCub\'s published kinematic tables (sources in the',
           '     generator). Frames, dimensions and signs: assets/README.md. SI units, radians. -->',
           '<robot name="icub_like">']
    for name, rgba in MATERIALS:
        out.append('  <material name="%s"><color rgba="%s %s %s %s"/></material>' % ((name,) + tuple(num(v) for v in rgba)))
    joints_by_child = {j["child"]: j for j in robot.joints}
    for link in robot.order:
        data = robot.links[link]
        body = inertial_xml(link, data)
        for kind, pose, size, material, collide in data["shapes"]:
            body += ['    <visual>', '      <origin %s/>' % xyz_rpy(pose),
                     '      <geometry>%s</geometry>' % geometry_xml(kind, size),
                     '      <material name="%s"/>' % material, '    </visual>']
            if collide:
                body += ['    <collision>', '      <origin %s/>' % xyz_rpy(pose),
                         '      <geometry>%s</geometry>' % geometry_xml(kind, size), '    </collision>']
        out += ['  <link name="%s"%s>' % (link, "" if body else "/")] + (body + ['  </link>'] if body else [])
        j = joints_by_child.get(link)
        if j is None:
            continue
        # Each joint follows its child link's element, as in eyehand_rig.urdf.
        out += ['  <joint name="%s" type="%s">' % (j["name"], j["type"]),
                '    <parent link="%s"/>' % j["parent"], '    <child link="%s"/>' % j["child"],
                '    <origin %s/>' % xyz_rpy(j["origin"])]
        if j["type"] == "revolute":
            g = j["group"]
            out += ['    <axis xyz="%s %s %s"/>' % tuple(num(v) for v in j["axis"]),
                    '    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>' % (
                        num(j["limits"][0]), num(j["limits"][1]), num(EFFORT[g]), num(VELOCITY[g])),
                    '    <dynamics damping="%s" friction="0"/>' % num(DAMPING[g])]
        out.append('  </joint>')
    out += ['</robot>', '']
    return "\n".join(out)


def main(argv):
    path = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "icub_like.urdf")
    with open(path, "w", encoding="ascii", newline="\n") as fh:
        fh.write(urdf(build()))


if __name__ == "__main__":
    main(sys.argv)
