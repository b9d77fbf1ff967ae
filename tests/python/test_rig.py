# eyehand.Rig on the simulated rig: stamped joint states, commands, stereo arrays shared
# with the rig's images, the target and ground truth, checked against the vision module.
import os

import numpy as np
import pytest

import eyehand


def test_joint_states_are_stamped_and_follow_commands(sim_rig):
    assert {"arm", "head"} <= set(sim_rig.joint_groups)
    before = sim_rig.read("arm")
    assert len(before["position"]) == len(sim_rig.joint_names("arm"))
    target = before["position"].copy()
    target[1] += 0.1
    sim_rig.write("arm", target)
    for _ in range(25):
        sim_rig.step()
    after = sim_rig.read("arm")
    assert after["stamp"]["time_ns"] - before["stamp"]["time_ns"] == round(25 * sim_rig.tick_seconds * 1e9)
    assert after["stamp"]["sequence"] > before["stamp"]["sequence"]
    assert abs(after["position"][1] - target[1]) < 0.3 * 0.1  # most of the way there in 1 s


def test_stereo_arrays_share_the_rig_images(sim_rig):
    left, right, stamp = sim_rig.stereo()
    assert left.shape == right.shape == (480, 640, 3) and left.dtype == np.uint8
    assert not left.flags.owndata and left.base is not None  # a view over the kept cv::Mat
    kept = left.copy()
    sim_rig.step()
    newer, _, newer_stamp = sim_rig.stereo()
    assert newer_stamp["sequence"] > stamp["sequence"]
    np.testing.assert_array_equal(left, kept)  # an earlier frame is not overwritten


def test_target_triangulated_where_ground_truth_puts_it(sim_rig):
    camera = sim_rig.stereo_camera()
    optical = sim_rig.link_pose("camera_optical_frame")
    in_camera = np.array([0.05, 0.03, 0.7])
    sim_rig.place_target((optical @ np.append(in_camera, 1.0))[:3])
    left, right, _ = sim_rig.stereo()
    l, r = eyehand.detect(left, "blue"), eyehand.detect(right, "blue")
    assert l is not None and r is not None
    np.testing.assert_allclose(eyehand.triangulate(camera, l, r), in_camera, atol=0.01)
    sim_rig.hide_target()
    assert eyehand.detect(sim_rig.stereo()[0], "blue") is None


def test_fixation_steps_bring_the_target_to_the_image_centre(sim_rig):
    camera = sim_rig.stereo_camera()
    optical = sim_rig.link_pose("camera_optical_frame")
    sim_rig.place_target((optical @ np.array([0.12, -0.08, 0.8, 1.0]))[:3])
    errors = []
    for _ in range(12):
        left, right, _ = sim_rig.stereo()
        step = eyehand.fixation_step(camera, eyehand.detect(left, "blue"), eyehand.detect(right, "blue"))
        errors.append(step["error_px"])
        head = sim_rig.read("head")["position"]
        sim_rig.write("head", head + [step["d_pan"], step["d_tilt"]])
        for _ in range(5):
            sim_rig.step()
    sim_rig.hide_target()
    assert errors[0] > 50 and errors[-1] < 3, errors


def test_rig_errors_carry_eyehand_messages(sim_rig, tmp_path, assets):
    with pytest.raises(eyehand.StatusError, match="invalid_argument"):
        sim_rig.write("arm", [0.0])
    with pytest.raises(RuntimeError, match="no_such_rig.yaml"):
        eyehand.Rig(str(tmp_path / "no_such_rig.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text((assets / "rigs" / "mock.yaml").read_text() + "\nnot_a_key: 1\n")
    with pytest.raises(eyehand.ConfigError, match="bad.yaml:[0-9]+"):
        eyehand.Rig(str(bad))
    with pytest.raises(ValueError, match="led 'green'"):
        eyehand.detect(np.zeros((4, 4, 3), np.uint8), "green")


def test_a_mono_camera_at_the_left_eye_sees_what_the_left_eye_sees(tmp_path, assets):
    # The shipped rig with a mono camera at the URDF's left optical frame: same
    # intrinsics (the defaults of both kinds), same pose, so the same pixels.
    text = (assets / "rigs" / "sim.yaml").read_text().replace("model: ../urdf/", "model: " + str(assets / "urdf") + "/")
    text += "  left_copy:\n    backend: sim\n    kind: camera\n    frame: camera_left_optical_frame\n"
    rig_file = tmp_path / "with_mono.yaml"
    rig_file.write_text(text)
    rig = eyehand.Rig(str(rig_file))
    rig.activate()
    assert rig.camera_names() == ["left_copy"]
    left, _, stamp = rig.stereo()
    image, mono_stamp = rig.camera("left_copy")
    assert image.shape == (480, 640, 3) and image.dtype == np.uint8
    assert mono_stamp == stamp
    np.testing.assert_array_equal(image, left)
    with pytest.raises(IndexError, match="no camera 'elbow'"):
        rig.camera("elbow")
    rig.deactivate()


def test_a_scene_camera_anywhere_sees_the_target_where_the_pinhole_model_puts_it(sim_rig):
    target = np.array([0.4, -0.3, 1.1])
    sim_rig.place_target(target)
    camera = eyehand.SceneCamera(sim_rig)
    # From 0.5 m in front and a little above, looking past the target: it lands off centre.
    pose = eyehand.look_at([target[0] + 0.5, target[1], target[2] + 0.1], [target[0], target[1] + 0.05, target[2]])
    image = camera.render(pose, width=320, height=240, fx=300.0, cx=159.5, cy=119.5)
    assert image.shape == (240, 320, 3) and image.dtype == np.uint8
    x, y, z = (np.linalg.inv(pose) @ np.append(target, 1.0))[:3]
    expected = np.array([159.5 + 300.0 * x / z, 119.5 + 300.0 * y / z])
    found = eyehand.detect(image, "blue")
    assert found is not None
    np.testing.assert_allclose(found, expected, atol=0.6)
    # Looking straight down needs an up: the target at the image centre.
    down = eyehand.look_at(target + [0, 0, 0.5], target, up=[1, 0, 0])
    np.testing.assert_allclose(eyehand.detect(camera.render(down, width=160, height=120), "blue"), [79.5, 59.5], atol=0.6)
    with pytest.raises(ValueError, match="rigid"):
        camera.render(np.eye(4) * 2)
    sim_rig.hide_target()
