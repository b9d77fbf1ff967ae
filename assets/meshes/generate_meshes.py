#!/usr/bin/env python3
"""Writes the visual meshes of the eyehand rig (assets/urdf/eyehand_rig.urdf).

Plain python3 standard library, deterministic: running it twice gives byte-identical
files. Every mesh is written in its link's own frame (metres), so the URDF's <visual>
origins are identities. Dimensions here must match the URDF's collision primitives;
the table DIMENSIONS below is the single list of them.

Formats: Wavefront OBJ with one shared material library (eyehand.mtl) for most links,
binary STL for the fingers, COLLADA 1.4 (.dae, with the material colour inside) for
the gripper palm and the stereo camera bar.

Usage: python3 generate_meshes.py [output_dir]   (default: the folder of this script)
"""

import math
import os
import struct
import sys

# All lengths in metres. Cylinders run along their link's z axis from z0 to z1.
DIMENSIONS = {
    "table_top": (1.2, 0.8, 0.04),      # x, y, z; top surface at z = 0.75
    # Collision only (URDF): the top's collision box reaches this far below the top
    # surface, so a fast hand cannot cross the thin slab within one physics step.
    "table_top_collision_depth": 0.30,
    "table_height": 0.75,
    "table_leg": (0.05, 0.05, 0.71),    # legs inset 0.05 from the corners
    "pedestal": (0.16, 0.20, 0.70),     # column x, y, z on the table top
    "arm_mount_height": 0.60,           # arm base axis above the table top, on the column's +x face
    "arm_base": (0.07, 0.10),           # radius, height (link z 0 .. 0.10)
    # arm links: (radius, length); each link's frame is at its proximal joint
    "arm_link_1": (0.065, 0.20),
    "arm_link_2": (0.065, 0.12),
    "arm_link_3": (0.06, 0.22),
    "arm_link_4": (0.055, 0.12),
    "arm_link_5": (0.05, 0.20),
    "arm_link_6": (0.05, 0.10),
    "arm_link_7": (0.05, 0.08),
    "gripper_palm": (0.08, 0.14, 0.06),   # box x, y, z; link z 0 .. 0.06
    "finger": (0.03, 0.015, 0.08),        # box x, y (outward), z (along the hand)
    "finger_gap": 0.015,                  # inner face offset from the palm centre at q = 0
    "head_post": (0.03, 1.37),            # radius, height (floor to the PTU base)
    "head_foot": (0.30, 0.30, 0.02),
    "ptu_base": (0.08, 0.08, 0.06),
    "ptu_pan": (0.07, 0.07, 0.025),       # turret block on the pan bearing
    "tilt_axis_above_pan_joint": 0.12,   # high enough that the tilting camera clears the turret
    "camera_bar": (0.047, 0.157, 0.036),  # Bumblebee2-like: depth, width, height
    "camera_baseline": 0.12,
    "lens": (0.011, 0.012),               # radius, protrusion
}

SEGMENTS = 32  # around every cylinder


# ---------------------------------------------------------------- geometry helpers

class Mesh:
    """Triangles with per-triangle-corner normals, grouped by material name."""

    def __init__(self):
        self.parts = []  # (material, [ (v0, v1, v2, n0, n1, n2) ... ])

    def part(self, material):
        tris = []
        self.parts.append((material, tris))
        return tris

    def triangles(self):
        for material, tris in self.parts:
            for t in tris:
                yield material, t


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(a):
    n = math.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2)
    return (a[0] / n, a[1] / n, a[2] / n)


def _flat(tris, a, b, c):
    n = _unit(_cross(_sub(b, a), _sub(c, a)))
    tris.append((a, b, c, n, n, n))


def _quad(tris, a, b, c, d):
    _flat(tris, a, b, c)
    _flat(tris, a, c, d)


def _frame(axis):
    """Maps local (u, v, w) to the named axis frame: w runs along `axis`."""
    if axis == "z":
        return lambda u, v, w: (u, v, w)
    if axis == "y":
        return lambda u, v, w: (v, w, u)
    if axis == "x":
        return lambda u, v, w: (w, u, v)
    raise ValueError(axis)


