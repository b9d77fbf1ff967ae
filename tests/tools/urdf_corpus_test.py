#!/usr/bin/env python3
"""Public robot descriptions nobody here wrote (Debian's dart-doc), given to eyehand as a
bare URDF the way a new user would: each either loads, with `eyehand info --json`
agreeing with an independent parse of the XML (links, joints, types, limits, masses),
and `eyehand dump` runs on it without a physics or device problem; or it fails with a
message naming the file and the element at fault.

usage: urdf_corpus_test.py EYEHAND_PROGRAM DART_URDF_DIR
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

# File (under the dart-doc URDF folder) -> None when it must load, else what the error
# must say besides the file name.
CORPUS = {
    "KR5/KR5 sixx R650.urdf": None,
    "KR5/ground.urdf": None,
    "wam/wam.urdf": None,
    "drchubo/drchubo.urdf": None,
    "test/primitive_geometry.urdf": None,
    "test/joint_properties.urdf": None,
    "test/issue838.urdf": None,
    "test/invalid.urdf": "malformed XML",
    "test/invalid_mesh.urdf": "link 'base_link': visual 0",
    "test/missing_mesh.urdf": "mesh 'this_file_does_not_exist.stl' not found",
    "test/missing_package.urdf": "mesh 'package://missing_package/foo.stl' not found",
    "test/testWorld.urdf": "root element is <world>",
}


def run(args, env):
    return subprocess.run(args, capture_output=True, text=True, env=env, timeout=600)


def number(text, default=0.0):
    return float(text) if text is not None else default


def independent_parse(path):
    """What the XML itself says, read with the standard library only."""
    robot = ET.parse(path).getroot()
    links = {}
    for link in robot.findall("link"):
        mass = link.find("inertial/mass")
        links[link.get("name")] = number(mass.get("value")) if mass is not None else 0.0
    joints = {}
    for joint in robot.findall("joint"):
        limit = joint.find("limit")
        joints[joint.get("name")] = {
            "type": joint.get("type"),
            "parent": joint.find("parent").get("link"),
            "child": joint.find("child").get("link"),
            "lower": number(limit.get("lower")) if limit is not None else None,
            "upper": number(limit.get("upper")) if limit is not None else None,
            "effort": number(limit.get("effort")) if limit is not None else 0.0,
            "velocity": number(limit.get("velocity")) if limit is not None else 0.0,
        }
    return links, joints


def close(a, b):
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


def check_loads(program, path, env, out_dir, problems):
    info = run([program, "info", "--json", "--rig", path], env)
    if info.returncode != 0:
        problems.append(f"{path}: info failed: {info.stderr.strip()}")
        return
    got = json.loads(info.stdout)
    links, joints = independent_parse(path)
    got_links = {l["name"]: l["mass_kg"] for l in got["links"]}
    if set(got_links) != set(links):
        problems.append(f"{path}: links {sorted(got_links)} but the XML has {sorted(links)}")
    for name, mass in links.items():
        if name in got_links and not close(got_links[name], mass):
            problems.append(f"{path}: link {name} mass {got_links[name]} but the XML says {mass}")
    got_joints = {j["name"]: j for j in got["joints"]}
    if set(got_joints) != set(joints):
        problems.append(f"{path}: joints {sorted(got_joints)} but the XML has {sorted(joints)}")
    for name, want in joints.items():
        j = got_joints.get(name)
        if j is None:
            continue
        for key in ("type", "parent", "child"):
            if j[key] != want[key]:
                problems.append(f"{path}: joint {name} {key} {j[key]!r} but the XML says {want[key]!r}")
        if want["type"] in ("revolute", "prismatic"):
            for key in ("lower", "upper", "effort", "velocity"):
                if not close(j[key], want[key]):
                    problems.append(f"{path}: joint {name} {key} {j[key]} but the XML says {want[key]}")
    if not got["cameras"]:
        problems.append(f"{path}: the default rig has no camera")

    dump_dir = os.path.join(out_dir, "dump_" + str(abs(hash(path))))
    dump = run([program, "dump", "--rig", path, "--frames", "3", "--out", dump_dir], env)
    if dump.returncode != 0:
        problems.append(f"{path}: dump failed: {dump.stderr.strip()}")
        return
    dump_problems = [l for l in dump.stderr.splitlines() if l.startswith("dump:")]
    if dump_problems:
        problems.append(f"{path}: dump reported {dump_problems[:3]}")
    for eye in ("left", "right"):
        if len(os.listdir(os.path.join(dump_dir, eye))) != 3:
            problems.append(f"{path}: dump wrote no 3 {eye} frames")


def check_fails(program, path, expected, env, problems):
    info = run([program, "info", "--rig", path], env)
    message = info.stderr.strip()
    if info.returncode == 0:
        problems.append(f"{path}: loaded, but it is broken ({expected})")
    elif path not in message or expected not in message:
        problems.append(f"{path}: the error does not name the file and '{expected}': {message}")
    elif "terminate" in message or "Aborted" in message:
        problems.append(f"{path}: crashed: {message}")


def main():
    program, dart = sys.argv[1], sys.argv[2]
    problems = []
    with tempfile.TemporaryDirectory(prefix="eyehand_corpus_") as tmp:
        # The WAM's meshes are package://herb_description/...: a package root named so.
        os.symlink(os.path.join(dart, "wam"), os.path.join(tmp, "herb_description"))
        env = dict(os.environ, EYEHAND_PACKAGE_PATH=tmp)
        for name, expected in CORPUS.items():
            path = os.path.join(dart, name)
            if expected is None:
                check_loads(program, path, env, tmp, problems)
            else:
                check_fails(program, path, expected, env, problems)
    for p in problems:
        print(p)
    print(f"{len(CORPUS)} robot descriptions, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
