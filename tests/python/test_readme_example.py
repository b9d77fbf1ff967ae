# The Python example in README.md runs as written and saves a stereo pair of the rig.
import os
import pathlib
import re
import subprocess
import sys

import matplotlib.image


def test_readme_stereo_example_runs(tmp_path):
    readme = (pathlib.Path(__file__).parents[2] / "README.md").read_text()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "grab a stereo pair" in b]
    assert len(blocks) == 1
    (tmp_path / "assets").symlink_to(os.environ["EYEHAND_ASSETS_DIR"])
    run = subprocess.run([sys.executable, "-c", blocks[0]], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "frame at 0.4 s" in run.stdout
    image = matplotlib.image.imread(tmp_path / "stereo_pair.png")
    assert image.shape[:2] == (480, 1280)
    assert image.std() > 0.01  # a rendered scene, not a blank frame


def test_readme_runs_python_with_the_interpreter_the_module_was_built_for():
    # The module is an extension of one interpreter: a `python3` earlier on PATH (a
    # virtual environment, conda) cannot import it. ctest runs these tests with the one
    # CMake built it for, so the README's command must name that one.
    readme = (pathlib.Path(__file__).parents[2] / "README.md").read_text()
    commands = re.findall(r"PYTHONPATH=build/python (\S+)", readme)
    assert commands, "README.md names no command that runs Python with the module"
    for interpreter in commands:
        assert os.path.realpath(interpreter) == os.path.realpath(sys.executable), interpreter