def add_box(tris, centre, size):
    cx, cy, cz = centre
    hx, hy, hz = size[0] / 2, size[1] / 2, size[2] / 2
    p = [(cx + sx * hx, cy + sy * hy, cz + sz * hz)
         for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    # index = 4*ix + 2*iy + iz
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    for a, b, c, d in faces:
        _quad(tris, p[a], p[b], p[c], p[d])


def add_rounded_box(tris, centre, size, radius, segments=6):
    """A box whose four edges parallel to z are rounded (fillet `radius`)."""
    cx, cy, cz = centre
    hx, hy, hz = size[0] / 2 - radius, size[1] / 2 - radius, size[2] / 2
    ring = []
    corners = [(hx, hy, 0.0), (-hx, hy, 0.5 * math.pi), (-hx, -hy, math.pi), (hx, -hy, 1.5 * math.pi)]
    for ox, oy, a0 in corners:
        for i in range(segments + 1):
            a = a0 + 0.5 * math.pi * i / segments
            ring.append((cx + ox + radius * math.cos(a), cy + oy + radius * math.sin(a),
                         math.cos(a), math.sin(a)))
    n = len(ring)
    top, bot = cz + hz, cz - hz
    for i in range(n):
        x0, y0, nx0, ny0 = ring[i]
        x1, y1, nx1, ny1 = ring[(i + 1) % n]
        a, b, c, d = (x0, y0, bot), (x1, y1, bot), (x1, y1, top), (x0, y0, top)
        n0, n1 = (nx0, ny0, 0.0), (nx1, ny1, 0.0)
        tris.append((a, b, c, n0, n1, n1))
        tris.append((a, c, d, n0, n1, n0))
        _flat(tris, (cx, cy, top), (x0, y0, top), (x1, y1, top))
        _flat(tris, (cx, cy, bot), (x1, y1, bot), (x0, y0, bot))


def add_cylinder(tris, radius, w0, w1, axis="z", offset=(0.0, 0.0, 0.0), segments=SEGMENTS,
                 caps=True):
    f = _frame(axis)

    def at(u, v, w):
        x, y, z = f(u, v, w)
        return (x + offset[0], y + offset[1], z + offset[2])

    for i in range(segments):
        a0 = 2 * math.pi * i / segments
        a1 = 2 * math.pi * (i + 1) / segments
        c0, s0, c1, s1 = math.cos(a0), math.sin(a0), math.cos(a1), math.sin(a1)
        p00, p10 = at(radius * c0, radius * s0, w0), at(radius * c1, radius * s1, w0)
        p11, p01 = at(radius * c1, radius * s1, w1), at(radius * c0, radius * s0, w1)
        n0, n1 = f(c0, s0, 0.0), f(c1, s1, 0.0)
        tris.append((p00, p10, p11, n0, n1, n1))
        tris.append((p00, p11, p01, n0, n1, n0))
        if caps:
            _flat(tris, at(0, 0, w1), p01, p11)
            _flat(tris, at(0, 0, w0), p10, p00)


def add_frustum(tris, r0, r1, w0, w1, axis="z", segments=SEGMENTS):
    f = _frame(axis)
    for i in range(segments):
        a0 = 2 * math.pi * i / segments
        a1 = 2 * math.pi * (i + 1) / segments
        c0, s0, c1, s1 = math.cos(a0), math.sin(a0), math.cos(a1), math.sin(a1)
        p00, p10 = f(r0 * c0, r0 * s0, w0), f(r0 * c1, r0 * s1, w0)
        p11, p01 = f(r1 * c1, r1 * s1, w1), f(r1 * c0, r1 * s0, w1)
        _quad(tris, p00, p10, p11, p01)
        _flat(tris, f(0, 0, w1), p01, p11)
        _flat(tris, f(0, 0, w0), p10, p00)


# ---------------------------------------------------------------- the rig's parts

def table():
    m = Mesh()
    tx, ty, tz = DIMENSIONS["table_top"]
    h = DIMENSIONS["table_height"]
    add_rounded_box(m.part("table_wood"), (0.0, 0.0, h - tz / 2), (tx, ty, tz), 0.03)
    lx, ly, lz = DIMENSIONS["table_leg"]
    legs = m.part("table_metal")
    for sx in (-1, 1):
        for sy in (-1, 1):
            add_box(legs, (sx * (tx / 2 - 0.05), sy * (ty / 2 - 0.05), lz / 2), (lx, ly, lz))
    return m


def pedestal():
    """A column standing on the table; the arm base is bolted to a round plate on its
    +x face, so that the arm's base axis is horizontal, like a shoulder."""
    m = Mesh()
    px, py, pz = DIMENSIONS["pedestal"]
    h = DIMENSIONS["arm_mount_height"]
    add_rounded_box(m.part("pedestal_grey"), (0.0, 0.0, pz / 2), (px, py, pz), 0.015)
    add_box(m.part("metal_dark"), (0.0, 0.0, 0.01), (px + 0.08, py + 0.08, 0.02))  # foot plate
    add_cylinder(m.part("metal_dark"), 0.085, px / 2, px / 2 + 0.012, axis="x", offset=(0.0, 0.0, h))
    return m


def arm_base():
    m = Mesh()
    r, h = DIMENSIONS["arm_base"]
    add_cylinder(m.part("arm_blue"), r, 0.0, h - 0.01)
    add_cylinder(m.part("metal_dark"), r - 0.005, h - 0.01, h)  # bearing ring
    return m


def arm_link(name, pitch_housing_at_base, roll_ring_at_top=True):
    """A link module: cylinder body, a ring at its distal joint, and for the links
    that sit on a pitch joint a transverse housing (along y) around that joint."""
    m = Mesh()
    r, length = DIMENSIONS[name]
    body = m.part("arm_blue")
    w0 = 0.0
    if pitch_housing_at_base:
        add_cylinder(m.part("arm_silver"), r, -r * 0.95, r * 0.95, axis="y")
        w0 = r * 0.5
    add_cylinder(body, r * 0.92, w0, length - 0.012)
    if roll_ring_at_top:
        add_cylinder(m.part("metal_dark"), r * 0.85, length - 0.012, length)
    return m


def finger():
    """One finger, for the left finger (pointing outward along +y); the right finger
    uses the same file rotated half a turn about z."""
    m = Mesh()
    fx, fy, fz = DIMENSIONS["finger"]
    t = m.part("finger_dark")
    add_box(t, (0.0, fy / 2, fz * 0.4), (fx, fy, fz * 0.8))
    # tapered tip: the outer face leans in so the pad stays flat on the inner side
    y_in, y_out, z0, z1 = 0.0, fy, fz * 0.8, fz
    y_tip = fy * 0.4
    hx = fx / 2
    a, b = (-hx, y_in, z0), (hx, y_in, z0)
    c, d = (hx, y_out, z0), (-hx, y_out, z0)
    e, f_ = (-hx, y_in, z1), (hx, y_in, z1)
    g, h = (hx, y_tip, z1), (-hx, y_tip, z1)
    _quad(t, a, e, f_, b)      # inner face (-y)
    _quad(t, d, c, g, h)       # leaning outer face
    _quad(t, e, h, g, f_)      # top
    _quad(t, a, b, c, d)       # bottom (hidden, closes the solid)
    _quad(t, a, d, h, e)       # -x side
    _quad(t, b, f_, g, c)      # +x side
    return m


def gripper_palm():
    m = Mesh()
    px, py, pz = DIMENSIONS["gripper_palm"]
    add_rounded_box(m.part("gripper_grey"), (0.0, 0.0, pz / 2), (px, py, pz), 0.012)
    # finger guide rail on top
    add_box(m.part("metal_dark"), (0.0, 0.0, pz + 0.003), (px * 0.5, py * 0.9, 0.006))
    return m


def head_post():
    m = Mesh()
    r, h = DIMENSIONS["head_post"]
    fx, fy, fz = DIMENSIONS["head_foot"]
    add_box(m.part("metal_dark"), (0.0, 0.0, fz / 2), (fx, fy, fz))
    add_cylinder(m.part("post_grey"), r, fz, h)
    return m


def ptu_base():
    m = Mesh()
    bx, by, bz = DIMENSIONS["ptu_base"]
    add_rounded_box(m.part("ptu_black"), (0.0, 0.0, bz / 2), (bx, by, bz), 0.01)
    add_cylinder(m.part("metal_dark"), 0.03, bz - 0.004, bz)  # pan bearing
    return m


def ptu_pan():
    """Turret on the pan bearing with a U yoke whose arms hold the tilt axis. Everything
    stays below or beside the camera bar so that it never enters the cameras' view
    when tilting within the limits."""
    m = Mesh()
    px, py, pz = DIMENSIONS["ptu_pan"]
    ht = DIMENSIONS["tilt_axis_above_pan_joint"]
    bar_w = DIMENSIONS["camera_bar"][1]
    black = m.part("ptu_black")
    add_rounded_box(black, (-0.01, 0.0, pz / 2), (px, py, pz), 0.01)
    arm_y = bar_w / 2 + 0.012
    arm_h = ht + 0.012 - pz
    for s in (-1, 1):
        add_box(black, (-0.01, s * arm_y, pz + arm_h / 2), (0.03, 0.008, arm_h))
    add_box(black, (-0.01, 0.0, pz - 0.004), (0.03, 2 * arm_y + 0.008, 0.008))
    for s in (-1, 1):  # tilt bearing caps
        add_cylinder(m.part("metal_dark"), 0.012, s * arm_y - 0.006, s * arm_y + 0.006, axis="y",
                     offset=(0.0, 0.0, ht))
    return m


def camera_bar():
    """Stereo camera in the tilt link frame: the optical centres are at x = 0,
    y = +-baseline/2 (left camera at +y), looking along +x; body and lenses lie at
    x <= 0 so that nothing of the camera itself is in front of its optical centres."""
    m = Mesh()
    dx, dy, dz = DIMENSIONS["camera_bar"]
    lr, lp = DIMENSIONS["lens"]
    b = DIMENSIONS["camera_baseline"]
    front = -0.002
    add_rounded_box(m.part("camera_body"), (front - lp - dx / 2, 0.0, 0.0), (dx, dy, dz), 0.006)
    lens = m.part("lens_black")
    for s in (-1, 1):
        add_cylinder(lens, lr, front - lp, front, axis="x", offset=(0.0, s * b / 2, 0.0))
    # tilt shaft stubs into the yoke
    add_cylinder(m.part("metal_dark"), 0.006, -dy / 2 - 0.012, dy / 2 + 0.012, axis="y",
                 offset=(front - lp - dx / 2, 0.0, 0.0))
    return m


# ---------------------------------------------------------------- materials

MATERIALS = {
    "table_wood": (0.62, 0.46, 0.30),
    "table_metal": (0.35, 0.35, 0.37),
    "pedestal_grey": (0.55, 0.56, 0.58),
    "metal_dark": (0.18, 0.18, 0.20),
    "arm_blue": (0.20, 0.38, 0.70),
    "arm_silver": (0.78, 0.79, 0.80),
    "gripper_grey": (0.45, 0.46, 0.48),
    "finger_dark": (0.12, 0.12, 0.13),
    "post_grey": (0.60, 0.60, 0.62),
    "ptu_black": (0.10, 0.10, 0.11),
    "camera_body": (0.80, 0.80, 0.78),
    "lens_black": (0.03, 0.03, 0.04),
}


def _f(x):
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s


def write_mtl(path):
    lines = ["# eyehand rig materials (written by generate_meshes.py)"]
    for name in sorted(MATERIALS):
        r, g, b = MATERIALS[name]
        lines += ["", "newmtl " + name, "Ka 0.1 0.1 0.1",
                  "Kd %s %s %s" % (_f(r), _f(g), _f(b)), "Ks 0.2 0.2 0.2", "Ns 20", "d 1", "illum 2"]
    _write_text(path, "\n".join(lines) + "\n")


def write_obj(path, mesh, mtllib="eyehand.mtl"):
    out = ["# %s (written by generate_meshes.py; metres, link frame)" % os.path.basename(path),
           "mtllib " + mtllib]
    vidx = 1
    for material, tris in mesh.parts:
        out.append("g " + material)
        out.append("usemtl " + material)
        for t in tris:
            for v in t[:3]:
                out.append("v %s %s %s" % (_f(v[0]), _f(v[1]), _f(v[2])))
            for n in t[3:]:
                out.append("vn %s %s %s" % (_f(n[0]), _f(n[1]), _f(n[2])))
            out.append("f %d//%d %d//%d %d//%d" % (vidx, vidx, vidx + 1, vidx + 1, vidx + 2, vidx + 2))
            vidx += 3
    _write_text(path, "\n".join(out) + "\n")


def write_stl(path, mesh):
    header = b"eyehand finger (generate_meshes.py), metres".ljust(80, b" ")
    tris = [t for _, t in mesh.triangles()]
    data = bytearray(header)
    data += struct.pack("<I", len(tris))
    for t in tris:
        n = _unit(_cross(_sub(t[1], t[0]), _sub(t[2], t[0])))
        data += struct.pack("<12fH", *(n + t[0] + t[1] + t[2]), 0)
    with open(path, "wb") as fh:
        fh.write(bytes(data))


def write_dae(path, mesh, name):
    """COLLADA 1.4.1 with one <triangles> block and one Phong material per part."""
    effects, materials, geoms, instances = [], [], [], []
    for i, (material, tris) in enumerate(mesh.parts):
        r, g, b = MATERIALS[material]
        effects.append(
            '    <effect id="%s-fx"><profile_COMMON><technique sid="common"><phong>'
            '<diffuse><color>%s %s %s 1</color></diffuse>'
            '<specular><color>0.2 0.2 0.2 1</color></specular><shininess><float>20</float></shininess>'
            '</phong></technique></profile_COMMON></effect>' % (material, _f(r), _f(g), _f(b)))
        materials.append('    <material id="%s" name="%s"><instance_effect url="#%s-fx"/></material>'
                         % (material, material, material))
        pos, nor, idx = [], [], []
        for k, t in enumerate(tris):
            for v in t[:3]:
                pos.extend(v)
            for n in t[3:]:
                nor.extend(n)
            for c in range(3):
                idx.append(str(3 * k + c))
        gid = "%s-part%d" % (name, i)
        nv = 3 * len(tris)
        geoms.append(
            '    <geometry id="%(g)s" name="%(g)s"><mesh>\n'
            '      <source id="%(g)s-pos"><float_array id="%(g)s-pos-a" count="%(np)d">%(pos)s</float_array>'
            '<technique_common><accessor source="#%(g)s-pos-a" count="%(nv)d" stride="3">'
            '<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>'
            '</accessor></technique_common></source>\n'
            '      <source id="%(g)s-nor"><float_array id="%(g)s-nor-a" count="%(np)d">%(nor)s</float_array>'
            '<technique_common><accessor source="#%(g)s-nor-a" count="%(nv)d" stride="3">'
            '<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>'
            '</accessor></technique_common></source>\n'
            '      <vertices id="%(g)s-vtx"><input semantic="POSITION" source="#%(g)s-pos"/></vertices>\n'
            '      <triangles material="%(m)s-sym" count="%(nt)d">'
            '<input semantic="VERTEX" source="#%(g)s-vtx" offset="0"/>'
            '<input semantic="NORMAL" source="#%(g)s-nor" offset="0"/><p>%(idx)s</p></triangles>\n'
            '    </mesh></geometry>'
            % {"g": gid, "np": 3 * nv, "nv": nv, "nt": len(tris), "m": material,
               "pos": " ".join(_f(x) for x in pos), "nor": " ".join(_f(x) for x in nor),
               "idx": " ".join(idx)})
        instances.append(
            '        <instance_geometry url="#%s"><bind_material><technique_common>'
            '<instance_material symbol="%s-sym" target="#%s"/></technique_common></bind_material>'
            '</instance_geometry>' % (gid, material, material))
    text = "\n".join([
        '<?xml version="1.0" encoding="utf-8"?>',
        '<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">',
        '  <asset><contributor><authoring_tool>eyehand generate_meshes.py</authoring_tool></contributor>'
        '<unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>',
        '  <library_effects>', *effects, '  </library_effects>',
        '  <library_materials>', *materials, '  </library_materials>',
        '  <library_geometries>', *geoms, '  </library_geometries>',
        '  <library_visual_scenes>',
        '    <visual_scene id="scene" name="scene">',
        '      <node id="%s" name="%s">' % (name, name), *instances, '      </node>',
        '    </visual_scene>',
        '  </library_visual_scenes>',
        '  <scene><instance_visual_scene url="#scene"/></scene>',
        '</COLLADA>', ''])
    _write_text(path, text)


def _write_text(path, text):
    with open(path, "w", encoding="ascii", newline="\n") as fh:
        fh.write(text)


def main(argv):
    out = argv[1] if len(argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    write_mtl(os.path.join(out, "eyehand.mtl"))
    objs = {
        "table.obj": table(),
        "pedestal.obj": pedestal(),
        "arm_base.obj": arm_base(),
        "arm_link_1.obj": arm_link("arm_link_1", False),
        "arm_link_2.obj": arm_link("arm_link_2", True),
        "arm_link_3.obj": arm_link("arm_link_3", False),
        "arm_link_4.obj": arm_link("arm_link_4", True),
        "arm_link_5.obj": arm_link("arm_link_5", False),
        "arm_link_6.obj": arm_link("arm_link_6", True),
        "arm_link_7.obj": arm_link("arm_link_7", False),
        "head_post.obj": head_post(),
        "ptu_base.obj": ptu_base(),
        "ptu_pan.obj": ptu_pan(),
    }
    for name, mesh in objs.items():
        write_obj(os.path.join(out, name), mesh)
    write_stl(os.path.join(out, "finger.stl"), finger())
    write_dae(os.path.join(out, "gripper_palm.dae"), gripper_palm(), "gripper_palm")
    write_dae(os.path.join(out, "camera_bar.dae"), camera_bar(), "camera_bar")


if __name__ == "__main__":
    main(sys.argv)
