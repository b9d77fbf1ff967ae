#!/usr/bin/python3
"""Every #include "..." of eyehand's libraries and program keeps to its layer.

layers.txt (beside this script) names each unit (a folder) and what its files may include
besides their own unit's headers: other units, or single headers. A file belongs to the
longest unit its path starts with; an include path that starts with no unit's top folder
(a system or generated header) is not ours and is left alone. The table itself must run
one way: a unit that reaches itself through the table is an error too.

Usage: check_layers.py SOURCE_DIR [--layers FILE] [--readme FILE]
  --readme: also check that FILE quotes every line of the table (README's Layout section).
Exit 0 when every include keeps to the table, 1 with one line per offence otherwise.
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
SOURCES = (".h", ".hpp", ".cc", ".cpp", ".in")


def read_layers(path):
    """{unit: set of allowed units or headers}, in the file's order."""
    layers = {}
    for number, raw in enumerate(path.read_text().split("\n"), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        unit, sep, allowed = line.partition(":")
        if not sep or not unit.strip():
            sys.exit(f"{path}:{number}: expected 'unit: allowed ...', got {raw!r}")
        words = allowed.split()
        layers[unit.strip()] = set() if words == ["-"] else set(words)
    return layers


def unit_of(path, units):
    best = None
    for u in units:
        if (path == u or path.startswith(u + "/")) and (best is None or len(u) > len(best)):
            best = u
    return best


def cycles(layers):
    """Units that reach themselves through the table's unit entries."""
    bad = []
    for start in layers:
        seen, todo = set(), [a for a in layers[start] if a in layers]
        while todo:
            u = todo.pop()
            if u == start:
                bad.append(start)
                break
            if u not in seen:
                seen.add(u)
                todo.extend(a for a in layers.get(u, ()) if a in layers)
    return bad


def offences(root, layers):
    tops = {u.split("/", 1)[0] for u in layers}
    for unit in layers:
        base = root / unit
        if not base.is_dir():
            yield f"{unit}: no such folder under {root}"
            continue
        for file in sorted(base.rglob("*")):
            if file.suffix not in SOURCES or not file.is_file():
                continue
            rel = file.relative_to(root).as_posix()
            if unit_of(rel, layers) != unit:
                continue  # a file of a deeper unit, checked as that one
            text = file.read_text(errors="replace")
            for m in INCLUDE.finditer(text):
                target = m.group(1)
                if target.split("/", 1)[0] not in tops:
                    continue  # not one of our folders: a system or generated header
                to = unit_of(target, layers)
                if to is None or to == unit or to in layers[unit] or target in layers[unit]:
                    continue
                line = text.count("\n", 0, m.start()) + 1
                yield f"{rel}:{line}: includes \"{target}\": {unit} may not include {to} (tests/layering/layers.txt)"


def main():
    here = pathlib.Path(__file__).resolve().parent
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("root", type=pathlib.Path)
    p.add_argument("--layers", type=pathlib.Path, default=here / "layers.txt")
    p.add_argument("--readme", type=pathlib.Path)
    a = p.parse_args()
    layers = read_layers(a.layers)
    found = list(offences(a.root.resolve(), layers))
    found += [f"{u}: reaches itself through {a.layers.name}: the layers must run one way" for u in cycles(layers)]
    if a.readme:
        quoted = a.readme.read_text()
        for raw in a.layers.read_text().split("\n"):
            line = raw.split("#", 1)[0].strip()
            if line and line not in quoted:
                found.append(f"{a.readme}: does not quote the layer line {line!r} of {a.layers.name}")
    for f in found:
        print(f)
    print(f"{len(layers)} units, {len(found)} offences", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
