#!/usr/bin/python3
"""Every shell block of docs/getting-started.md runs as written.

The blocks (```sh, ```bash or ```shell) run in page order, each in its own `bash -e -o
pipefail`, all in one scratch folder that holds `build` (a link to the build tree) and
`assets` (a link to the source tree's), so the page's `build/bin/eyehand ... --rig
assets/rigs/...` commands find what they do in the source tree and write only into the
scratch folder. A later block may use what an earlier one wrote.

A block that must not run here (it installs packages, builds, runs for minutes or serves
until Ctrl-C) is marked by the line

    <!-- doc-test: skip -->

right before its opening fence (blank lines between them allowed). Any other comment
starting with `doc-test` is an error, so that a misspelt marker cannot skip a block.

Usage: run_getting_started.py SOURCE_DIR BUILD_DIR [PAGE]   (PAGE: docs/getting-started.md)
Exit 0 when every unmarked block exits 0; 1 naming the first block that did not, with
its output; 1 too when the page has no block to run.
"""
import pathlib
import re
import subprocess
import sys
import tempfile
import time

SKIP = "<!-- doc-test: skip -->"
OPEN = re.compile(r"^```(sh|bash|shell)\s*$")
BLOCK_TIMEOUT_S = 120


def shell_blocks(text):
    """(line of the opening fence, code, skipped) for each shell block, in page order."""
    lines = text.split("\n")
    blocks = []
    i = 0
    marker = False
    while i < len(lines):
        line = lines[i]
        stripped = line.strip()
        if stripped.startswith("<!--") and "doc-test" in stripped:
            if stripped != SKIP:
                raise ValueError(f"line {i + 1}: unknown doc-test marker {stripped!r} (only {SKIP!r})")
            marker = True
        elif line.startswith("```"):
            start = i
            end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith("```")), None)
            if end is None:
                raise ValueError(f"line {start + 1}: code block never closed")
            if OPEN.match(line):
                blocks.append((start + 1, "\n".join(lines[start + 1:end]) + "\n", marker))
            elif marker:
                raise ValueError(f"line {start + 1}: {SKIP} before a block that is not a shell block")
            marker = False
            i = end
        elif stripped and marker:
            raise ValueError(f"line {i + 1}: {SKIP} is not followed by a code block")
        i += 1
    return blocks


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    source, build = pathlib.Path(argv[1]).resolve(), pathlib.Path(argv[2]).resolve()
    page = source / (argv[3] if len(argv) == 4 else "docs/getting-started.md")
    try:
        blocks = shell_blocks(page.read_text())
    except (OSError, ValueError) as e:
        print(f"{page}: {e}")
        return 1
    runnable = [b for b in blocks if not b[2]]
    if not runnable:
        print(f"{page}: no shell block to run")
        return 1
    with tempfile.TemporaryDirectory(prefix="eyehand_getting_started_") as scratch:
        scratch = pathlib.Path(scratch)
        (scratch / "build").symlink_to(build)
        (scratch / "assets").symlink_to(source / "assets")
        total = 0.0
        for line, code, skipped in blocks:
            if skipped:
                print(f"{page.name}:{line}: skipped (marked)")
                continue
            began = time.monotonic()
            try:
                run = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", code], cwd=scratch,
                                     capture_output=True, text=True, timeout=BLOCK_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                print(f"{page.name}:{line}: still running after {BLOCK_TIMEOUT_S} s:\n{code}")
                return 1
            seconds = time.monotonic() - began
            total += seconds
            if run.returncode != 0:
                print(f"{page.name}:{line}: exit {run.returncode} after {seconds:.1f} s:\n{code}\n"
                      f"--- stdout\n{run.stdout}\n--- stderr\n{run.stderr}")
                return 1
            print(f"{page.name}:{line}: ok, {seconds:.1f} s")
    print(f"{len(runnable)} blocks ran, {len(blocks) - len(runnable)} marked, {total:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
