# The Python example of docs/python.md runs as written and saves a stereo pair of the rig,
# and every command in README.md and docs/ that runs Python names the right interpreter.
import os
import pathlib
import re
import subprocess
import sys

import matplotlib.image

SOURCE = pathlib.Path(__file__).parents[2]


def test_python_page_stereo_example_runs(tmp_path):
    page = (SOURCE / "docs" / "python.md").read_text()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", page, re.S) if "grab a stereo pair" in b]
    assert len(blocks) == 1
    (tmp_path / "assets").symlink_to(os.environ["EYEHAND_ASSETS_DIR"])
    run = subprocess.run([sys.executable, "-c", blocks[0]], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "frame at 0.4 s" in run.stdout
    image = matplotlib.image.imread(tmp_path / "stereo_pair.png")
    assert image.shape[:2] == (480, 1280)
    assert image.std() > 0.01  # a rendered scene, not a blank frame


def test_docs_run_python_with_the_interpreter_the_module_was_built_for():
    # The module is an extension of one interpreter: a `python3` earlier on PATH (a
    # virtual environment, conda) cannot import it. ctest runs these tests with the one
    # CMake built it for, so every command the documentation gives must name that one.
    pages = [SOURCE / "README.md", *sorted((SOURCE / "docs").glob("*.md"))]
    commands = {page.name: re.findall(r"PYTHONPATH=build/python (\S+)", page.read_text()) for page in pages}
    assert commands["README.md"], "README.md names no command that runs Python with the module"
    assert commands["python.md"], "docs/python.md names no command that runs Python with the module"
    for page, interpreters in commands.items():
        for interpreter in interpreters:
            assert os.path.realpath(interpreter) == os.path.realpath(sys.executable), (page, interpreter)
