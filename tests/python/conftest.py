# Paths the ctest registration passes in (tests/python/CMakeLists.txt).
import os
import pathlib

import pytest


@pytest.fixture
def assets():
    return pathlib.Path(os.environ["EYEHAND_ASSETS_DIR"])


@pytest.fixture(scope="module")
def sim_rig():
    import eyehand
    rig = eyehand.Rig(os.path.join(os.environ["EYEHAND_ASSETS_DIR"], "rigs", "sim.yaml"), seed=3)
    rig.activate()
    yield rig
    rig.deactivate()
