# eyehand.Model: forward kinematics against the closed form of a planar two-link arm.
import os

import numpy as np
import pytest

import eyehand


def test_planar_arm_fk_matches_closed_form():
    model = eyehand.Model(os.environ["EYEHAND_PLANAR_URDF"])
    assert model.dof == 2
    for a, b in [(0.0, 0.0), (0.3, -0.4), (-1.2, 1.5)]:
        tip = model.link_pose(np.array([a, b]), "tip")[:3, 3]
        expected = [0.4 * np.cos(a) + 0.3 * np.cos(a + b), 0.4 * np.sin(a) + 0.3 * np.sin(a + b), 0.0]
        np.testing.assert_allclose(tip, expected, atol=1e-12)


def test_bad_urdf_names_the_file(tmp_path):
    bad = tmp_path / "broken.urdf"
    bad.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'></robot>")
    with pytest.raises(RuntimeError, match="broken.urdf"):
        eyehand.Model(str(bad))
    with pytest.raises(IndexError, match="nowhere"):
        eyehand.Model(os.environ["EYEHAND_PLANAR_URDF"]).link_index("nowhere")
