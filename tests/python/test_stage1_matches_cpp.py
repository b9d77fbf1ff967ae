# A short stage-1 training from Python gives the same joints, bit for bit, and the same error
# as the C++ run with the same seed (the error up to the order of summation).
import os, subprocess, numpy as np, eyehand


def test_stage1_rmse_identical_to_cpp(tmp_path):
    rng = np.random.default_rng(7)
    joints = np.column_stack([rng.uniform(-0.6, 0.6, 1200), rng.uniform(0.2, 1.4, 1200)])
    hand = np.column_stack([0.3 * np.cos(joints[:, 0]) + 0.25 * np.cos(joints.sum(1)), 0.3 * np.sin(joints[:, 0]) + 0.25 * np.sin(joints.sum(1)), 0.1 + 0.1 * joints[:, 1]])
    head = np.column_stack([np.arctan2(hand[:, 1], hand[:, 0] + 0.2), np.arctan2(hand[:, 2], np.hypot(hand[:, 0] + 0.2, hand[:, 1])), 2 * np.arctan(0.06 / np.linalg.norm(hand + [0.2, 0, 0], axis=1))])
    rows = np.hstack([head, joints]); train, test = rows[:1000], rows[1000:]
    for name, part in (("train", train), ("test", test)): np.savetxt(tmp_path / f"{name}.csv", part, delimiter=",", fmt="%.17g")
    net = eyehand.HebbianNetwork(train[:, :3], train[:, 3:], seed=5); net.train(train[:, :3], train[:, 3:])
    rmse = np.sqrt(np.mean((net.predict(test[:, :3]) - test[:, 3:]) ** 2, axis=0))
    out = subprocess.run([os.environ["EYEHAND_STAGE1_REFERENCE"], str(tmp_path / "train.csv"), str(tmp_path / "test.csv"), "5"], check=True, capture_output=True, text=True).stdout
    cpp = np.array(out.split(), dtype=float); cpp_rmse, cpp_joints = cpp[:2], cpp[2:].reshape(-1, 2)
    assert np.array_equal(net.predict(test[:, :3]), cpp_joints) and np.allclose(rmse, cpp_rmse, rtol=1e-14, atol=0) and rmse.max() < 0.2
